#include "cli/option_checks.hpp"

#include <fmt/format.h>

#include "core/config/names.hpp"

namespace rlx::cli {

CLI::Validator choice_of(const std::string& what, const std::vector<std::string>& choices) {
  return CLI::Validator(
      [what, choices](std::string& v) -> std::string {
        for (const auto& c : choices)
          if (c == v) return "";
        return fmt::format("unknown {} '{}'{}; expected one of {}", what, v,
                           did_you_mean(v, choices), join_names(choices));
      },
      fmt::format("{{{}}}", fmt::join(choices, ",")));
}

CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        const bool digits =
            !v.empty() && v.size() <= 10 && v.find_first_not_of("0123456789") == std::string::npos;
        if (digits && std::stoull(v) <= kMaxSeed) return "";
        return fmt::format(
            "'{}' is not a seed; expected a whole number in [0, {}], as in "
            "train.seeds",
            v, kMaxSeed);
      },
      "");
}

}  // namespace rlx::cli
