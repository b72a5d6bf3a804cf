// docs/extending.md walks through adding a plant, a reward term and a learner by quoting real
// components. This test keeps the walkthrough true: every excerpt introduced by a line naming
// a file ("From `plants/pendulum.cpp`:") must appear verbatim in that file (a `// ...` line
// stands for lines left out, so the pieces must appear in order), and every `build/rlx`
// command in a ```sh block must succeed.
#include <catch2/catch.hpp>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli_helpers.hpp"

namespace {

struct Excerpt {
  std::string file;
  std::vector<std::vector<std::string>> pieces;  // runs of lines, separated by `// ...`
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Index of the first line at or after `from` where `piece` appears as consecutive lines, or
// -1.
long find_piece(const std::vector<std::string>& file, const std::vector<std::string>& piece,
                std::size_t from) {
  for (std::size_t i = from; i + piece.size() <= file.size(); ++i) {
    bool match = true;
    for (std::size_t k = 0; k < piece.size() && match; ++k) match = file[i + k] == piece[k];
    if (match) return static_cast<long>(i);
  }
  return -1;
}

void parse(const std::vector<std::string>& doc, std::vector<Excerpt>& excerpts,
           std::vector<std::string>& commands) {
  const std::regex names_file("`([a-z_]+(/[a-z_0-9]+)+\\.(hpp|cpp))`");
  std::string current_file;  // the last file named in prose before a code block
  for (std::size_t i = 0; i < doc.size(); ++i) {
    const std::string& line = doc[i];
    if (line.rfind("```", 0) != 0) {
      std::smatch m;
      if (std::regex_search(line, m, names_file)) current_file = m[1];
      continue;
    }
    const bool is_cpp = line == "```cpp", is_sh = line == "```sh";
    std::vector<std::string> block;
    for (++i; i < doc.size() && doc[i] != "```"; ++i) block.push_back(doc[i]);
    if (is_sh)
      for (const auto& b : block)
        if (b.rfind("build/rlx ", 0) == 0) commands.push_back(b.substr(10));
    if (!is_cpp) continue;
    Excerpt e{current_file, {{}}};
    for (const auto& b : block) {
      if (b == "// ...")
        e.pieces.emplace_back();
      else
        e.pieces.back().push_back(b);
    }
    excerpts.push_back(e);
  }
}

}  // namespace

TEST_CASE("docs/extending.md quotes the code as it is and its commands work", "[unit][docs]") {
  const std::string root = RLX_SOURCE_DIR;
  const auto doc = lines_of(rlx::test::read_file(root + "/docs/extending.md"));
  std::vector<Excerpt> excerpts;
  std::vector<std::string> commands;
  parse(doc, excerpts, commands);
  REQUIRE(excerpts.size() >= 9);  // plant, reward term and learner: struct, schema, spec
  REQUIRE(commands.size() >= 6);
  for (const auto& e : excerpts) {
    INFO("excerpt of " << e.file << " starting '" << e.pieces.front().front() << "'");
    REQUIRE_FALSE(e.file.empty());
    const auto file = lines_of(rlx::test::read_file(root + "/" + e.file));
    REQUIRE_FALSE(file.empty());
    std::size_t from = 0;
    for (const auto& piece : e.pieces) {
      INFO("piece starting '" << piece.front() << "'");
      const long at = find_piece(file, piece, from);
      CHECK(at >= 0);
      if (at >= 0) from = static_cast<std::size_t>(at) + piece.size();
    }
  }
  for (const auto& c : commands) {
    INFO("rlx " << c);
    std::string out;
    // The doc's paths are relative to the repository; the test runs from the build folder.
    const std::string args = std::regex_replace(c, std::regex("scenarios/"), root + "/scenarios/");
    CHECK(rlx::test::run_rlx(args, out) == 0);
  }
}
