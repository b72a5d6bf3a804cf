#include "results/train/default_out.hpp"

#include <filesystem>

namespace rlx {
namespace fs = std::filesystem;

namespace {

std::string folder_name(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '.' || c == '_' || c == '-';
    out += plain ? c : '_';
  }
  if (out.empty() || out == "." || out == "..") out = "run";
  return out;
}

std::string numbered(const std::string& base, int n) {
  return n == 1 ? base : base + "_" + std::to_string(n);
}

}  // namespace

std::string default_train_out(const std::string& name, bool reuse) {
  const std::string base = "runs/" + folder_name(name);
  std::error_code ec;
  int n = 1;
  if (reuse) {
    while (fs::exists(numbered(base, n + 1), ec)) ++n;
    return numbered(base, n);
  }
  while (fs::exists(numbered(base, n), ec) &&
         !(fs::is_directory(numbered(base, n), ec) && fs::is_empty(numbered(base, n), ec)))
    ++n;
  return numbered(base, n);
}

}  // namespace rlx
