#pragma once
// The learner's insides over training (`rlx plot updates RUN`, and the report's learner
// diagnostics): each quantity of updates.csv against env steps, one panel per quantity, one
// line per seed (per setting and seed for a sweep), so a collapsing std, a KL spike or a
// value loss that never falls shows where and in which seed.
#include <string>
#include <vector>

#include "results/plot/plot_figure.hpp"

namespace rlx {

// The quantity columns of the first updates.csv under DIR (a train run, one trial or a
// sweep), in file order, without steps, update and the n_updates counter. Throws
// std::runtime_error naming DIR when it holds no updates.csv.
std::vector<std::string> update_quantities(const std::string& dir);

// One panel per quantity of `quantities` (empty: all of update_quantities(dir)); throws
// std::invalid_argument naming an unknown quantity and the recorded ones.
Figure update_figure(const std::string& dir, std::vector<std::string> quantities,
                     const std::string& title);

}  // namespace rlx
