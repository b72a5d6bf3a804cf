#pragma once
// The pieces of HTML that rlx report writes: escaped text, tables from CSV, images as
// base64 data URIs (so a report is one self-contained file).
#include <string>
#include <vector>

#include "results/table/csv.hpp"

namespace rlx {

// & < > " ' as entities: safe in element content and in quoted attribute values.
std::string html_escape(const std::string& text);

// RFC 4648 base64 with padding.
std::string base64_encode(const std::string& bytes);

// <table class="data" id="ID"> with a header row and one row per CSV row, cells escaped;
// long numbers shown to 6 significant digits, the exact value in the cell's title. Inside a
// <div class="table-wrap">, which scrolls sideways when the table is wider than the page
// (the 18 control-metric columns of the crane), so no column is cut off.
std::string html_table(const std::string& id, const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows);
std::string html_table(const std::string& id, const CsvTable& table);

// <figure><img class="plot" id="ID" src="data:image/png;base64,..."><figcaption>...
std::string html_png_figure(const std::string& id, const std::string& png,
                            const std::string& caption);

}  // namespace rlx
