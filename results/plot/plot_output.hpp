#pragma once
// Writing a figure where `rlx plot` was told: the format from the extension of `out`
// (.svg, .png), or both `out`.svg and `out`.png when it has none. Every image is rendered
// before the first is written, so bad input leaves nothing behind.
#include <string>
#include <vector>

#include "results/plot/plot_figure.hpp"

namespace rlx {

// The files to write for `out`; throws std::invalid_argument for another extension.
std::vector<std::pair<std::string, PlotFormat>> plot_targets(const std::string& out);

// Renders and writes atomically (creating missing parent directories); returns the paths.
std::vector<std::string> write_figure(const Figure& figure, const std::string& out);

}  // namespace rlx
