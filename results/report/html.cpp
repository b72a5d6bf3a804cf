#include "results/report/html.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

namespace rlx {

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  return out;
}

std::string base64_encode(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (rest == 2) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {

// A number written in full round-trip precision (-96.40449005163956) reads badly in a table:
// show 6 significant digits and keep the exact value as the cell's tooltip.
std::string table_cell(const std::string& cell) {
  if (cell.size() <= 8) return "<td>" + html_escape(cell) + "</td>";
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size() || !std::isfinite(v))
    return "<td>" + html_escape(cell) + "</td>";
  return "<td title=\"" + html_escape(cell) + "\">" + html_escape(fmt::format("{:.6g}", v)) +
         "</td>";
}

}  // namespace

std::string html_table(const std::string& id, const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows) {
  std::string out = "<div class=\"table-wrap\">\n<table class=\"data\" id=\"" + html_escape(id) +
                    "\">\n<thead><tr>";
  for (const auto& h : header) out += "<th>" + html_escape(h) + "</th>";
  out += "</tr></thead>\n<tbody>\n";
  for (const auto& row : rows) {
    out += "<tr>";
    for (const auto& cell : row) out += table_cell(cell);
    out += "</tr>\n";
  }
  return out + "</tbody>\n</table>\n</div>\n";
}

std::string html_table(const std::string& id, const CsvTable& table) {
  return html_table(id, table.header, table.rows);
}

std::string html_png_figure(const std::string& id, const std::string& png,
                            const std::string& caption) {
  return "<figure><img class=\"plot\" id=\"" + html_escape(id) + "\" alt=\"" +
         html_escape(caption) + "\" src=\"data:image/png;base64," + base64_encode(png) +
         "\"><figcaption>" + html_escape(caption) + "</figcaption></figure>\n";
}

}  // namespace rlx
