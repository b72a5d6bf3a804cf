#include "results/csv.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rlx {

std::string csv_escape(const std::string& v) {
  // '\r' too: parse_csv drops it outside quotes (CRLF files), so an unquoted one would not
  // read back (fuzz/regressions/fuzz_csv/carriage_return_in_quoted_cell).
  if (v.find_first_of(",\"\n\r") == std::string::npos) return v;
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
}

CsvTable parse_csv(const std::string& text, const std::string& what) {
  CsvTable t;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false, any = false;
  int line = 1;
  auto end_row = [&]() {
    row.push_back(cell);
    cell.clear();
    if (t.header.empty()) {
      t.header = row;
    } else if (row.size() != t.header.size()) {
      throw std::runtime_error(what + ":" + std::to_string(line) + ": " +
                               std::to_string(row.size()) + " cells, the header has " +
                               std::to_string(t.header.size()));
    } else {
      t.rows.push_back(row);
    }
    row.clear();
    any = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
      any = true;
    } else if (c == ',') {
      row.push_back(cell);
      cell.clear();
      any = true;
    } else if (c == '\n') {
      end_row();
      ++line;
    } else if (c != '\r') {
      cell += c;
      any = true;
    }
  }
  if (quoted) throw std::runtime_error(what + ": unterminated quoted cell");
  if (any || !cell.empty()) end_row();
  if (t.header.empty()) throw std::runtime_error(what + ": empty file, expected a CSV header");
  return t;
}

CsvTable read_csv_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_csv(ss.str(), path);
}

}  // namespace rlx
