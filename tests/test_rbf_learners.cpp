// The RBF learners of seed 000: the Gaussian RBF grid (learners/rbf_features.hpp), Doya's
// continuous actor-critic td_rbf and LSPI. Features against a brute-force evaluation, one
// update of each learner worked by hand, determinism, bit-exact checkpoint resume, and the
// issue-4 acceptance runs on Doya's pendulum with a test-local env loop.
// GCC 12 false positive in its own AVX-512 intrinsics (GCC bug 105593) under -march=native.
#if defined(__GNUC__) && !defined(__clang__)  // clang has no such warning
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "core/config_error.hpp"
#include "learners/lspi.hpp"
#include "learners/rbf_features.hpp"
#include "learners/registry.hpp"
#include "learners/td_rbf.hpp"
#include "results/train/train_run.hpp"
#include "scenarios/scenario.hpp"
#include "tests/learner_harness.hpp"

using namespace rlx;
using rlx::test::EnvLoop;
using rlx::test::Values;
constexpr double kPi = std::numbers::pi;

namespace {

const std::string kSwingup = test::scenario_path("pendulum/swingup_td_rbf.yaml");
const std::string kBalance = test::scenario_path("pendulum/balance_lspi.yaml");

// A loop of one env on `path` (with --set style overrides), its rng seeded `env_seed`.
struct Loop : EnvLoop {
  Loop(const std::string& path, std::uint64_t env_seed, const std::vector<std::string>& set = {})
      : EnvLoop(load_scenario(path, set), env_seed) {}
};

// One greedy episode from a fresh reset; returns the success flag (env.success_if), the
// worst |wrap(theta)| over the last `tail_s` seconds and the episode's length.
bool greedy_episode(EnvLoop& loop, Learner& learner, double tail_s, double& worst, long& length) {
  Env& env = loop.env();
  loop.reset();
  worst = 0.0;
  length = 0;
  const double t_end = env.config().max_steps * env.dt();
  for (;;) {
    const StepResult r = loop.greedy_step(learner);
    ++length;
    const double th = std::remainder(env.state()[0], 2.0 * kPi);
    if (env.time() > t_end - tail_s + 1e-9) worst = std::max(worst, std::abs(th));
    if (r.done()) return env.success();
  }
}

std::unique_ptr<Learner> make_from(const Loop& loop, std::uint64_t seed) {
  Rng rng(seed);
  return make_learner(loop.scenario, *loop.envs[0], 1, rng);
}

std::unique_ptr<Learner> make(const std::string& type, Values values, const LearnerContext& ctx) {
  return test::build_learner(type, std::move(values), ctx, 1);
}

RbfFeatures grid(std::vector<int> counts, std::vector<double> lo, std::vector<double> hi,
                 std::vector<int> periodic, double width, bool normalize) {
  RbfConfig c;
  c.counts = std::move(counts);
  c.low = std::move(lo);
  c.high = std::move(hi);
  c.periodic = std::move(periodic);
  c.width = width;
  c.normalize = normalize;
  return RbfFeatures(c, static_cast<int>(c.counts.size()));
}

}  // namespace

// ---- RBF features --------------------------------------------------------------------------

TEST_CASE("RBF features equal the brute-force Gaussians of Doya's eq. 30", "[unit][rbf]") {
  // 4 x 3 grid on [-1, 2] x [0, 4]: spacings 1 and 2; width 0.8 spacings.
  for (bool normalize : {false, true}) {
    CAPTURE(normalize);
    const RbfFeatures f = grid({4, 3}, {-1, 0}, {2, 4}, {}, 0.8, normalize);
    REQUIRE(f.size() == 12);
    CHECK(f.centre(0).isApprox(Eigen::Vector2d(-1, 0)));
    CHECK(f.centre(5).isApprox(Eigen::Vector2d(0, 4)));  // row-major: dimension 1 fastest
    const float s[2] = {0.3f, 1.1f};
    Eigen::VectorXd phi;
    f.compute(s, phi);
    Eigen::VectorXd a(12);
    for (int k = 0; k < 12; ++k) {
      const Eigen::Vector2d c = f.centre(k);
      const double d0 = (double(s[0]) - c(0)) / (0.8 * 1.0),
                   d1 = (double(s[1]) - c(1)) / (0.8 * 2.0);
      a(k) = std::exp(-(d0 * d0 + d1 * d1));
    }
    if (normalize) a /= a.sum();
    CHECK((phi - a).cwiseAbs().maxCoeff() < 1e-14);
  }
}

TEST_CASE("Normalised RBF features sum to 1 and stay finite far outside the grid", "[unit][rbf]") {
  const RbfFeatures f = grid({15, 15}, {-kPi, -8}, {kPi, 8}, {0}, 1.0, true);
  Eigen::VectorXd phi;
  for (const auto& s : std::vector<std::array<float, 2>>{{0.f, 0.f}, {3.f, -7.9f}, {-2.f, 1e4f}}) {
    f.compute(s.data(), phi);
    CHECK(phi.allFinite());
    CHECK(std::abs(phi.sum() - 1.0) < 1e-12);
  }
  // Beyond the grid the edge centres (omega = 8) take all the weight.
  const float far[2] = {0.f, 1e4f};
  f.compute(far, phi);
  double edge = 0.0;
  for (int k = 0; k < f.size(); ++k)
    if (f.centre(k)(1) == Approx(8.0)) edge += phi(k);
  CHECK(edge > 0.999);
}

TEST_CASE("A periodic dimension wraps: theta = pi and -pi have the same features", "[unit][rbf]") {
  const RbfFeatures f = grid({12, 5}, {-kPi, -4}, {kPi, 4}, {0}, 1.0, true);
  // 12 centres on the circle: spacing 2 pi / 12, the last at pi - spacing (no duplicate).
  CHECK(f.centre(11 * 5)(0) == Approx(kPi - 2 * kPi / 12));
  Eigen::VectorXd a, b, c;
  const float s1[2] = {static_cast<float>(kPi) - 1e-6f, 0.5f};
  const float s2[2] = {-static_cast<float>(kPi) + 1e-6f, 0.5f};
  const float s3[2] = {0.4f, 0.5f}, s4[2] = {0.4f + 2 * static_cast<float>(kPi), 0.5f};
  f.compute(s1, a);
  f.compute(s2, b);
  CHECK((a - b).cwiseAbs().maxCoeff() < 1e-5);
  f.compute(s3, b);
  f.compute(s4, c);
  CHECK((b - c).cwiseAbs().maxCoeff() < 1e-5);
  // Without the wrap the two ends are far apart.
  const RbfFeatures open = grid({12, 5}, {-kPi, -4}, {kPi, 4}, {}, 1.0, true);
  open.compute(s1, a);
  open.compute(s2, b);
  CHECK((a - b).cwiseAbs().maxCoeff() > 0.2);
}

TEST_CASE("RBF hyperparameters broadcast one entry and reject mismatched lists", "[unit][rbf]") {
  LearnerContext ctx;
  ctx.obs_dim = 2;
  ctx.act_dim = 1;
  ctx.dt = 0.02f;
  Values v = {{"rbf_centres", "[7]"}, {"rbf_low", "[-pi, -8]"}, {"rbf_high", "[pi, 8]"}};
  auto l = make("td_rbf", v, ctx);
  TensorStore s;
  l->save(s);
  CHECK(s.at("critic.weight").shape == std::vector<std::int64_t>{1, 49});
  v[0].second = "[7, 7, 7]";
  CHECK_THROWS_AS(make("td_rbf", v, ctx), ConfigError);
  v[0].second = "[7]";
  v[2].second = "[-4, 8]";  // high <= low in dimension 0
  CHECK_THROWS_AS(make("td_rbf", v, ctx), ConfigError);
  v[2].second = "[pi, 8]";
  v.push_back({"rbf_periodic", "[2]"});
  CHECK_THROWS_AS(make("td_rbf", v, ctx), ConfigError);
  v.pop_back();
  v[1].second = "[a, b]";
  CHECK_THROWS_AS(make("td_rbf", v, ctx), ConfigError);
  // lspi needs a discrete action set, td_rbf refuses one.
  CHECK_THROWS_AS(make("lspi", {}, ctx), ConfigError);
  ctx.n_actions = 3;
  CHECK_THROWS_AS(make("td_rbf", {}, ctx), ConfigError);
  CHECK_FALSE(find_learner("lspi").continuous_actions);
  CHECK(find_learner("td_rbf").continuous_actions);
}

// ---- td_rbf: two steps worked by hand -------------------------------------------------------

TEST_CASE("td_rbf critic and actor updates worked by hand", "[unit][td_rbf]") {
  LearnerContext ctx;
  ctx.obs_dim = 1;
  ctx.act_dim = 1;
  ctx.dt = 0.1f;
  // The learner reads dt from the float context.
  const double dt = static_cast<double>(0.1f), tau = 2.0, gamma = 1.0 - dt / tau, lambda = 0.5;
  const double ac = 0.3, aa = 0.7;
  const Values v = {{"rbf_centres", "[3]"},
                    {"rbf_low", "[-1]"},
                    {"rbf_high", "[1]"},
                    {"tau", "2"},
                    {"lambda", "0.5"},
                    {"critic_learning_rate", "0.3"},
                    {"actor_learning_rate", "0.7"},
                    {"noise_sigma", "0.4"}};
  auto l = make("td_rbf", v, ctx);
  const RbfFeatures f = grid({3}, {-1}, {1}, {}, 1.0, true);
  Rng rng(5);
  Eigen::MatrixXf o0(1, 1), o1(1, 1), o2(1, 1), a(1, 1);
  o0 << 0.2f;
  o1 << 0.5f;
  o2 << -0.3f;
  Eigen::VectorXf r(1);
  std::vector<std::uint8_t> no = {0}, yes = {1};
  Eigen::VectorXd p0, p1, p2;
  f.compute(o0.data(), p0);
  f.compute(o1.data(), p1);
  f.compute(o2.data(), p2);
  auto eps_of = [&] {
    TensorStore s;
    l->save(s);
    return s.get_vector_f64("noise.eps")[0];
  };
  // Step 1 from w = 0, theta = 0: delta = r dt; the trace is phi(s0).
  l->act(o0, rng, a);
  const double eps0 = eps_of();
  CHECK(a(0, 0) == Approx(std::tanh(eps0)).epsilon(1e-6));
  r << 2.0f;
  l->observe({&o0, &a, &r, &o1, &no, &no});
  LearnerMetrics m;
  REQUIRE(l->update(rng, m));
  const double d0 = 2.0 * dt;
  Eigen::VectorXd w = ac * d0 * p0;
  Eigen::VectorXd th = aa * d0 * eps0 * p0;
  // Step 2 ends the episode (terminal): V(s') = 0; trace gamma lambda phi(s0) + phi(s1).
  l->act(o1, rng, a);
  const double eps1 = eps_of();
  CHECK(a(0, 0) == Approx(std::tanh(th.dot(p1) + eps1)).epsilon(1e-6));
  r << -1.0f;
  l->observe({&o1, &a, &r, &o2, &yes, &no});
  REQUIRE(l->update(rng, m));
  const double d1 = -1.0 * dt + gamma * 0.0 - w.dot(p1);
  w += ac * d1 * (gamma * lambda * p0 + p1);
  th += aa * d1 * eps1 * p1;  // no actor trace by default
  TensorStore s;
  l->save(s);
  const auto wc = s.get_vector_f64("critic.weight"), wa = s.get_vector_f64("actor.weight");
  for (int k = 0; k < 3; ++k) {
    CHECK(wc[k] == Approx(w(k)).epsilon(1e-12));
    CHECK(wa[k] == Approx(th(k)).epsilon(1e-12));
  }
  // The episode ended: traces are cleared and the next noise draw is fresh.
  for (double e : s.get_vector_f64("trace.critic")) CHECK(e == 0.0);
  CHECK(s.get_int("counters.episodes") == 1);
  CHECK(m.values.front().first == "td_error");
  CHECK(m.values.front().second == Approx(d1 / dt));
}

TEST_CASE("td_rbf filtered noise is an AR(1) with Doya's time constant", "[unit][td_rbf]") {
  LearnerContext ctx;
  ctx.obs_dim = 1;
  ctx.act_dim = 1;
  ctx.dt = 0.02f;
  auto l = make("td_rbf", {{"noise_tau", "0.1"}, {"noise_sigma", "1"}}, ctx);
  Rng rng(3);
  Eigen::MatrixXf o = Eigen::MatrixXf::Zero(1, 1), a;
  // Lag-1 autocorrelation and variance of n over many steps: exp(-dt / tau_n) and 1.
  const int n = 50000;
  std::vector<double> x(n);
  for (int t = 0; t < n; ++t) {
    l->act(o, rng, a);
    TensorStore s;
    l->save(s);
    x[t] = s.get_vector_f64("noise.state")[0];
  }
  double m = 0, v = 0, c = 0;
  for (double e : x) m += e;
  m /= n;
  for (int t = 0; t < n; ++t) {
    v += (x[t] - m) * (x[t] - m);
    if (t > 0) c += (x[t] - m) * (x[t - 1] - m);
  }
  CHECK(v / n == Approx(1.0).epsilon(0.05));
  CHECK(c / v == Approx(std::exp(-0.02 / 0.1)).margin(0.02));
}

// ---- LSPI: one LSTD-Q solve worked by hand ---------------------------------------------------

TEST_CASE("LSPI's LSTD-Q solve equals the dense least-squares fixed point", "[unit][lspi]") {
  LearnerContext ctx;
  ctx.obs_dim = 1;
  ctx.act_dim = 1;
  ctx.n_actions = 2;
  ctx.dt = 0.02f;
  const double gamma = 0.9, ridge = 0.01;
  const int n = 40;
  const Values v = {{"rbf_centres", "[3]"},
                    {"rbf_low", "[-1]"},
                    {"rbf_high", "[1]"},
                    {"gamma", "0.9"},
                    {"ridge", "0.01"},
                    {"max_iterations", "1"},
                    {"samples_per_iteration", "40"}};
  auto l = make("lspi", v, ctx);
  const RbfFeatures f = grid({3}, {-1}, {1}, {}, 1.0, false);
  // phi(s, a): block a = [rbf(s); 1], 2 x 4 features.
  auto phi_sa = [&](float s, int a) {
    Eigen::VectorXd p;
    f.compute(&s, p);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(8);
    x.segment(4 * a, 3) = p;
    x(4 * a + 3) = 1.0;
    return x;
  };
  Rng rng(9);
  Eigen::MatrixXd A = ridge * Eigen::MatrixXd::Identity(8, 8);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(8);
  Eigen::MatrixXf o(1, 1), o2(1, 1), act(1, 1);
  Eigen::VectorXf r(1);
  LearnerMetrics m;
  for (int i = 0; i < n; ++i) {
    o << static_cast<float>(rng.uniform(-1.5, 1.5));
    o2 << static_cast<float>(rng.uniform(-1.5, 1.5));
    const int a = static_cast<int>(rng.uniform_index(2));
    act << static_cast<float>(a);
    r << static_cast<float>(o(0, 0) * (a == 0 ? 1 : -1));
    const std::vector<std::uint8_t> term = {static_cast<std::uint8_t>(i % 7 == 0)}, tr = {0};
    l->observe({&o, &act, &r, &o2, &term, &tr});
    CHECK(l->update(rng, m) == (i == n - 1));
    // w = 0 before the first solve: every Q ties and pi(s') is action 0.
    const Eigen::VectorXd x = phi_sa(o(0, 0), a);
    Eigen::VectorXd xn = Eigen::VectorXd::Zero(8);
    if (!term[0]) xn = phi_sa(o2(0, 0), 0);
    A += x * (x - gamma * xn).transpose();
    b += r(0) * x;
  }
  const Eigen::VectorXd w = A.fullPivLu().solve(b);
  TensorStore s;
  l->save(s);
  const auto got = s.get_vector_f64("q.weight");
  REQUIRE(got.size() == 8);
  for (int k = 0; k < 8; ++k) CHECK(got[k] == Approx(w(k)).epsilon(1e-9).margin(1e-12));
  CHECK(m.values[0].first == "iterations");
  CHECK(m.values[0].second == 1);
  // The greedy action is the argmax of the fitted Q.
  o << 0.7f;
  l->act_greedy(o, act);
  CHECK(static_cast<int>(act(0, 0)) == (w.dot(phi_sa(0.7f, 1)) > w.dot(phi_sa(0.7f, 0)) ? 1 : 0));
}

// ---- Determinism and checkpoints -------------------------------------------------------------

TEST_CASE("td_rbf and lspi are deterministic for a seed", "[unit][td_rbf][lspi]") {
  for (const std::string& path : {kSwingup, kBalance}) {
    CAPTURE(path);
    TensorStore out[2];
    for (auto& o : out) {
      std::vector<std::string> set;
      if (path == kBalance) set = {"learner.samples_per_iteration=500"};
      Loop loop(path, 12, set);
      auto l = make_from(loop, 11);
      Rng rng(13);
      loop.train(*l, rng, 1700);
      l->save(o);
    }
    CHECK(test::store_difference(out[0], out[1]) == "");
  }
}

TEST_CASE("td_rbf and lspi checkpoints continue bit for bit", "[unit][td_rbf][lspi]") {
  for (const std::string& path : {kSwingup, kBalance}) {
    CAPTURE(path);
    // Small LSPI buffer so the resume crosses a ring-buffer wrap and a solve.
    std::vector<std::string> set = {"learner.lambda=0.7", "learner.actor_trace=true",
                                    "learner.noise_tau=0.1", "learner.noise_value_scaled=true"};
    if (path == kBalance)
      set = {"learner.samples_per_iteration=300", "learner.buffer_size=700", "learner.epsilon=0.5"};
    Loop loop(path, 22, set);
    auto a = make_from(loop, 21);
    auto b = make_from(loop, 777);
    Rng rng_a(23);
    // 1130 steps: mid-episode for both scenarios; then 1500 in lockstep.
    const TensorStore store = test::check_lockstep_resume(loop, *a, rng_a, *b, 1130, 1500);
    // A tensor missing or of the wrong size is named.
    const std::string key = path == kSwingup ? "actor.weight" : "q.weight";
    TensorStore broken = store;
    broken.tensors().erase(key);
    auto c = make_from(loop, 5);
    CHECK_THROWS_WITH(c->load(broken), Catch::Contains(key));
    Loop wider(path, 22, {"learner.rbf_centres=[6, 6]"});
    auto d = make_from(wider, 5);
    CHECK_THROWS_WITH(d->load(store), Catch::Contains(key));
  }
}

// ---- Learning --------------------------------------------------------------------------------

namespace {

struct SwingupResult {
  bool from_bottom = false;   // greedy episode from theta = pi, omega = 0
  double worst_bottom = 0.0;  // its largest |wrap(theta)| over the last 10 s
  int random_successes = 0;   // of 10 greedy episodes from the scenario's random starts
  double seconds = 0.0;
};

// The scenario's learner of `seed` (its weights from Rng(seed)) after `steps` training steps
// on `path`, env rng Rng::derive_seed(seed, 1), training rng Rng::derive_seed(seed, 2);
// `seconds` gets the training time.
std::unique_ptr<Learner> train_seed(const std::string& path, std::uint64_t seed, long steps,
                                    double& seconds) {
  Loop loop(path, Rng::derive_seed(seed, 1));
  auto l = make_from(loop, seed);
  Rng rng(Rng::derive_seed(seed, 2));
  seconds = test::seconds_of([&] { loop.train(*l, rng, steps); });
  return l;
}

SwingupResult train_swingup(std::uint64_t seed, long episodes) {
  SwingupResult r;
  const auto l = train_seed(kSwingup, seed, episodes * 1000, r.seconds);
  Loop bottom(kSwingup, 0, {"env.init.theta=pi"});
  long len;
  r.from_bottom = greedy_episode(bottom, *l, 10.0, r.worst_bottom, len);
  Loop eval(kSwingup, Rng::derive_seed(seed, 3));
  double worst;
  for (int e = 0; e < 10; ++e) r.random_successes += greedy_episode(eval, *l, 10.0, worst, len);
  return r;
}

struct BalanceResult {
  int full_episodes = 0;  // of 10 greedy 3000-step episodes
  double seconds = 0.0;
  long solves = 0;
};

BalanceResult train_balance(std::uint64_t seed, long steps) {
  BalanceResult r;
  const auto l = train_seed(kBalance, seed, steps, r.seconds);
  TensorStore s;
  l->save(s);
  r.solves = s.get_int("counters.n_solves");
  Loop eval(kBalance, Rng::derive_seed(seed, 3));
  double worst;
  long len;
  for (int e = 0; e < 10; ++e) {
    greedy_episode(eval, *l, 0.0, worst, len);
    r.full_episodes += len == 3000;
  }
  return r;
}

}  // namespace

TEST_CASE("td_rbf swings up Doya's pendulum within 300 episodes (seed 0)", "[learning][td_rbf]") {
  const SwingupResult r = train_swingup(0, 300);
  std::printf(
      "td_rbf seed 0: from bottom %s (worst |theta| last 10 s %.3f), random starts %d/10, "
      "%.2f s train (%.0f steps/s)\n",
      r.from_bottom ? "held" : "failed", r.worst_bottom, r.random_successes, r.seconds,
      300000 / r.seconds);
  CHECK(r.from_bottom);
  CHECK(r.random_successes >= 9);
}

TEST_CASE("lspi balances Doya's pendulum for 3000 steps (seed 0)", "[learning][lspi]") {
  const BalanceResult r = train_balance(0, 20000);
  std::printf("lspi seed 0: %d/10 full 3000-step episodes after %ld solves, %.2f s train\n",
              r.full_episodes, r.solves, r.seconds);
  CHECK(r.full_episodes >= 9);
}

// Acceptance (issue 4): swing up and hold within 0.3 rad for the last 10 s of a 20 s episode,
// within 300 training episodes, 3 of 3 seeds; checked from hanging straight down and from
// 10 random starts.
TEST_CASE("td_rbf acceptance: swing-up within 300 episodes, seeds 0-2", "[slow][td_rbf]") {
  for (std::uint64_t seed : {0, 1, 2}) {
    const SwingupResult r = train_swingup(seed, 300);
    std::printf("td_rbf seed %lu: from bottom %s (worst %.3f rad), random starts %d/10, %.2f s\n",
                static_cast<unsigned long>(seed), r.from_bottom ? "held" : "failed", r.worst_bottom,
                r.random_successes, r.seconds);
    CAPTURE(seed, r.worst_bottom, r.random_successes);
    CHECK(r.from_bottom);
    CHECK(r.random_successes >= 9);
  }
}

// Acceptance (issue 4): a whole 3000-step episode in 9 of 10 greedy episodes from
// |theta| < 0.2 rad; seeds 0-9.
TEST_CASE("lspi acceptance: 3000-step balance in 9 of 10 episodes, seeds 0-9", "[slow][lspi]") {
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const BalanceResult r = train_balance(seed, 20000);
    std::printf("lspi seed %lu: %d/10 full episodes, %ld solves, %.2f s\n",
                static_cast<unsigned long>(seed), r.full_episodes, r.solves, r.seconds);
    CAPTURE(seed, r.full_episodes);
    CHECK(r.full_episodes >= 9);
  }
}
