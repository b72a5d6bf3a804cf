#pragma once
// `rlx report`: one self-contained HTML page for a train run or a sweep directory: what
// ran (the resolved scenario), the tables, the learning curves, trajectories and their
// control metrics when the directory holds a simulate output (a subdirectory with
// metrics.csv, or sim/), and per-seed details. Images are inline base64 PNGs; the page has
// no script and no external URL. Deterministic: the same directory gives the same bytes
// (wall-clock fields of summary.json are left out for that reason).
#include <string>

namespace rlx {

// Throws std::runtime_error naming the directory or file when DIR is neither a train run
// nor a sweep, or a file it needs is unreadable.
std::string build_report_html(const std::string& dir);

}  // namespace rlx
