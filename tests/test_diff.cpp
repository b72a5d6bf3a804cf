#include <catch2/catch.hpp>

#include "results/table/csv.hpp"
#include "results/table/diff.hpp"

using namespace rlx;

TEST_CASE("CSV parsing handles quotes and rejects ragged rows", "[unit][diff]") {
  const CsvTable t = parse_csv("a,b\n1,\"x, \"\"y\"\"\"\n2,z\n", "t.csv");
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[0][1] == "x, \"y\"");
  CHECK_THROWS_WITH(parse_csv("a,b\n1\n", "t.csv"), Catch::Contains("t.csv:2: 1 cells"));
  CHECK_THROWS_WITH(parse_csv("", "e.csv"), Catch::Contains("empty file"));
}

TEST_CASE("a written CSV cell reads back, carriage returns included", "[unit][diff]") {
  // Found by fuzz_csv: an unquoted '\r' was dropped by the reader (which skips CRLF's '\r').
  for (const char* text : {"a\rb", "\r", "x,y", "say \"hi\"", "two\nlines"}) {
    const std::string cell = text;
    CsvWriter w({"key", "value"});
    w.add(cell).add(cell).end_row();
    const CsvTable t = parse_csv(w.text(), "t.csv");
    REQUIRE(t.rows.size() == 1);
    CHECK(t.header == std::vector<std::string>{"key", "value"});
    CHECK(t.rows[0] == std::vector<std::string>{cell, cell});
  }
}

TEST_CASE("diff matches rows by key, within tolerance, and skips time columns", "[unit][diff]") {
  const CsvTable a =
      parse_csv("seed,lr,return,wall_s,status\n0,1e-3,-150.0,2.5,ok\n1,1e-3,-160,2.1,ok\n", "a");
  const CsvTable b = parse_csv(
      "seed,lr,return,wall_s,status\n1,0.001,-160.0000001,9.9,ok\n0,1e-3,-150,0.1,ok\n", "b");
  DiffOptions opt;
  opt.keys = {"seed"};
  opt.rtol = 1e-6;
  CHECK(diff_tables(a, b, opt).empty());  // 1e-3 == 0.001; row order differs; wall_s ignored
  opt.rtol = 1e-12;
  auto d = diff_tables(a, b, opt);
  REQUIRE(d.size() == 1);
  CHECK(d[0].row == "seed=1");
  CHECK(d[0].column == "return");
  opt.rtol = 1e-6;
  opt.include = {"wall_s"};
  CHECK(diff_tables(a, b, opt).size() == 2);

  const CsvTable c = parse_csv("seed,lr,return,wall_s,status\n0,1e-3,-150,2.5,failed: nan\n", "c");
  opt.include.clear();
  d = diff_tables(a, c, opt);
  REQUIRE(d.size() == 2);  // status text differs for seed 0; seed 1 is missing from c
  CHECK(d[0].column == "status");
  CHECK(d[1].row == "seed=1");
  CHECK(d[1].b == "missing");
  opt.keys = {"nope"};
  CHECK_THROWS_AS(diff_tables(a, b, opt), std::invalid_argument);
  CHECK(is_time_column("train_wall_s"));
  CHECK(is_time_column("steps_per_s"));
  CHECK_FALSE(is_time_column("mean_return"));
}
