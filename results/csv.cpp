#include "results/csv.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace rlx {

std::string csv_escape(const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string out = "\"";
  for (char c : v) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

CsvWriter::CsvWriter(const std::vector<std::string>& header) : columns_(header.size()) {
  for (std::size_t i = 0; i < header.size(); ++i) text_ += (i ? "," : "") + csv_escape(header[i]);
  text_ += '\n';
}

void CsvWriter::separator() {
  if (cell_ >= columns_) throw std::logic_error("CSV row has more cells than the header");
  if (cell_++ > 0) text_ += ',';
}

CsvWriter& CsvWriter::add(double v) {
  separator();
  text_ += fmt::format("{}", v);
  return *this;
}
CsvWriter& CsvWriter::add(long v) {
  separator();
  text_ += fmt::format("{}", v);
  return *this;
}
CsvWriter& CsvWriter::add(const std::string& v) {
  separator();
  text_ += csv_escape(v);
  return *this;
}
void CsvWriter::end_row() {
  if (cell_ != columns_) throw std::logic_error("CSV row has fewer cells than the header");
  text_ += '\n';
  cell_ = 0;
  ++rows_;
}

}  // namespace rlx
