#pragma once
// Lists of numbers written as text ("[-2.4, -3, -pi/15]"), the options of the grid learners
// (tabular bins' edges, RBF grids) that a schema keeps as text and the factory reads.
#include <string>
#include <vector>

namespace rlx {

// Items are constant expressions (parse_constant). Throws ConfigError(key, ...) naming the
// item that is not a number, or the text when it is not a [...] list.
std::vector<double> parse_number_list(const std::string& text, const std::string& key);

}  // namespace rlx
