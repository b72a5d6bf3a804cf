#pragma once
// The progress line `rlx train` and `rlx sweep` print on stderr: on a terminal one line
// rewritten in place, in a log file one line per update.
#include <iosfwd>
#include <string>

namespace rlx {

class ProgressLine {
 public:
  // `log` may be null (nothing is printed); `tty`: rewrite one line instead of appending.
  ProgressLine(std::ostream* log, bool tty) : log_(log), tty_(tty) {}

  // Shows `line`. A log file skips a line equal to the one before.
  void update(const std::string& line);
  // The last update: a terminal keeps the line and moves below it; a log file already has
  // every update as a line, so it gets nothing.
  void finish(const std::string& line);
  // A line of its own (an error, an interruption), below the live line on a terminal.
  void message(const std::string& text);

 private:
  std::ostream* log_;
  bool tty_;
  std::string last_;
};

}  // namespace rlx
