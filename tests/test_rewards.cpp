// Reward terms against values worked out by hand (the literals were computed separately
// from each seed equation), plus the registry's documentation and its error messages.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/config_error.hpp"
#include "core/expr/var_table.hpp"
#include "core/random/distribution.hpp"
#include "rewards/registry.hpp"
#include "rewards/term_support.hpp"

using rlx::ConfigError;
using rlx::RewardConfig;
using rlx::VarTable;
using Approx = Catch::Detail::Approx;

namespace {

using Values = std::vector<std::pair<std::string, std::string>>;

RewardConfig node(const std::string& term, Values values = {}) {
  RewardConfig c;
  c.term = term;
  c.values = std::move(values);
  return c;
}

double eval(const RewardConfig& cfg, VarTable& vars) {
  return rlx::build_reward(cfg, vars)->evaluate();
}

// The ConfigError a build throws; fails the test when none is thrown.
ConfigError build_error(const RewardConfig& cfg, VarTable& vars) {
  try {
    rlx::build_reward(cfg, vars);
  } catch (const ConfigError& e) {
    return e;
  }
  FAIL("expected a ConfigError for term '" << cfg.term << "'");
  return ConfigError("", "");
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// Cart-pole names as the env lays them out: states with prev_ twins, input, goals.
VarTable cartpole_table() {
  VarTable v;
  for (const char* n : {"x", "v", "theta", "omega"}) v.add(n);
  for (const char* n : {"prev_x", "prev_v", "prev_theta", "prev_omega"}) v.add(n);
  v.add("u");
  v.add("xd");
  v.add("od");
  v.add("t");
  v.add("step");
  return v;
}

void set(VarTable& v, const std::string& name, double value) { v[v.find(name)] = value; }

}  // namespace

TEST_CASE("reward registry is sorted, unique and documented", "[unit][rewards]") {
  const auto& reg = rlx::reward_registry();
  REQUIRE(reg.size() == 21);
  for (std::size_t i = 1; i < reg.size(); ++i) CHECK(reg[i - 1].name < reg[i].name);
  for (const auto& spec : reg) {
    INFO(spec.name);
    CHECK(!spec.summary.empty());
    CHECK(!spec.formula.empty());
    CHECK(!spec.seed.empty());
    CHECK(spec.make != nullptr);
    CHECK(&rlx::find_reward(spec.name) == &spec);
    for (const auto& p : spec.params) {
      INFO(p.name);
      CHECK(!p.doc.empty());
      if (p.kind == rlx::OptionKind::number) {
        CHECK_NOTHROW(rlx::parse_constant(p.default_value));
      }
    }
  }
}

TEST_CASE("every leaf term builds from its defaults", "[unit][rewards]") {
  // A table holding every default variable name, so only required params need a value.
  VarTable v;
  for (const char* n :
       {"x", "xd", "od", "theta", "omega", "u", "theta_p", "dtheta_p", "phi_dw", "dphi_dw",
        "theta_r", "dtheta_r", "dphi_rw", "y", "x_goal", "y_goal",
        // the crane terms' defaults (plant crane's outputs, inputs, a define)
        "delta", "q8", "t1", "t2", "t3", "l_z", "l_z0", "u1", "u2", "u3", "u4", "u7", "u8"})
    v.add(n, 0.1);
  for (const char* n : {"prev_x", "prev_y", "prev_theta", "prev_omega"}) v.add(n, 0.2);
  for (const auto& spec : rlx::reward_registry()) {
    if (spec.combinator) continue;
    INFO(spec.name);
    RewardConfig c = node(spec.name);
    for (const auto& p : spec.params)
      if (p.required) c.values.emplace_back(p.name, "x - xd");
    CHECK(std::isfinite(eval(c, v)));
  }
}

TEST_CASE("exponential: linear, quadratic and offset variants", "[unit][rewards]") {
  VarTable v = cartpole_table();
  set(v, "x", 0.3);
  set(v, "xd", 0.5);  // e = -0.2
  // 001 eq. (3.6): exp(-|x - xd|).
  CHECK(eval(node("exponential", {{"error", "x - xd"}}), v) == Approx(0.8187307530779818));
  CHECK(eval(node("exponential", {{"error", "x - xd"}, {"scale", "0.5"}}), v) ==
        Approx(0.6703200460356393));
  CHECK(
      eval(node("exponential", {{"error", "x - xd"}, {"scale", "1/2"}, {"argument", "quadratic"}}),
           v) == Approx(0.8521437889662113));
  // Figure 3.5's offset variants: 0.1 + 0.9 exp(.).
  CHECK(eval(node("exponential", {{"error", "x - xd"}, {"scale", "0.5"}, {"offset", "0.1"}}), v) ==
        Approx(0.7032880414320754));
  CHECK(eval(node("exponential", {{"error", "x - xd"},
                                  {"scale", "0.5"},
                                  {"offset", "0.1"},
                                  {"argument", "quadratic"}}),
             v) == Approx(0.8669294100695902));
  // The offset form keeps r(0) = 1 and tends to the offset far away.
  auto with_offset = rlx::build_reward(
      node("exponential", {{"error", "x - xd"}, {"scale", "0.1"}, {"offset", "0.1"}}), v);
  set(v, "x", 0.5);
  CHECK(with_offset->evaluate() == Approx(1.0));
  set(v, "x", -0.65);
  CHECK(with_offset->evaluate() == Approx(0.1).margin(1e-4));
  CHECK(with_offset->evaluate() > 0.1);
}

TEST_CASE("linear_decay: power, clipping and 001 eq. (3.7)", "[unit][rewards]") {
  VarTable v = cartpole_table();
  set(v, "x", 0.65);
  set(v, "xd", 0.0);
  CHECK(eval(node("linear_decay", {{"error", "x - xd"}, {"scale", "1.3"}, {"power", "2"}}), v) ==
        Approx(0.25));
  CHECK(eval(node("linear_decay", {{"error", "x - xd"}, {"scale", "1.3"}}), v) == Approx(0.5));
  CHECK(eval(node("linear_decay", {{"error", "x"}, {"scale", "1.3"}, {"power", "0.5"}}), v) ==
        Approx(0.7071067811865476));
  set(v, "x", 2.0);
  CHECK(eval(node("linear_decay", {{"error", "x - xd"}, {"scale", "1.3"}, {"power", "2"}}), v) ==
        0.0);
  CHECK(eval(node("linear_decay",
                  {{"error", "x - xd"}, {"scale", "1.3"}, {"power", "2"}, {"clip_at_zero", "0"}}),
             v) == Approx(0.28994082840236673));
  // (3.7): r_theta = 1 - |theta| / pi, as linear_decay with scale pi.
  set(v, "theta", -M_PI / 4);
  CHECK(eval(node("linear_decay", {{"error", "theta"}, {"scale", "pi"}}), v) == Approx(0.75));

  const auto e = build_error(
      node("linear_decay", {{"error", "x"}, {"power", "1.5"}, {"clip_at_zero", "0"}}), v);
  CHECK(e.key() == "reward.power");
  CHECK(build_error(node("linear_decay", {{"error", "x"}, {"clip_at_zero", "2"}}), v).key() ==
        "reward.clip_at_zero");
}

TEST_CASE("sparse: inside the band (inclusive) and outside", "[unit][rewards]") {
  VarTable v = cartpole_table();
  auto r = rlx::build_reward(node("sparse", {{"error", "x - xd"}, {"threshold", "0.25"}}), v);
  auto custom = rlx::build_reward(
      node("sparse", {{"error", "x"}, {"threshold", "0.25"}, {"inside", "2"}, {"outside", "-1"}}),
      v);
  set(v, "x", 0.2);
  CHECK(r->evaluate() == 1.0);
  CHECK(custom->evaluate() == 2.0);
  set(v, "x", -0.25);  // exactly on the threshold (0.25 is exact in binary)
  CHECK(r->evaluate() == 1.0);
  set(v, "x", 0.3);
  CHECK(r->evaluate() == 0.0);
  CHECK(custom->evaluate() == -1.0);
}

TEST_CASE("cartpole_rx, cartpole_rtheta (wrap near +-pi) and combined", "[unit][rewards]") {
  VarTable v = cartpole_table();
  auto rx = rlx::build_reward(node("cartpole_rx"), v);
  auto rt = rlx::build_reward(node("cartpole_rtheta"), v);
  auto both = rlx::build_reward(node("cartpole_combined"), v);

  set(v, "x", 0.3);
  set(v, "xd", -0.35);  // |x - xd| = 0.65 = s_x / 2
  CHECK(rx->evaluate() == Approx(0.25));

  SECTION("swing down: theta_d = pi") {
    set(v, "od", -1);
    set(v, "theta", -3.0);  // wrap(-3 - pi) = pi - 3 = 0.14159...
    CHECK(rt->evaluate() == Approx(0.91189065278104));
    set(v, "theta", 3.1);  // wrap(3.1 - pi) = -0.0416
    CHECK(rt->evaluate() == Approx(0.9736965748028662));
    set(v, "theta", M_PI);
    CHECK(rt->evaluate() == Approx(1.0));
    set(v, "theta", 0.0);
    CHECK(rt->evaluate() == Approx(0.0).margin(1e-15));
  }
  SECTION("swing up: theta_d = 0") {
    set(v, "od", 1);
    set(v, "theta", -M_PI + 0.1);  // |theta| = pi - 0.1 -> (0.1 / pi)^2
    CHECK(rt->evaluate() == Approx(0.0010132118364233778));
    set(v, "theta", M_PI - 0.1);
    CHECK(rt->evaluate() == Approx(0.0010132118364233778));
    set(v, "theta", 2 * M_PI + 0.5);  // unwrapped angle folds to 0.5
    CHECK(rt->evaluate() == Approx(0.7070204097267937));
    CHECK(both->evaluate() == Approx(0.25 * 0.7070204097267937));
  }
  SECTION("other variable names and scales") {
    VarTable w;
    w.add("pos", 0.13);
    w.add("target", 0.0);
    CHECK(eval(node("cartpole_rx", {{"x", "pos"}, {"xd", "target"}, {"scale_x", "0.26"}}), w) ==
          Approx(0.25));
  }
}

TEST_CASE("meur_longitudinal and meur_lateral on normalised states", "[unit][rewards]") {
  VarTable v;
  v.add("theta_p", 0.25);   // / 0.5  -> 0.5
  v.add("dtheta_p", 2.5);   // / 5    -> 0.5
  v.add("phi_dw", 2.0);     // / 10   -> 0.2
  v.add("dphi_dw", -25.0);  // / 50   -> -0.5
  v.add("phi_goal", 2.0);
  // P_pa = -0.5, P_pv = -0.5, R_d = 1 - 0.2 = 0.8: R = -0.5 - 0.05 + 0.8.
  CHECK(eval(node("meur_longitudinal"), v) == Approx(0.25));
  // At the destination R_d = 1.
  CHECK(eval(node("meur_longitudinal", {{"phi_dp", "phi_goal"}}), v) == Approx(0.45));
  CHECK(eval(node("meur_longitudinal",
                  {{"w_pa", "2"}, {"w_pv", "0"}, {"w_d", "0.5"}, {"range_theta_p", "0.25"}}),
             v) == Approx(-2.0 + 0.4));

  VarTable l;
  l.add("theta_r", -0.1);    // -> -0.2
  l.add("dtheta_r", 1.0);    // -> 0.2
  l.add("dphi_rw", -100.0);  // -> -2
  CHECK(eval(node("meur_lateral"), l) == Approx(-0.2 - 0.1 * (0.04 + 4.0)));
  CHECK(eval(node("meur_lateral", {{"range_dphi_rw", "200"}, {"w_rv", "1"}}), l) ==
        Approx(-0.2 - (0.04 + 0.25)));
}

TEST_CASE("rename_to_prev renames whole identifiers that have a prev_ twin", "[unit][rewards]") {
  VarTable v;
  for (const char* n : {"x", "y", "x_goal", "xx", "prev_x", "prev_y"}) v.add(n);
  using rlx::reward_detail::rename_to_prev;
  int n = 0;
  CHECK(rename_to_prev("sqrt((x - x_goal)^2 + (y - y_goal)^2)", v, &n) ==
        "sqrt((prev_x - x_goal)^2 + (prev_y - y_goal)^2)");
  CHECK(n == 2);
  CHECK(rename_to_prev("x+xx+x1+1e-3*x+2.5E+2x", v, &n) == "prev_x+xx+x1+1e-3*prev_x+2.5E+2prev_x");
  CHECK(n == 3);
  CHECK(rename_to_prev("exp(-x_goal)", v, &n) == "exp(-x_goal)");
  CHECK(n == 0);
  CHECK(rename_to_prev("prev_x", v, &n) == "prev_x");  // no prev_prev_x: left alone
}

TEST_CASE("continuum rewards r1..r4 with d_prev from prev_ values", "[unit][rewards]") {
  // 003 goal (-0.2, 0.15); x_goal, y_goal are goals (no prev_ twin).
  VarTable v;
  v.add("x", -0.2 + 0.03);
  v.add("y", 0.15 + 0.04);  // d = 0.05 (3-4-5)
  v.add("prev_x", -0.2 + 0.06);
  v.add("prev_y", 0.15 + 0.08);  // d_prev = 0.1
  v.add("x_goal", -0.2);
  v.add("y_goal", 0.15);
  v.add("dist", 0.0);
  v.add("prev_dist", 0.0);

  CHECK(eval(node("continuum_r1"), v) == Approx(-0.0025));
  CHECK(eval(node("continuum_r3"), v) == Approx(-0.035));
  CHECK(eval(node("continuum_r3", {{"weight", "2"}}), v) == Approx(-0.1));

  auto r2 = rlx::build_reward(node("continuum_r2"), v);
  CHECK(r2->evaluate() == 1.0);  // closer
  std::swap(v[v.find("x")], v[v.find("prev_x")]);
  std::swap(v[v.find("y")], v[v.find("prev_y")]);
  CHECK(r2->evaluate() == -1.0);  // farther
  v[v.find("prev_x")] = v[v.find("x")];
  v[v.find("prev_y")] = v[v.find("y")];
  CHECK(r2->evaluate() == -0.5);  // unchanged

  // r4 on a distance variable set directly, to test the band edges exactly.
  auto r4 = rlx::build_reward(node("continuum_r4", {{"d", "dist"}}), v);
  auto r4_far_only =
      rlx::build_reward(node("continuum_r4", {{"d", "dist"}, {"stall_in_bands", "0"}}), v);
  auto r4_at = [&](double d, double d_prev) {
    set(v, "dist", d);
    set(v, "prev_dist", d_prev);
    return r4->evaluate();
  };
  CHECK(r4_at(0.02, 0.03) == 200.0);
  CHECK(r4_at(0.025, 0.03) == 200.0);  // bands are inclusive
  CHECK(r4_at(0.05, 0.06) == 150.0);
  CHECK(r4_at(0.08, 0.06) == 100.0);
  CHECK(r4_at(0.1, 0.2) == 100.0);
  CHECK(r4_at(0.3, 0.5) == Approx(20.0));  // 100 (d_prev - d)
  CHECK(r4_at(0.5, 0.3) == Approx(-20.0));
  CHECK(r4_at(0.3, 0.3) == -100.0);         // unchanged
  CHECK(r4_at(0.02, 0.02) == -100.0);       // unchanged inside a band (default)
  CHECK(r4_far_only->evaluate() == 200.0);  // ... or not, with stall_in_bands = 0
  set(v, "dist", 0.3);
  set(v, "prev_dist", 0.3);
  CHECK(r4_far_only->evaluate() == -100.0);

  // Default distance formula through the renamed prev_ formula: d = 0.05, d_prev = 0.1.
  VarTable w;
  w.add("x", -0.2 + 0.03);
  w.add("y", 0.15 + 0.04);
  w.add("prev_x", -0.2 + 0.18);
  w.add("prev_y", 0.15 + 0.24);  // d_prev = 0.3
  w.add("x_goal", -0.2);
  w.add("y_goal", 0.15);
  CHECK(eval(node("continuum_r4"), w) == 150.0);
  set(w, "x", -0.2 + 0.3);
  set(w, "y", 0.15 + 0.4);  // d = 0.5, d_prev = 0.3
  CHECK(eval(node("continuum_r4"), w) == Approx(-20.0));

  // A distance with no prev_ twin cannot have a previous value.
  const auto e = build_error(node("continuum_r2", {{"d", "abs(x_goal)"}}), w);
  CHECK(e.key() == "reward.d");
  CHECK(contains(e.what(), "prev_"));
  CHECK(build_error(node("continuum_r4", {{"band_150", "0.01"}}), w).key() == "reward.band_150");
}

TEST_CASE("gym_pendulum matches Gymnasium's Pendulum-v1 cost on the pre-step state",
          "[unit][rewards]") {
  VarTable v = cartpole_table();
  auto r = rlx::build_reward(node("gym_pendulum"), v);
  // Current values that must NOT be used.
  set(v, "theta", 0.1);
  set(v, "omega", -7.0);
  // Pre-step state and the applied torque, beyond the 2 N m clip:
  // -(angle_normalize(3.5)^2 + 0.1 * 4^2 + 0.001 * 2^2), computed with Gymnasium's
  // angle_normalize(x) = ((x + pi) % (2 pi)) - pi.
  set(v, "prev_theta", 3.5);
  set(v, "prev_omega", 4.0);
  set(v, "u", 3.0);
  CHECK(r->evaluate() == Approx(-9.350120454100328));
  set(v, "prev_theta", -0.4);
  set(v, "prev_omega", -0.5);
  set(v, "u", -1.5);  // inside the clip
  CHECK(r->evaluate() == Approx(-0.18724999999999992));
  // At +-pi the two foldings differ in sign only: same cost.
  set(v, "prev_omega", 0.0);
  set(v, "u", 0.0);
  set(v, "prev_theta", M_PI);
  CHECK(r->evaluate() == Approx(-M_PI * M_PI));
}

TEST_CASE("expr: formulas with helpers, goals and prev_ values", "[unit][rewards]") {
  VarTable v = cartpole_table();
  set(v, "x", 0.3);
  set(v, "prev_x", 0.1);
  set(v, "xd", 0.5);
  set(v, "theta", 2 * M_PI + 0.25);
  CHECK(eval(node("expr", {{"formula", "-sq(x - xd) + wrap(theta)"}}), v) == Approx(-0.04 + 0.25));
  CHECK(eval(node("expr", {{"formula", "clip(10 * (x - prev_x), -1, 1)"}}), v) == Approx(1.0));
  CHECK(eval(node("expr", {{"formula", "pi/2"}}), v) == Approx(M_PI / 2));
  CHECK(eval(node("expr", {{"formula", "xd"}}), v) == 0.5);
  // A bare variable is read live from its slot.
  auto r = rlx::build_reward(node("expr", {{"formula", "x"}}), v);
  set(v, "x", -1.25);
  CHECK(r->evaluate() == -1.25);

  const auto e = build_error(node("expr"), v);
  CHECK(e.key() == "reward.formula");
  CHECK(contains(e.what(), "required"));
}

TEST_CASE("sum and product combinators, nested, with key paths", "[unit][rewards]") {
  VarTable v = cartpole_table();
  set(v, "x", 0.3);
  set(v, "xd", -0.35);
  set(v, "theta", 0.5);
  set(v, "od", 1);

  RewardConfig sum = node("sum");
  sum.terms = {node("expr", {{"formula", "x"}}), node("expr", {{"formula", "xd"}})};
  CHECK(eval(sum, v) == Approx(0.3 - 0.35));
  sum.weights = {2.0, -1.0};
  CHECK(eval(sum, v) == Approx(0.6 + 0.35));

  // 001 eq. (3.5) written as a product of the two parts equals cartpole_combined.
  RewardConfig prod = node("product");
  prod.terms = {node("cartpole_rx"), node("cartpole_rtheta")};
  CHECK(eval(prod, v) == Approx(eval(node("cartpole_combined"), v)));
  CHECK(eval(prod, v) == Approx(0.25 * 0.7070204097267937));
  prod.values = {{"scale", "4"}};
  CHECK(eval(prod, v) == Approx(0.7070204097267937));

  RewardConfig nested = node("sum");
  nested.terms = {prod, node("expr", {{"formula", "1"}})};
  nested.weights = {0.5, 3.0};
  CHECK(eval(nested, v) == Approx(0.5 * 0.7070204097267937 + 3.0));

  SECTION("weights must match the terms") {
    RewardConfig bad = sum;
    bad.weights = {1.0};
    const auto e = build_error(bad, v);
    CHECK(e.key() == "reward.weights");
    CHECK(contains(e.what(), "2 terms but 1 weights"));
  }
  SECTION("product takes no weights") {
    RewardConfig bad = prod;
    bad.weights = {1.0, 2.0};
    CHECK(build_error(bad, v).key() == "reward.weights");
  }
  SECTION("a combinator needs terms, a leaf takes none") {
    CHECK(build_error(node("sum"), v).key() == "reward.terms");
    RewardConfig leaf = node("cartpole_rx");
    leaf.terms = {node("cartpole_rx")};
    CHECK(build_error(leaf, v).key() == "reward.terms");
  }
  SECTION("errors inside children carry the child's key path") {
    RewardConfig bad = nested;
    bad.terms[0].terms[1] = node("cartpole_rtheta", {{"theta", "thetta"}});
    const auto e = build_error(bad, v);
    CHECK(e.key() == "reward.terms[0].terms[1].theta");
    CHECK(contains(e.what(), "did you mean 'theta'"));
  }
}

TEST_CASE("reward errors name the key and the nearest valid choice", "[unit][rewards]") {
  VarTable v = cartpole_table();
  SECTION("unknown term") {
    const auto e = build_error(node("expnential", {{"error", "x"}}), v);
    CHECK(e.key() == "reward.term");
    CHECK(contains(e.what(), "unknown reward term 'expnential'"));
    CHECK(contains(e.what(), "did you mean 'exponential'"));
    CHECK_THROWS_WITH(rlx::find_reward("linear_decy"), Catch::Contains("'linear_decay'"));
  }
  SECTION("unknown parameter") {
    const auto e = build_error(node("exponential", {{"error", "x"}, {"scal", "2"}}), v);
    CHECK(e.key() == "reward.scal");
    CHECK(contains(e.what(), "did you mean 'scale'"));
  }
  SECTION("missing required parameter") {
    const auto e = build_error(node("exponential", {{"scale", "2"}}), v);
    CHECK(e.key() == "reward.error");
    CHECK(contains(e.what(), "required"));
  }
  SECTION("bad number") {
    const auto e = build_error(node("exponential", {{"error", "x"}, {"scale", "two"}}), v);
    CHECK(e.key() == "reward.scale");
    CHECK(contains(e.what(), "expected a number"));
    CHECK(build_error(node("exponential", {{"error", "x"}, {"scale", "-1"}}), v).key() ==
          "reward.scale");
  }
  SECTION("bad choice") {
    const auto e = build_error(node("exponential", {{"error", "x"}, {"argument", "quadratc"}}), v);
    CHECK(e.key() == "reward.argument");
    CHECK(contains(e.what(), "did you mean 'quadratic'"));
  }
  SECTION("formula with an unknown variable") {
    const auto e = build_error(node("exponential", {{"error", "x - xdd"}}), v);
    CHECK(e.key() == "reward.error");
    CHECK(contains(e.what(), "x - xdd"));
    CHECK(contains(e.what(), "did you mean 'xd'"));
  }
  SECTION("formula syntax error") {
    CHECK(build_error(node("sparse", {{"error", "x - (xd"}}), v).key() == "reward.error");
  }
  SECTION("custom key path") {
    try {
      rlx::build_reward(node("sparse", {{"threshhold", "1"}, {"error", "x"}}), v,
                        "reward.terms[2]");
      FAIL("no error");
    } catch (const ConfigError& e) {
      CHECK(e.key() == "reward.terms[2].threshhold");
      CHECK(contains(e.what(), "did you mean 'threshold'"));
    }
  }
}

TEST_CASE("an empty reward is zero", "[unit][rewards]") {
  VarTable v = cartpole_table();
  CHECK(eval(RewardConfig{}, v) == 0.0);
  RewardConfig stray;
  stray.values = {{"scale", "1"}};
  CHECK(build_error(stray, v).key() == "reward.term");
}

// 001 section 4.3.3: each crane term against its equation, with Table 4.6's parameters; the
// per-step maximum of (4.7) is 15.1 for policy A and 10.6 for B (brief crane.md, section 4).
TEST_CASE("crane terms follow eqs. (4.8)-(4.11) and Table 4.6", "[unit][rewards][crane]") {
  VarTable v;
  for (const char* n :
       {"delta", "q8", "t1", "t2", "t3", "l_z", "l_z0", "u1", "u2", "u3", "u4", "u7", "u8"})
    v.add(n, 0.0);
  set(v, "delta", 0.3);
  set(v, "q8", 1.5);
  CHECK(eval(node("crane_rc"), v) == Approx(0.1));
  CHECK(eval(node("crane_rd"), v) == Approx(std::exp(-4.0 * 0.3)));  // (4.8)
  CHECK(eval(node("crane_ro"), v) == Approx(1.5));                   // (4.9), close: 1 + q8/3
  set(v, "delta", -0.7);                                             // |delta| is what counts
  CHECK(eval(node("crane_rd"), v) == Approx(std::exp(-4.0 * 0.7)));
  CHECK(eval(node("crane_ro"), v) == Approx(0.5));  // far: 1 - q8/3
  set(v, "delta", 0.5);                             // |delta| >= epsilon is far
  CHECK(eval(node("crane_ro"), v) == Approx(0.5));

  // (4.10): contacts pay only when close; s_t weighs the upper plate (A 0, B 0.5)
  set(v, "t1", 1);
  set(v, "t2", 1);
  set(v, "t3", 1);
  CHECK(eval(node("crane_rt"), v) == 0.0);
  set(v, "delta", 0.2);
  CHECK(eval(node("crane_rt"), v) == Approx(2.0));
  CHECK(eval(node("crane_rt", {{"s_t", "0.5"}}), v) == Approx(2.5));

  // (4.11): w_l exp(-|u|) once the log is s_l = 0.1 m above its rest height
  set(v, "l_z0", 0.45);
  set(v, "l_z", 0.5);
  set(v, "u1", 0.3);
  set(v, "u4", -0.4);
  CHECK(eval(node("crane_rl"), v) == 0.0);
  set(v, "l_z", 0.6);
  CHECK(eval(node("crane_rl"), v) == Approx(10.0 * std::exp(-0.5)));
  CHECK(eval(node("crane_rl", {{"w_l", "5"}}), v) == Approx(5.0 * std::exp(-0.5)));

  // The best step: aligned (|delta| = 0), jaws closed, all three parts touching, lifted, still.
  set(v, "delta", 0.0);
  set(v, "q8", 3.0);
  set(v, "u1", 0.0);
  set(v, "u4", 0.0);
  const double common =
      eval(node("crane_rc"), v) + eval(node("crane_rd"), v) + eval(node("crane_ro"), v);
  CHECK(common + eval(node("crane_rt"), v) + eval(node("crane_rl"), v) == Approx(15.1));
  CHECK(common + eval(node("crane_rt", {{"s_t", "0.5"}}), v) +
            eval(node("crane_rl", {{"w_l", "5"}}), v) ==
        Approx(10.6));
}
