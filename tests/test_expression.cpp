#include <catch2/catch.hpp>
#include <cmath>

#include "core/expr/expression.hpp"
#include "core/random/distribution.hpp"

using namespace rlx;

TEST_CASE("formulas bind variables by address and see updates", "[unit][expr]") {
  VarTable vars;
  const int x = vars.add("x", 1.0);
  vars.add("xd", 0.5);
  Expression e("abs(x - xd) > 0.6", vars);
  CHECK(e.eval() == 0.0);
  vars[x] = 1.2;
  CHECK(e.eval() == 1.0);
}

TEST_CASE("wrap, clip, sq and pi helpers", "[unit][expr]") {
  VarTable vars;
  const int a = vars.add("a", 3.0 * M_PI / 2.0);
  Expression w("wrap(a)", vars);
  CHECK(w.eval() == Approx(-M_PI / 2.0).margin(1e-15));
  vars[a] = M_PI;
  CHECK(w.eval() == Approx(M_PI));  // (-pi, pi]: pi stays pi
  vars[a] = -M_PI;
  CHECK(w.eval() == Approx(M_PI));
  CHECK(Expression("clip(a, -1, 2)", vars).eval() == -1.0);
  CHECK(Expression("sq(3) + pi", vars).eval() == Approx(9.0 + M_PI));
  CHECK(Expression("a < 0 ? 1 : 2", vars).eval() == 1.0);
}

TEST_CASE("an unknown name in a formula suggests the nearest variable", "[unit][expr]") {
  VarTable vars;
  vars.add("theta");
  vars.add("omega");
  try {
    Expression e("cos(thta)", vars);
    FAIL("expected an error");
  } catch (const ExpressionError& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Catch::Contains("cos(thta)"));
    CHECK_THAT(msg, Catch::Contains("did you mean 'theta'"));
  }
  CHECK_THROWS_AS(Expression("theta +", vars), ExpressionError);
}

TEST_CASE("a list of formulas is evaluated in one pass", "[unit][expr]") {
  VarTable vars;
  vars.add("theta", 0.3);
  vars.add("omega", -2.0);
  ExpressionList list({"cos(theta)", "sin(theta)", "omega"}, vars);
  REQUIRE(list.size() == 3);
  double out[3];
  list.eval(out);
  CHECK(out[0] == Approx(std::cos(0.3)));
  CHECK(out[1] == Approx(std::sin(0.3)));
  CHECK(out[2] == -2.0);
}

TEST_CASE("identifiers_in skips numbers with exponents", "[unit][expr]") {
  const auto ids = identifiers_in("1e-3*x + 2.5E+2*exp(y_1)");
  REQUIRE(ids.size() == 3);
  CHECK(ids[0] == "x");
  CHECK(ids[1] == "exp");
  CHECK(ids[2] == "y_1");
}

TEST_CASE("distribution strings", "[unit][expr]") {
  Rng rng(7);
  const Distribution c = parse_distribution("-pi/4");
  CHECK(c.kind == Distribution::Kind::constant);
  CHECK(c.sample(rng) == Approx(-M_PI / 4));

  const Distribution u = parse_distribution("uniform(-0.05, 0.05)");
  REQUIRE(u.kind == Distribution::Kind::uniform);
  for (int i = 0; i < 1000; ++i) {
    const double v = u.sample(rng);
    CHECK((v >= -0.05 && v < 0.05));
  }
  const Distribution n = parse_distribution("normal(1, 0.5)");
  double sum = 0, sq = 0;
  const int N = 20000;
  for (int i = 0; i < N; ++i) {
    const double v = n.sample(rng);
    sum += v;
    sq += v * v;
  }
  const double mean = sum / N, var = sq / N - mean * mean;
  CHECK(mean == Approx(1.0).margin(0.02));
  CHECK(std::sqrt(var) == Approx(0.5).margin(0.02));

  const Distribution ch = parse_distribution("choice(-1, 1)");
  int minus = 0;
  for (int i = 0; i < 1000; ++i) minus += ch.sample(rng) == -1.0;
  CHECK(minus > 400);
  CHECK(minus < 600);
  CHECK(parse_distribution("uniform(-pi, pi)").args[1] == Approx(M_PI));

  CHECK_THROWS_WITH(parse_distribution("uniform(1)"), Catch::Contains("two arguments"));
  CHECK_THROWS_WITH(parse_distribution("normal(0, -1)"), Catch::Contains("sigma >= 0"));
  CHECK_THROWS_WITH(parse_distribution("unifrom(0, 1)"), Catch::Contains("expected a number"));
}

TEST_CASE("the RNG is reproducible and streams differ", "[unit][rng]") {
  Rng a(42), b(42), c(Rng::derive_seed(42, 1));
  for (int i = 0; i < 100; ++i) CHECK(a.next_u64() == b.next_u64());
  Rng d(42);
  int same = 0;
  for (int i = 0; i < 100; ++i) same += d.next_u64() == c.next_u64();
  CHECK(same == 0);
  // State round trip, including the spare normal.
  Rng e(3);
  e.normal();
  const auto st = e.state();
  const double n1 = e.normal(), u1 = e.uniform01();
  Rng f(0);
  f.set_state(st);
  CHECK(f.normal() == n1);
  CHECK(f.uniform01() == u1);
}
