#include "learners/number_list.hpp"

#include <stdexcept>

#include "core/config/names.hpp"
#include "core/config_error.hpp"
#include "core/random/distribution.hpp"

namespace rlx {

std::vector<double> parse_number_list(const std::string& text, const std::string& key) {
  std::string v = trim(text);
  if (v.size() < 2 || v.front() != '[' || v.back() != ']')
    throw ConfigError(key, "'" + v + "' is not a list; expected e.g. [-2.4, 2.4] or [-pi, -8]");
  v = v.substr(1, v.size() - 2);
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= v.size()) {
    const auto comma = v.find(',', start);
    const std::string item =
        trim(v.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (!item.empty()) {
      try {
        out.push_back(parse_constant(item));
      } catch (const std::invalid_argument& e) {
        throw ConfigError(key, "'" + item + "' in " + text + " is not a number: " + e.what());
      }
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace rlx
