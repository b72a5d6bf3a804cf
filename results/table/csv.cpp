#include "results/table/csv.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <utility>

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

namespace {

// RFC 4180 text -> CsvTable, fed in pieces (a file is read in 64 KiB chunks), so that what
// it holds is bounded by kMaxCsvLineBytes and kMaxCsvRows, never by the input's length.
class CsvParser {
 public:
  explicit CsvParser(std::string what) : what_(std::move(what)) {}

  void feed(std::string_view text) {
    for (const char c : text) take(c);
  }

  CsvTable finish() {
    if (quote_pending_) quoted_ = quote_pending_ = false;  // the closing quote ended the text
    if (quoted_) throw std::runtime_error(what_ + ": unterminated quoted cell");
    if (any_ || !cell_.empty()) end_row();
    if (t_.header.empty()) throw std::runtime_error(what_ + ": empty file, expected a CSV header");
    return std::move(t_);
  }

 private:
  void take(char c) {
    if (++row_bytes_ > kMaxCsvLineBytes)
      throw std::runtime_error(
          fmt::format("{}:{}: a line longer than {} MiB (the CSV line limit); expected a CSV table",
                      what_, line_, kMaxCsvLineBytes >> 20));
    if (quote_pending_) {  // a '"' inside quotes: "" is a quote, anything else closes them
      quote_pending_ = false;
      if (c == '"') {
        cell_ += '"';
        return;
      }
      quoted_ = false;
    } else if (quoted_) {
      if (c == '"')
        quote_pending_ = true;
      else
        cell_ += c;
      return;
    }
    if (c == '"') {
      quoted_ = true;
      any_ = true;
    } else if (c == ',') {
      row_.push_back(std::move(cell_));
      cell_.clear();
      any_ = true;
    } else if (c == '\n') {
      end_row();
      ++line_;
    } else if (c != '\r') {
      cell_ += c;
      any_ = true;
    }
  }

  void end_row() {
    row_.push_back(std::move(cell_));
    cell_.clear();
    row_bytes_ = 0;
    if (t_.header.empty()) {
      t_.header = std::move(row_);
    } else if (row_.size() != t_.header.size()) {
      throw std::runtime_error(what_ + ":" + std::to_string(line_) + ": " +
                               std::to_string(row_.size()) + " cells, the header has " +
                               std::to_string(t_.header.size()));
    } else if (t_.rows.size() >= kMaxCsvRows) {
      throw std::runtime_error(fmt::format(
          "{}: more than {} rows (the CSV row limit); expected a table of at most that many", what_,
          kMaxCsvRows));
    } else {
      t_.rows.push_back(std::move(row_));
    }
    row_.clear();
    any_ = false;
  }

  std::string what_;
  CsvTable t_;
  std::vector<std::string> row_;
  std::string cell_;
  bool quoted_ = false, quote_pending_ = false, any_ = false;
  int line_ = 1;
  std::size_t row_bytes_ = 0;  // of the row being read, its quoted line breaks included
};

}  // namespace

CsvTable parse_csv(const std::string& text, const std::string& what) {
  CsvParser p(what);
  p.feed(text);
  return p.finish();
}

CsvTable read_csv_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error("'" + path + "' is a directory; expected a CSV file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open '" + path + "'");
  CsvParser p(path);
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    p.feed(std::string_view(buf, static_cast<std::size_t>(in.gcount())));
  }
  return p.finish();
}

}  // namespace rlx
