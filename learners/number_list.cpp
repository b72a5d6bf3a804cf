#include "learners/number_list.hpp"

#include <stdexcept>

#include "core/config/names.hpp"
#include "core/config/schema.hpp"
#include "core/config_error.hpp"
#include "core/random/distribution.hpp"

namespace rlx {

std::vector<double> parse_number_list(const std::string& text, const std::string& key) {
  std::vector<std::string> items;
  try {
    items = list_items_text(text, "[-2.4, 2.4] or [-pi, -8]");
  } catch (const std::invalid_argument& e) {
    throw ConfigError(key, "'" + trim(text) + "': " + e.what());
  }
  std::vector<double> out;
  for (const std::string& item : items) {
    try {
      out.push_back(parse_constant(item));
    } catch (const std::invalid_argument& e) {
      throw ConfigError(key, "'" + item + "' in " + text + " is not a number: " + e.what());
    }
  }
  return out;
}

}  // namespace rlx
