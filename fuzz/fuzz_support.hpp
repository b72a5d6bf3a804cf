#pragma once
// What the fuzz targets share: the input as text, silence (a target never prints per input)
// and the shipped scenarios read once at start-up, so that no target reads or writes a file
// per input. Expected errors are caught by each target; anything else escapes to libFuzzer,
// which reports it as a crash.
#include <spdlog/spdlog.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace rlx::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Loaders and learners log warnings (spdlog); a fuzz target runs millions of inputs.
inline void silence() { spdlog::set_level(spdlog::level::off); }

// Every shipped scenario's text, keyed by its path below the source tree
// ("scenarios/cartpole/balance.yaml").
inline const std::map<std::string, std::string>& shipped_scenarios() {
  static const std::map<std::string, std::string> texts = [] {
    std::map<std::string, std::string> t;
    const std::filesystem::path root = RLX_SOURCE_DIR;
    for (const auto& e : std::filesystem::recursive_directory_iterator(root / "scenarios")) {
      if (e.path().extension() != ".yaml") continue;
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream ss;
      ss << in.rdbuf();
      t[std::filesystem::relative(e.path(), root).string()] = ss.str();
    }
    return t;
  }();
  return texts;
}

// Splits text at '\n' (a last line without one counts).
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    out.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return out;
}

}  // namespace rlx::fuzz
