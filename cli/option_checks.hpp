#pragma once
// CLI11 validators whose messages read like the scenario loader's: the bad value, the
// nearest valid choice, the valid range.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace rlx::cli {

// One of `choices`; otherwise "unknown <what> 'x' (did you mean 'y'?); expected one of ...".
CLI::Validator choice_of(const std::string& what, const std::vector<std::string>& choices);

// A seed as train.seeds takes it: a whole number in [0, kMaxSeed], written in digits (no
// sign, exponent or overflow, which CLI11 would wrap or clamp to 2^64 - 1).
inline constexpr unsigned long long kMaxSeed = 2147483647ULL;
CLI::Validator seed_value();

}  // namespace rlx::cli
