// plant.type: ode, a plant written in the scenario (issue 30, part 1): the 001 cart-pole as
// formulas matches the compiled `cartpole` under dp45 and cvode and gives the same LQR gains;
// every malformed-plant case is reported at its file:line:col; the resolved config reloads
// the same plant; --set reaches its parameters; its outputs enter the env's variables.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <thread>

#include "core/control/lqr.hpp"
#include "plants/cartpole.hpp"
#include "plants/meur/meur_lateral.hpp"
#include "plants/ode_plant.hpp"
#include "results/plot/trajectory_plot.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/scenario.hpp"
#include "tests/cli_helpers.hpp"

namespace {

std::string own_plant(const std::string& file) {
  return std::string(RLX_SOURCE_DIR) + "/scenarios/own_plant/" + file;
}

// Max |x_a - x_b| over `steps` control periods of dt = 0.02 from x0, both plants under their
// own integrator built from `ic`, with the input u_k = -K x + 6 sin(0.37 k) (K of the
// built-in plant, so the closed loop is stable and the comparison well conditioned) or,
// open loop, u_k = 12 sin(0.11 k) (past the bound of 10 half the time: clipping is
// exercised).
double max_difference(const rlx::Plant& a, const rlx::Plant& b, const rlx::IntegratorConfig& ic,
                      const std::vector<double>& x0, int steps, bool closed_loop) {
  auto ia = rlx::make_integrator(ic, a.info());
  auto ib = rlx::make_integrator(ic, b.info());
  std::vector<double> xa = x0, xb = x0;
  Eigen::RowVectorXd K = Eigen::RowVectorXd::Zero(a.n_states());
  if (closed_loop) {
    const auto lm = rlx::discretize_zoh(
        rlx::linearize(b, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(1)), 0.02);
    const Eigen::Vector4d q(10, 1, 10, 1);
    K = rlx::lqr_gain(lm, q.asDiagonal().toDenseMatrix(), Eigen::MatrixXd::Constant(1, 1, 0.1));
  }
  double worst = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double t = 0.02 * k;
    auto input = [&](const std::vector<double>& x) {
      if (!closed_loop) return 12.0 * std::sin(0.11 * k);
      return -(K * Eigen::Map<const Eigen::VectorXd>(x.data(), 4))(0) + 6.0 * std::sin(0.37 * k);
    };
    const double ua = input(xa), ub = input(xb);
    ia->advance(a, t, 0.02, &ua, xa.data());
    ib->advance(b, t, 0.02, &ub, xb.data());
    for (std::size_t i = 0; i < xa.size(); ++i) worst = std::max(worst, std::abs(xa[i] - xb[i]));
  }
  return worst;
}

std::string load_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    rlx::load_scenario_text(text, "bad.yaml", overrides);
  } catch (const rlx::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

// A small ode plant, with `plant_extra` spliced into its plant: section.
std::string mass_spring(const std::string& derivatives, const std::string& plant_extra = "") {
  return "name: ms\n"
         "plant:\n"
         "  type: ode\n"
         "  states:\n"
         "    - {name: x, unit: m}\n"
         "    - {name: v, unit: m/s}\n"
         "  inputs:\n"
         "    - {name: F, unit: N, range: [-5, 5]}\n"
         "  params: {m: 2, k: {value: 3, unit: N/m, range: [0, 100]}}\n"
         "  derivatives:\n" +
         derivatives + plant_extra + "env: {max_steps: 10, observe: [x, v]}\n";
}

}  // namespace

TEST_CASE("the ode cart-pole matches the built-in cartpole under dp45 and cvode",
          "[ode][physics]") {
  const rlx::Scenario s = rlx::load_scenario(own_plant("cartpole_ode.yaml"));
  const auto ode = rlx::make_plant(s.plant);
  const rlx::CartPole builtin;
  REQUIRE(ode->n_states() == 4);
  REQUIRE(ode->info().inputs[0].lo == -10.0);
  REQUIRE(ode->info().inputs[0].hi == 10.0);
  const std::vector<double> x0 = {0.1, -0.2, 0.3, 0.5};
  for (const char* method : {"dp45", "cvode", "rk4"}) {
    rlx::IntegratorConfig ic = s.plant.integrator;  // rtol 1e-6, atol 1e-9
    ic.method = method;
    ic.substeps = 1;
    for (bool closed : {true, false}) {
      const double d = max_difference(*ode, builtin, ic, x0, 500, closed);
      INFO(method << (closed ? " closed loop" : " open loop") << ": max |dx| = " << d);
      CHECK(d <= 1e-9);
    }
  }
}

TEST_CASE("LQR gains of the ode cart-pole match the built-in's", "[ode][control]") {
  const rlx::Scenario s = rlx::load_scenario(own_plant("cartpole_ode.yaml"));
  const auto ode = rlx::make_plant(s.plant);
  const rlx::CartPole builtin;
  const Eigen::Vector4d q(10, 1, 10, 1);
  const Eigen::MatrixXd Q = q.asDiagonal().toDenseMatrix(),
                        R = Eigen::MatrixXd::Constant(1, 1, 0.1);
  for (bool sampled : {false, true}) {
    auto gain = [&](const rlx::Plant& p) {
      auto lm = rlx::linearize(p, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(1));
      if (sampled) lm = rlx::discretize_zoh(lm, 0.02);
      return rlx::lqr_gain(lm, Q, R);
    };
    const Eigen::MatrixXd Ko = gain(*ode), Kb = gain(builtin);
    INFO((sampled ? "sampled" : "continuous") << " K ode " << Ko << " built-in " << Kb
                                              << " max diff " << (Ko - Kb).cwiseAbs().maxCoeff());
    CHECK((Ko - Kb).cwiseAbs().maxCoeff() <= 1e-6);
    CHECK(Kb.cwiseAbs().maxCoeff() > 1.0);  // a real gain, not zeros
  }
}

TEST_CASE("the ode plant's outputs enter the env's variables after the states", "[ode][unit]") {
  const rlx::Scenario s = rlx::load_scenario(own_plant("cartpole_ode.yaml"));
  const auto env = rlx::make_env(s);
  const auto& info = env->plant().info();
  REQUIRE(info.outputs.size() == 1);
  REQUIRE(info.outputs[0].name == "energy");
  REQUIRE(info.outputs[0].unit == "J");
  const double x[4] = {0.0, 0.0, 0.4, 1.5};
  double y = 0.0;
  env->plant().outputs(nullptr, x, &y);
  const double m = 0.3553, a = 0.42, J = 0.03614, g = 9.81;
  CHECK(y == Approx(0.5 * (J + m * a * a) * 1.5 * 1.5 + m * g * a * std::cos(0.4)).epsilon(1e-14));
  const auto& names = env->vars().names();
  const auto at = [&](const std::string& n) { return std::find(names.begin(), names.end(), n); };
  REQUIRE(at("energy") != names.end());
  CHECK(at("omega") < at("energy"));
}

TEST_CASE("--set reaches an ode plant's parameters and the resolved config reloads the same plant",
          "[ode][unit]") {
  const rlx::Scenario s = rlx::load_scenario(own_plant("cartpole_ode.yaml"), {"plant.params.m=2"});
  const auto p = rlx::make_plant(s.plant);
  const auto values = p->param_values();
  REQUIRE(values[0] == std::make_pair(std::string("m"), std::string("2")));
  REQUIRE(p->info().params[0].unit == "kg");  // the long form keeps its unit under --set
  // omega' at theta = 0.3 with the new mass.
  const double x[4] = {0, 0, 0.3, 0}, u = 1.0;
  double f[4];
  p->rhs(0.0, x, &u, f);
  const double m = 2, a = 0.42, J = 0.03614, g = 9.81;
  CHECK(f[3] == Approx((g * m * a * std::sin(0.3) + m * a * std::cos(0.3)) / (a * a * m + J)));

  const std::string yaml = rlx::scenario_to_yaml(s);
  const rlx::Scenario again = rlx::load_scenario_text(yaml, "config.yaml");
  CHECK(again.plant == s.plant);
  CHECK(rlx::scenario_to_yaml(again) == yaml);
  double f2[4];
  rlx::make_plant(again.plant)->rhs(0.0, x, &u, f2);
  for (int i = 0; i < 4; ++i) CHECK(f2[i] == f[i]);

  // u_max bounds the input through its range formula.
  const rlx::Scenario slow =
      rlx::load_scenario(own_plant("cartpole_ode.yaml"), {"plant.params.u_max=3"});
  CHECK(rlx::make_plant(slow.plant)->info().inputs[0].hi == 3.0);

  CHECK_THAT(
      load_error(rlx::test::read_file(own_plant("cartpole_ode.yaml")), {"plant.params.mm=2"}),
      Catch::Contains(
          "--set plant.params.mm: the ode plant declares no parameter 'mm' (did you mean 'm'?)"));
  CHECK_THAT(
      load_error(rlx::test::read_file(own_plant("cartpole_ode.yaml")), {"plant.params.m=-1"}),
      Catch::Contains("--set plant.params.m"));
}

TEST_CASE("a malformed ode plant is reported at its file:line:col", "[ode][unit]") {
  // An unknown symbol, with the nearest declared name.
  CHECK_THAT(load_error(mass_spring("    x: v\n    v: (F - k*xx)/m\n")),
             Catch::Contains("bad.yaml:12:8: plant.derivatives.v: in formula '(F - k*xx)/m'") &&
                 Catch::Contains("(did you mean 'x'?)"));
  CHECK_THAT(load_error(mass_spring("    x: v\n    v: (F - kk*x)/m\n")),
             Catch::Contains("bad.yaml:12:8: plant.derivatives.v:") &&
                 Catch::Contains("(did you mean 'k'?)"));
  // A derivative missing for a state.
  CHECK_THAT(load_error(mass_spring("    x: v\n")),
             Catch::Contains("bad.yaml:11:5: plant.derivatives: no derivative for state 'v'"));
  // A derivative for an unknown state.
  CHECK_THAT(load_error(mass_spring("    x: v\n    v: -k*x/m\n    vv: 0\n")),
             Catch::Contains("bad.yaml:13:9: plant.derivatives.vv: derivative of unknown state "
                             "'vv' (did you mean 'v'?); states: x, v"));
  // A state named twice.
  const std::string twice =
      "name: ms\nplant:\n  type: ode\n  states:\n    - {name: x}\n    - {name: x}\n"
      "  derivatives: {x: 0}\n";
  CHECK_THAT(load_error(twice), Catch::Contains("bad.yaml:6:14: plant.states[1].name: state 'x' "
                                                "is declared twice: it is already a state "
                                                "(plant.states[0].name)"));
  // A formula that is not finite at the default state (x = 0).
  CHECK_THAT(load_error(mass_spring("    x: v\n    v: -k*x/m + log(x)\n")),
             Catch::Contains("bad.yaml:12:8: plant.derivatives.v: '-k*x/m + log(x)' evaluates to "
                             "-inf at the default state (x = 0, v = 0; F = 0, t = 0)"));
  CHECK_THAT(load_error(mass_spring("    x: v\n    v: sqrt(x - 1)\n")),
             Catch::Contains("evaluates to nan at the default state"));
  // ... which a default where it is defined cures.
  const std::string shifted =
      "name: ms\nplant:\n  type: ode\n  states:\n"
      "    - {name: x, default: 2}\n  derivatives: {x: sqrt(x - 1)}\n";
  CHECK_NOTHROW(rlx::load_scenario_text(shifted, "ok.yaml"));
  // An output may not read an input.
  CHECK_THAT(load_error(mass_spring("    x: v\n    v: (F - k*x)/m\n", "  outputs: {P: F*v}\n")),
             Catch::Contains("bad.yaml:13:16: plant.outputs.P:") &&
                 Catch::Contains("'F' is not a state or a parameter"));
  // A key of the registry plants' form only, and an unknown key of the ode form.
  CHECK_THAT(load_error(mass_spring("    x: v\n    v: (F - k*x)/m\n", "  derivative: {}\n")),
             Catch::Contains("bad.yaml:13:3: plant.derivative: unknown key 'derivative' (did you "
                             "mean 'derivatives'?)"));
  CHECK_THAT(load_error("name: c\nplant: {type: cartpole, states: [x]}\n"),
             Catch::Contains("plant.states: unknown key 'states'"));
  // A parameter outside its declared range.
  CHECK_THAT(load_error(mass_spring("    x: v\n    v: (F - k*x)/m\n"), {"plant.params.k=200"}),
             Catch::Contains(
                 "--set plant.params.k: plant.params.k: value 200 is outside its range [0, 100]"));
  // A reserved name.
  CHECK_THAT(load_error("name: c\nplant:\n  type: ode\n  states: [t]\n  derivatives: {t: 1}\n"),
             Catch::Contains("bad.yaml:4:12: plant.states[0].name: 't' is reserved"));
}

TEST_CASE("rlx validates an ode scenario, and exits 2 on a bad one", "[ode][cli]") {
  std::string out;
  CHECK(rlx::test::run_rlx("validate " + own_plant("cartpole_ode.yaml"), out) == 0);
  CHECK_THAT(out, Catch::Contains("ok (plant ode"));
  rlx::test::TempDir dir("ode_cli");
  const std::string bad = (dir / "bad.yaml").string();
  rlx::test::write_text(bad, mass_spring("    x: v\n    v: (F - k*xx)/m\n"));
  CHECK(rlx::test::run_rlx("validate " + bad, out) == 2);
  CHECK_THAT(out, Catch::Contains("bad.yaml:12:8: plant.derivatives.v:"));
  const std::string traj = (dir / "traj.csv").string();
  CHECK(rlx::test::run_rlx(
            "simulate " + own_plant("cartpole_ode.yaml") + " --policy lqr --steps 50 --out " + traj,
            out) == 0);
  CHECK_THAT(rlx::test::read_file(traj), Catch::Contains("energy"));
}

TEST_CASE("one ode plant evaluated from two threads at once gives the serial results",
          "[ode][unit]") {
  const rlx::Scenario s = rlx::load_scenario(own_plant("cartpole_ode.yaml"));
  const auto p = rlx::make_plant(s.plant);
  auto run = [&](double phase, std::vector<double>& out) {
    for (int k = 0; k < 20000; ++k) {
      const double x[4] = {0.0, 0.1, phase + 1e-4 * k, -0.2}, u = 3.0;
      double f[4];
      p->rhs(0.0, x, &u, f);
      out.push_back(f[3]);
    }
  };
  std::vector<double> serial_a, serial_b, par_a, par_b;
  run(0.0, serial_a);
  run(1.0, serial_b);
  std::thread ta([&] { run(0.0, par_a); });
  std::thread tb([&] { run(1.0, par_b); });
  ta.join();
  tb.join();
  CHECK(par_a == serial_a);
  CHECK(par_b == serial_b);
}

TEST_CASE("the ode MEUR lateral model matches the built-in meur_lateral", "[ode][physics]") {
  const rlx::Scenario s = rlx::load_scenario(own_plant("meur_lateral_ode.yaml"));
  const auto ode = rlx::make_plant(s.plant);
  const rlx::MeurLateral builtin;
  REQUIRE(ode->info().inputs[0].hi == builtin.info().inputs[0].hi);
  const Eigen::Vector4d q(100, 1, 1e-4, 0.01);
  const Eigen::MatrixXd Q = q.asDiagonal().toDenseMatrix(), R = Eigen::MatrixXd::Identity(1, 1);
  auto gain = [&](const rlx::Plant& p) {
    return rlx::lqr_gain(
        rlx::discretize_zoh(rlx::linearize(p, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(1)),
                            0.1),
        Q, R);
  };
  const Eigen::MatrixXd Ko = gain(*ode), Kb = gain(builtin);
  INFO("K ode " << Ko << " built-in " << Kb);
  CHECK((Ko - Kb).cwiseAbs().maxCoeff() <= 1e-6);
  // The body is open-loop unstable, so both run under the built-in's LQR gain (a stable closed
  // loop keeps the comparison well conditioned), excited by a 2 N m sine (the cart-pole test above
  // exercises clipping).
  for (const char* method : {"rk4", "dp45", "cvode"}) {
    rlx::IntegratorConfig ic;
    ic.method = method;
    ic.substeps = 1;
    auto io = rlx::make_integrator(ic, ode->info());
    auto ib = rlx::make_integrator(ic, builtin.info());
    std::vector<double> xo = {0.1, 0.0, 0.0, 0.0}, xb = xo;
    double worst = 0.0, peak = 0.0;
    for (int k = 0; k < 500; ++k) {
      auto input = [&](const std::vector<double>& x) {
        return -(Kb * Eigen::Map<const Eigen::VectorXd>(x.data(), 4))(0) + 2.0 * std::sin(0.3 * k);
      };
      const double uo = input(xo), ub = input(xb);
      io->advance(*ode, 0.1 * k, 0.1, &uo, xo.data());
      ib->advance(builtin, 0.1 * k, 0.1, &ub, xb.data());
      // The wheel angle phi_rw integrates the wheel's rate and grows to hundreds of rad, so
      // the difference is taken relative to the magnitude past 1.
      for (int i = 0; i < 4; ++i)
        worst = std::max(worst, std::abs(xo[i] - xb[i]) / std::max(1.0, std::abs(xb[i])));
      peak = std::max(peak, std::abs(xb[2]));
    }
    INFO(method << ": max |dx| / max(1, |x|) = " << worst << ", max |phi_rw| = " << peak);
    CHECK(worst <= 1e-9);
  }
}

TEST_CASE("an ode plant trains, and its checkpoint reloads the same plant", "[ode][cli]") {
  rlx::test::TempDir dir("ode_train");
  const std::string args = "train " + own_plant("cartpole_ode.yaml") +
                           " --set 'learner={type: sac, hidden: [8, 8]}' --set train.steps=400"
                           " --set plant.params.m=0.4 --out " +
                           dir.str();
  std::string out;
  REQUIRE(rlx::test::run_rlx(args, out) == 0);
  const rlx::Scenario written = rlx::load_scenario(dir.str() + "/seed0/config.yaml");
  const rlx::Scenario asked =
      rlx::load_scenario(own_plant("cartpole_ode.yaml"), {"plant.params.m=0.4"});
  CHECK(written.plant == asked.plant);
  // eval rebuilds the env from the scenario stored in the checkpoint.
  CHECK(rlx::test::run_rlx("eval " + dir.str() + "/seed0/checkpoint.safetensors --episodes 1",
                           out) == 0);
  CHECK_THAT(out, Catch::Contains("cartpole-ode-balance (sac after 400 steps)"));
}

TEST_CASE("rlx plot trajectory --scenario takes an ode plant's units", "[ode][plot]") {
  const rlx::UnitTable units =
      rlx::scenario_units(std::string(RLX_SOURCE_DIR) + "/scenarios/own_plant/cartpole_ode.yaml");
  CHECK(units.at("t") == "s");
  CHECK(units.at("theta") == "rad");
  CHECK(units.at("u") == "m/s^2");
}

TEST_CASE("rlx list plants SCENARIO.yaml documents the scenario's ode plant", "[ode][cli]") {
  std::string out;
  CHECK(rlx::test::run_rlx("list plants " + std::string(RLX_SOURCE_DIR) +
                               "/scenarios/own_plant/cartpole_ode.yaml",
                           out) == 0);
  CHECK_THAT(out, Catch::Contains("u          [m/s^2] [-10, 10] cart acceleration") &&
                      Catch::Contains("energy") && Catch::Contains("default 0.3553"));
  CHECK(rlx::test::run_rlx("list plants", out) == 0);
  CHECK_THAT(out, Catch::Contains("ode ") && Catch::Contains("docs/extending.md"));
  CHECK(rlx::test::run_rlx("list plants /no/such/scenario.yaml", out) == 2);
  CHECK_THAT(out, Catch::Contains("/no/such/scenario.yaml"));
}
