#pragma once
// CSV: writing with deterministic number formatting (the shortest decimal that reads back
// to the same double, fmt's "{}"), so identical runs give identical bytes; and reading back.
#include <cstddef>
#include <string>
#include <vector>

namespace rlx {

class CsvWriter {
 public:
  explicit CsvWriter(const std::vector<std::string>& header);
  CsvWriter& add(double v);
  CsvWriter& add(long v);
  CsvWriter& add(const std::string& v);
  void end_row();
  const std::string& text() const { return text_; }

 private:
  void separator();
  std::string text_;
  std::size_t columns_ = 0, cell_ = 0;
};

std::string csv_escape(const std::string& v);

// A CSV read back: the header and the rows as text cells (RFC 4180 quoting).
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

// What a CSV may hold (docs/reliability.md, input limits): a line (a row, its quoted line
// breaks included) of at most 1 MiB, and at most 5,000,000 rows below the header, so an
// endless input (/dev/zero) or a huge one is refused instead of filling memory.
inline constexpr std::size_t kMaxCsvLineBytes = std::size_t{1} << 20;
inline constexpr std::size_t kMaxCsvRows = 5000000;

// Throws std::runtime_error naming the file and line for an unreadable or ragged CSV, or
// one past a limit (naming it).
CsvTable parse_csv(const std::string& text, const std::string& what);
CsvTable read_csv_file(const std::string& path);

}  // namespace rlx
