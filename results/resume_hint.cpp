#include "results/resume_hint.hpp"

namespace rlx {

std::string shell_quote(const std::string& text) {
  static const std::string safe =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_./=:,+-@%";
  if (!text.empty() && text.find_first_not_of(safe) == std::string::npos) return text;
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string resume_command(const std::string& command, const std::string& file,
                           const std::string& out, const std::vector<std::string>& overrides,
                           const std::vector<std::string>& extra) {
  std::string cmd = "rlx " + command + " " + shell_quote(file) + " --out " + shell_quote(out);
  for (const auto& e : extra) cmd += " " + shell_quote(e);
  for (const auto& o : overrides) cmd += " --set " + shell_quote(o);
  return cmd + " --resume";
}

}  // namespace rlx
