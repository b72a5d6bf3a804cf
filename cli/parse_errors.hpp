#pragma once
// A command-line parse error as one line, like every other rlx error: the command, what was
// wrong and the nearest valid choice (an option of that command, or the scenario key a bare
// option meant: `--steps 1000` -> `--set train.steps=1000`).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace rlx::cli {

// `args` are argv[1..]. The text carries no "error: " prefix and no newline.
std::string describe_parse_error(const CLI::App& app, const CLI::ParseError& e,
                                 const std::vector<std::string>& args);

}  // namespace rlx::cli
