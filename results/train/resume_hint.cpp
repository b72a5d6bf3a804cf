#include "results/train/resume_hint.hpp"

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
  // Appended word by word (GCC 12 warns falsely, -Wrestrict, on "literal" + temporary).
  std::string cmd = "rlx " + command;
  auto word = [&cmd](const std::string& w) { cmd.append(" ").append(w); };
  word(shell_quote(file));
  word("--out");
  word(shell_quote(out));
  for (const auto& e : extra) word(shell_quote(e));
  for (const auto& o : overrides) {
    word("--set");
    word(shell_quote(o));
  }
  word("--resume");
  return cmd;
}

}  // namespace rlx
