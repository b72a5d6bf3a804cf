#include "results/train/progress_line.hpp"

#include <ostream>

namespace rlx {

void ProgressLine::update(const std::string& line) {
  if (!log_) return;
  // "\r" returns to the line's start and ESC[K clears what a longer earlier line left.
  if (tty_)
    *log_ << "\r" << line << "\033[K" << std::flush;
  else if (line != last_)
    *log_ << line << "\n" << std::flush;
  last_ = line;
}

void ProgressLine::finish(const std::string& line) {
  if (!log_) return;
  if (tty_) *log_ << "\r" << line << "\033[K\n" << std::flush;
  last_ = line;
}

void ProgressLine::message(const std::string& text) {
  if (!log_) return;
  *log_ << (tty_ ? "\n" : "") << text << "\n";
}

}  // namespace rlx
