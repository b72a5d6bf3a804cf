#pragma once
// CSV: writing with deterministic number formatting (the shortest decimal that reads back
// to the same double, fmt's "{}"), so identical runs give identical bytes; and reading back.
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

// Throws std::runtime_error naming the file and line for an unreadable or ragged CSV.
CsvTable parse_csv(const std::string& text, const std::string& what);
CsvTable read_csv_file(const std::string& path);

}  // namespace rlx
