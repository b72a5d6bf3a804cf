// The option schema every plant, reward term and learner declares its parameters with
// (core/config/schema.hpp): strict reading, defaults, the resolved text, nesting.
#include <catch2/catch.hpp>

#include "core/config/schema.hpp"

using namespace rlx;

namespace {

enum class Shape { kRound, kSquare };

struct Inner {
  double rate = 3e-4;
  std::vector<int> hidden{64, 64};
};

struct Outer {
  int steps = 10;
  bool on = false;
  Shape shape = Shape::kRound;
  std::string formula = "x";
  Inner inner;
};

Schema<Inner> inner_schema() {
  Schema<Inner> s("inner");
  s.number("rate", &Inner::rate, "", "step size", 0, 1)
      .int_list("hidden", &Inner::hidden, "hidden sizes", 1, 1e6);
  return s;
}

const Schema<Outer>& outer_schema() {
  static const Schema<Outer> s = [] {
    Schema<Outer> t("learner demo");
    t.integer("steps", &Outer::steps, "a count", 1, 1e6, "steps")
        .boolean("on", &Outer::on, "a switch")
        .choice("shape", &Outer::shape, {{"round", Shape::kRound}, {"square", Shape::kSquare}},
                "a word")
        .expression("formula", &Outer::formula, "a formula")
        .include(inner_schema(), &Outer::inner)
        .default_for("rate", "1e-3");
    return t;
  }();
  return s;
}

std::string key_of(const OptionValues& v) {
  try {
    outer_schema().read(v, "learner");
  } catch (const ConfigError& e) {
    return e.key() + ": " + e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("Schema reads strictly into the bound members", "[unit][schema]") {
  const Schema<Outer>& s = outer_schema();
  const Outer d = s.read({}, "learner");
  CHECK(d.steps == 10);
  CHECK(d.inner.rate == 1e-3);  // default_for beats the in-class initialiser
  CHECK(d.inner.hidden == std::vector<int>{64, 64});

  const Outer o = s.read({{"steps", "2e3"},
                          {"on", "true"},
                          {"shape", "square"},
                          {"rate", "pi/10"},
                          {"hidden", "[8, 4]"}},
                         "learner");
  CHECK(o.steps == 2000);
  CHECK(o.on);
  CHECK(o.shape == Shape::kSquare);
  CHECK(o.inner.rate == Approx(0.3141592653589793));
  CHECK(o.inner.hidden == std::vector<int>{8, 4});

  CHECK_THAT(key_of({{"steps", "1.5"}}),
             Catch::StartsWith("learner.steps") && Catch::Contains("not a whole number"));
  CHECK_THAT(key_of({{"stepz", "3"}}),
             Catch::StartsWith("learner.stepz") && Catch::Contains("did you mean 'steps'"));
  CHECK_THAT(key_of({{"rate", "2"}}),
             Catch::StartsWith("learner.rate") && Catch::Contains("out of range"));
  CHECK_THAT(key_of({{"shape", "sqare"}}),
             Catch::StartsWith("learner.shape") && Catch::Contains("did you mean 'square'"));
  CHECK_THAT(key_of({{"on", "maybe"}}), Catch::StartsWith("learner.on"));
  CHECK_THAT(key_of({{"hidden", "[8,, 4]"}}), Catch::StartsWith("learner.hidden"));
  CHECK_THAT(key_of({{"hidden", "[8, 0]"}}), Catch::StartsWith("learner.hidden"));
}

TEST_CASE("Schema describes its defaults and writes values that read back", "[unit][schema]") {
  const Schema<Outer>& s = outer_schema();
  const auto info = s.describe();
  REQUIRE(info.size() == 6);
  CHECK(info[0].name == "steps");
  CHECK(info[0].kind == OptionKind::integer);
  CHECK(info[0].unit == "steps");
  CHECK(info[2].choices == std::vector<std::string>{"round", "square"});
  CHECK(info[4].default_value == "1e-3");  // as default_for wrote it
  CHECK(info[5].default_value == "[64, 64]");

  const Outer o = s.read({{"steps", "7"}, {"shape", "square"}, {"rate", "0.25"}}, "learner");
  const OptionValues w = s.write(o);
  CHECK(s.write(s.read(w, "learner")) == w);
  check_option_values(info, w, "learner", "learner demo");  // the untyped check agrees
  CHECK_THROWS_AS(check_option_values(info, {{"steps", "0.5"}}, "learner", "learner demo"),
                  ConfigError);

  const OptionValues canon = canonical_option_values(info, {{"rate", "3e-4"}, {"steps", "1e2"}});
  CHECK(canon == OptionValues{{"rate", "0.0003"}, {"steps", "100"}});
  CHECK(list_items_text("[]", "[1]").empty());
  CHECK(list_items_text(" [a , b] ", "[1]") == std::vector<std::string>{"a", "b"});
}
