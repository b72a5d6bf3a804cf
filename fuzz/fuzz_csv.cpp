// Fuzz target: the CSV reader (results/table/csv: what rlx diff, merge and report read). Text ->
// CsvTable; a table that parses must survive a write (csv_escape) / read round trip
// unchanged. Expected error: the reader's std::runtime_error naming the input (ragged row,
// unterminated quote, empty file); a subclass of it or any other type is a finding.
#include <typeinfo>

#include "fuzz/fuzz_support.hpp"
#include "results/table/csv.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  rlx::fuzz::silence();
  return 0;
}

namespace {

std::string write_csv(const rlx::CsvTable& t) {
  auto row_text = [](const std::vector<std::string>& cells) {
    std::string s;
    for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? "," : "") + rlx::csv_escape(cells[i]);
    return s + "\n";
  };
  std::string text = row_text(t.header);
  for (const auto& r : t.rows) text += row_text(r);
  return text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rlx::CsvTable t;
  try {
    t = rlx::parse_csv(rlx::fuzz::as_text(data, size), "fuzz.csv");
  } catch (const std::runtime_error& e) {
    if (typeid(e) != typeid(std::runtime_error)) throw;
    return 0;
  }
  const rlx::CsvTable again = rlx::parse_csv(write_csv(t), "round trip");
  if (again.header != t.header || again.rows != t.rows) __builtin_trap();
  return 0;
}
