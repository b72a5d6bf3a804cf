#include "results/report/report_html.hpp"

#include <filesystem>
#include <stdexcept>

#include "results/report/html.hpp"
#include "results/report/report_parts.hpp"

namespace rlx {
namespace {

constexpr const char* kStyle =
    R"(body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#111}
h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}
.table-wrap{max-width:100%;overflow-x:auto}
table.data{border-collapse:collapse;font-size:.85em;margin:.5em 0}
table.data th,table.data td{border:1px solid #bbb;padding:.2em .5em;text-align:right}
table.data th{background:#eee}table.data td:first-child{text-align:left}
figure{margin:1em 0}img.plot{max-width:100%;height:auto;border:1px solid #ddd}
figcaption{font-size:.85em;color:#444}pre{background:#f6f6f6;padding:.8em;overflow-x:auto;font-size:.8em}
details{margin:.4em 0}summary{cursor:pointer;font-weight:bold}.note{color:#555;font-size:.9em})";

}  // namespace

std::string build_report_html(const std::string& dir_text) {
  const std::filesystem::path dir(dir_text);
  if (!std::filesystem::is_directory(dir))
    throw std::runtime_error("'" + dir_text + "': no such directory");
  const bool sweep = std::filesystem::is_directory(dir / "trials");
  std::filesystem::path named = std::filesystem::absolute(dir).lexically_normal();
  if (named.filename().empty()) named = named.parent_path();  // "runs/x/"
  const std::string title = "rlx report: " + named.filename().string();
  const std::string body = sweep ? report::sweep_body(dir) : report::train_body(dir);
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         html_escape(title) + "</title>\n<style>\n" + kStyle + "\n</style>\n</head>\n<body>\n<h1>" +
         html_escape(title) + "</h1>\n" + body + "</body>\n</html>\n";
}

}  // namespace rlx
