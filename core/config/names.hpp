#pragma once
// Small text helpers every registry and reader shares: trimming, the nearest valid name
// (did-you-mean) and the one wording of an "unknown name" message.
#include <string>
#include <vector>

namespace rlx {

// `s` without leading and trailing spaces and tabs.
std::string trim(const std::string& s);

// The candidate closest to `name` by edit distance (case-insensitive), or "" when none is
// within a third of the longer name's length (at least 2 edits).
std::string nearest_name(const std::string& name, const std::vector<std::string>& candidates);

// " (did you mean '<near>'?)" with the nearest of `valid`, or "" when none is near: the one
// wording of a suggestion, for messages that end differently from unknown_name_message.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& valid);

// "a, b, c"
std::string join_names(const std::vector<std::string>& names);

// "unknown <what> '<name>' (did you mean '<near>'?); valid: a, b, c"
std::string unknown_name_message(const std::string& what, const std::string& name,
                                 const std::vector<std::string>& valid);

}  // namespace rlx
