// The hierarchical learner (learners/hierarchical.cpp) and its on-demand NGnet
// (learners/ngnet.cpp): the features against Doya's eq. (21) by hand, the allocation rule,
// checkpoints of a grown net, and learning on a posture task small enough for the default
// suite: two damped joints driven from (0, 0) to (1.5, 1.5) rad through sub-goals on a
// 0.5 rad lattice, reward only at the goal (held 1 s) and -1 when a joint leaves its range.
// The registry-wide conformance test (tests/test_learner_conformance.cpp) covers actions,
// determinism, resume and checkpoint round trips.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/tensor_store.hpp"
#include "learners/ngnet.hpp"
#include "tests/cli_helpers.hpp"

using namespace rlx;

TEST_CASE("NGnet features are Doya's normalised Gaussians", "[unit][hierarchical]") {
  AllocatingNgnet net({0.5, 2.0}, 0.4, 10);
  const double c1[] = {0.0, 0.0}, c2[] = {1.0, -2.0};
  net.add_unit(c1);
  net.add_unit(c2);
  const double x[] = {0.3, -0.5};
  std::vector<double> b;
  const double a_max = net.features(x, b);
  // a_k = exp(-sum ((x - c) / width)^2), b_k = a_k / sum a_l.
  const double a1 = std::exp(-(0.6 * 0.6 + 0.25 * 0.25));
  const double a2 = std::exp(-(1.4 * 1.4 + 0.75 * 0.75));
  REQUIRE(b.size() == 2);
  CHECK(b[0] == Approx(a1 / (a1 + a2)).epsilon(1e-12));
  CHECK(b[1] == Approx(a2 / (a1 + a2)).epsilon(1e-12));
  CHECK(a_max == Approx(a1).epsilon(1e-12));
  // Far from every unit the raw activations underflow; the features stay finite and sum to 1.
  const double far[] = {1e3, -1e3};
  net.features(far, b);
  CHECK(std::isfinite(b[0]));
  CHECK(b[0] + b[1] == Approx(1.0));
}

TEST_CASE("NGnet centres survive a checkpoint; a bad tensor is refused", "[unit][hierarchical]") {
  AllocatingNgnet net({1.0}, 0.4, 3);
  for (double c : {0.0, 1.5, 3.0}) net.add_unit(&c);
  CHECK(net.full());
  TensorStore store;
  SaveVisitor save(store);
  net.visit_state(save, "m");
  AllocatingNgnet back({1.0}, 0.4, 3);
  LoadVisitor load(store);
  back.visit_state(load, "m");
  std::vector<double> b1, b2;
  const double x = 0.7;
  net.features(&x, b1);
  back.features(&x, b2);
  CHECK(b1 == b2);
  AllocatingNgnet small({1.0}, 0.4, 2);  // three units do not fit in two
  CHECK_THROWS_WITH(small.visit_state(load, "m"), Catch::Contains("m.centres"));
}

namespace {

const char* kPostureToy = R"yaml(name: posture-toy
description: two damped joints from (0, 0) to (1.5, 1.5) rad through sub-goals
plant:
  type: ode
  summary: two damped joints driven by torques
  states:
    - {name: a1, unit: rad, doc: joint 1}
    - {name: a2, unit: rad, doc: joint 2}
    - {name: w1, unit: rad/s, doc: rate 1}
    - {name: w2, unit: rad/s, doc: rate 2}
  inputs:
    - {name: u1, unit: N m, range: [-1, 1], doc: torque 1}
    - {name: u2, unit: N m, range: [-1, 1], doc: torque 2}
  derivatives: {a1: w1, a2: w2, w1: 20*u1 - 4*w1, w2: 20*u2 - 4*w2}
  integrator: {method: rk4}
  dt: 0.02
env:
  max_steps: 500
  init: {a1: 0, a2: 0}
  define:
    h: 1 - 0.5*sqrt((a1-1.5)^2 + (a2-1.5)^2)
    out: a1 < -0.3 || a2 < -0.3 || a1 > 2.2 || a2 > 2.2
    up: "h >= 0.9 ? prev_up + 0.02 : 0"
  observe: [a1, a2, w1, w2, h]
  terminate_if: [up >= 1, out]
  success_if: up >= 1
reward:
  term: expr
  formula: "up >= 1 ? 1 : (out ? -1 : 0)"
learner:
  type: hierarchical
  pitch_obs: -1
  joint_obs: [0, 1]
  rate_obs: [2, 3]
  height_obs: 4
  joint_low: [0, 0]
  joint_high: [2, 2]
  goal_posture: [1.5, 1.5]
  search_step: 28.64788975654116   # 0.5 rad
train:
  steps: 100000
  seeds: [0]
  eval: {every: 10000, episodes: 5}
)yaml";

// The success_rate column of evals.csv, one entry per evaluation.
std::vector<double> success_rates(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // steps,mean_return,std_return,success_rate,mean_length
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    for (int i = 0; i < 4 && std::getline(row, cell, ','); ++i) {
    }
    out.push_back(std::stod(cell));
  }
  return out;
}

}  // namespace

TEST_CASE("hierarchical learns the posture task through sub-goals; the flat baseline does not",
          "[learning][hierarchical]") {
  test::TempDir dir("hierarchical");
  test::write_text(dir / "toy.yaml", kPostureToy);
  std::string out;
  for (const char* hierarchy : {"true", "false"}) {
    const std::string run = (dir / hierarchy).string();
    REQUIRE(test::run_rlx("train " + (dir / "toy.yaml").string() + " --out " + run +
                              " --set learner.hierarchy=" + hierarchy,
                          out) == 0);
    const std::vector<double> rates = success_rates(test::read_file(run + "/seed0/evals.csv"));
    REQUIRE(rates.size() == 10);
    CAPTURE(hierarchy, out);
    if (std::string(hierarchy) == "true") {
      // Seed 0: greedy success 5 of 5 in the evaluations from 50k steps (measured: 5 of the
      // last 6 evaluations, the last one included).
      CHECK(rates.back() == 1.0);
    } else {
      CHECK(rates.back() == 0.0);  // measured: 0 in all 10 evaluations at this budget
    }
  }
}
