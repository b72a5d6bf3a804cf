// Off-policy learners (SAC, TD3, DDPG) and the replay buffer: buffer invariants, noise
// processes against their closed-form statistics, the squashed-Gaussian log-probability and
// actor gradient against independent computations, determinism, bit-exact checkpoint resume,
// and learning on the Gymnasium Pendulum-v1 twin with a test-local env loop.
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
#include "core/learn/replay_buffer.hpp"
#include "learners/off_policy_common.hpp"
#include "learners/registry.hpp"
#include "learners/sac.hpp"
#include "scenarios/scenario.hpp"
#include "tests/learner_harness.hpp"

using namespace rlx;
using rlx::test::EnvLoop;
using rlx::test::Values;

namespace {

const Scenario& pendulum() { return test::shipped_scenario("pendulum/gym.yaml"); }

// obs 3, one continuous action, dt 0.05.
LearnerContext pendulum_ctx(long total_steps = 20000) {
  return test::scenario_context(pendulum(), total_steps);
}

std::unique_ptr<Learner> make(const std::string& type, Values values, std::uint64_t seed,
                              const LearnerContext& ctx = pendulum_ctx()) {
  return test::build_learner(type, std::move(values), ctx, seed);
}

// Small, fast settings for the unit tests (small buffer so it wraps, tiny nets).
Values tiny(const std::string& type) {
  Values v = {{"hidden", "[16, 16]"},
              {"batch_size", "32"},
              {"buffer_size", "250"},
              {"learning_starts", "50"}};
  if (type != "sac") v.push_back({"noise_type", type == "ddpg" ? "ornstein_uhlenbeck" : "normal"});
  return v;
}

Eigen::MatrixXf random_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng) {
  Eigen::MatrixXf m(rows, cols);
  for (Eigen::Index k = 0; k < m.size(); ++k) m(k) = static_cast<float>(rng.uniform(-1, 1));
  return m;
}

}  // namespace

// ---- Replay buffer ------------------------------------------------------------------------

TEST_CASE("ReplayBuffer wraps around and samples only stored transitions", "[unit][replay]") {
  ReplayBuffer buf(5, 2, 1);
  CHECK(buf.size() == 0);
  // Transition k: obs = (k, -k), action = 10 k, reward = 100 k, next_obs = (k + 1, ...),
  // terminated = k odd. Every field is a function of k, so a sample is checkable.
  for (int k = 0; k < 8; ++k) {
    const float o[2] = {float(k), float(-k)}, a[1] = {10.0f * k}, n[2] = {k + 1.0f, -k - 1.0f};
    buf.add(o, a, 100.0f * k, n, k % 2 == 1);
  }
  CHECK(buf.size() == 5);
  CHECK(buf.full());
  CHECK(buf.pos() == 3);  // 8 adds into 5 slots
  Rng rng(3);
  ReplaySample s;
  buf.sample(400, rng, s);
  std::vector<int> hits(8, 0);
  for (int b = 0; b < 400; ++b) {
    const int k = static_cast<int>(s.obs(0, b));
    REQUIRE(k >= 3);  // transitions 0..2 were overwritten
    REQUIRE(k <= 7);
    ++hits[k];
    CHECK(s.obs(1, b) == -k);
    CHECK(s.actions(0, b) == 10.0f * k);
    CHECK(s.rewards(0, b) == 100.0f * k);
    CHECK(s.next_obs(0, b) == k + 1.0f);
    CHECK(s.terminated(0, b) == (k % 2 == 1 ? 1.0f : 0.0f));
  }
  for (int k = 3; k <= 7; ++k) CHECK(hits[k] > 40);  // uniform: 80 expected each
}

TEST_CASE("ReplayBuffer save/load restores contents and position", "[unit][replay]") {
  ReplayBuffer a(6, 3, 2);
  for (int k = 0; k < 4; ++k) {
    const float o[3] = {float(k), 1, 2}, act[2] = {0.5f, -0.5f}, n[3] = {3, 4, float(k)};
    a.add(o, act, float(k), n, false);
  }
  TensorStore store;
  SaveVisitor save(store);
  a.visit_state(save, "replay.");
  CHECK(store.at("replay.obs").shape == std::vector<std::int64_t>{4, 3});
  ReplayBuffer b(6, 3, 2);
  LoadVisitor load(store);
  b.visit_state(load, "replay.");
  CHECK(b.size() == 4);
  CHECK(b.pos() == 4);
  Rng r1(9), r2(9);
  ReplaySample s1, s2;
  a.sample(50, r1, s1);
  b.sample(50, r2, s2);
  CHECK(s1.obs == s2.obs);
  CHECK(s1.next_obs == s2.next_obs);
  CHECK(s1.rewards == s2.rewards);

  ReplayBuffer wrong(7, 3, 2);
  CHECK_THROWS_WITH(wrong.visit_state(load, "replay."), Catch::Contains("replay.capacity"));
  ReplayBuffer wider(6, 4, 2);
  CHECK_THROWS_WITH(wider.visit_state(load, "replay."), Catch::Contains("replay.obs"));
  store.tensors().erase("replay.next_obs");
  ReplayBuffer c(6, 3, 2);
  CHECK_THROWS_WITH(c.visit_state(load, "replay."), Catch::Contains("replay.next_obs"));
}

// ---- Noise processes ----------------------------------------------------------------------

TEST_CASE("Ornstein-Uhlenbeck noise has the stationary moments of its Euler recursion",
          "[unit][noise]") {
  // n_t = (1 - theta dt) n_{t-1} + theta mu dt + sigma sqrt(dt) xi is AR(1): stationary mean mu,
  // variance sigma^2 dt / (1 - (1 - theta dt)^2).
  offp::NoiseConfig cfg;
  cfg.type = offp::NoiseType::kOrnsteinUhlenbeck;
  cfg.mu = 0.3;
  cfg.theta = 0.15;
  cfg.sigma = 0.2;
  cfg.dt = 0.05;
  offp::ActionNoise noise(cfg, 1, 1);
  Rng rng(1);
  Eigen::MatrixXf a(1, 1);
  const double phi = 1.0 - cfg.theta * cfg.dt;
  const double var = cfg.sigma * cfg.sigma * cfg.dt / (1.0 - phi * phi);
  // Burn in past the relaxation time 1 / (theta dt) ~ 133 steps, then average.
  for (int t = 0; t < 5000; ++t) {
    a.setZero();
    noise.add_to(a, rng);
  }
  double s = 0, s2 = 0;
  const int n = 400000;
  for (int t = 0; t < n; ++t) {
    a.setZero();
    noise.add_to(a, rng);
    s += a(0, 0);
    s2 += double(a(0, 0)) * a(0, 0);
  }
  const double mean = s / n, v = s2 / n - mean * mean;
  // Autocorrelated samples: the effective count is n (1 - phi) / (1 + phi) ~ 1500.
  CHECK(mean == Approx(cfg.mu).margin(4 * std::sqrt(var / 1500)));
  CHECK(v == Approx(var).epsilon(0.1));
  // Reset returns the state to 0: the next draw is theta mu dt + sigma sqrt(dt) xi.
  noise.reset(0);
  TensorStore st;
  SaveVisitor save(st);
  noise.visit_state(save, "noise.");
  CHECK(st.get_vector_f64("noise.ou_state") == std::vector<double>{0.0});
}

TEST_CASE("Normal action noise has mean mu and std sigma", "[unit][noise]") {
  offp::NoiseConfig cfg;
  cfg.type = offp::NoiseType::kNormal;
  cfg.mu = -0.1;
  cfg.sigma = 0.3;
  offp::ActionNoise noise(cfg, 2, 3);
  Rng rng(2);
  Eigen::MatrixXf a(2, 3);
  double s = 0, s2 = 0;
  const int n = 20000;
  for (int t = 0; t < n; ++t) {
    a.setZero();
    noise.add_to(a, rng);
    s += a.sum();
    s2 += a.squaredNorm();
  }
  const double m = s / (6.0 * n), v = s2 / (6.0 * n) - m * m;
  CHECK(m == Approx(-0.1).margin(0.01));
  CHECK(std::sqrt(v) == Approx(0.3).epsilon(0.02));
}

// ---- Squashed Gaussian --------------------------------------------------------------------

TEST_CASE("Squashed Gaussian log-probability matches the change-of-variables density",
          "[unit][sac]") {
  // For a = tanh(u), u ~ N(mu, std^2): p(a) = N(atanh(a); mu, std) / (1 - a^2). Computed here
  // in double from the returned action alone (independently of the sampler's eps).
  Eigen::MatrixXf out(4, 3);  // act_dim 2, batch 3: rows mu0, mu1, log_std0, log_std1
  out << 0.3f, -1.0f, 0.0f,   //
      0.1f, 0.5f, -0.2f,      //
      -0.5f, -25.0f, 1.0f,    // -25 clamps to -20
      0.2f, 0.0f, 3.0f;       // 3 clamps to 2 (wide; keep |a| away from 1 in float)
  Rng rng(4);
  Eigen::MatrixXf eps, a, logp;
  sac::sample_squashed(out, rng, eps, a, logp);
  for (int b = 0; b < 3; ++b) {
    double lp = 0.0;
    for (int j = 0; j < 2; ++j) {
      const double mu = out(j, b);
      const double ls = std::clamp(double(out(2 + j, b)), -20.0, 2.0);
      const double x = a(j, b);
      const double u = mu + std::exp(ls) * eps(j, b);  // atanh(a) loses digits near |a| = 1
      CHECK(std::atanh(x) == Approx(u).epsilon(1e-3).margin(1e-4));
      lp += -0.5 * std::pow((u - mu) / std::exp(ls), 2) - ls -
            0.5 * std::log(2 * std::numbers::pi) - std::log(1 - x * x + 1e-6);
    }
    CHECK(logp(0, b) == Approx(lp).epsilon(1e-4).margin(1e-3));
  }
}

// ---- Whole learners ------------------------------------------------------------------------

TEST_CASE("Off-policy specs carry SB3 names and defaults", "[unit][offp]") {
  auto dflt = [](const std::string& learner, const std::string& name) {
    for (const auto& p : find_learner(learner).params)
      if (p.name == name) return p.default_value;
    return std::string("<absent>");
  };
  CHECK(dflt("sac", "learning_rate") == "3e-4");
  CHECK(dflt("sac", "hidden") == "[256, 256]");
  CHECK(dflt("sac", "ent_coef") == "auto");
  CHECK(dflt("sac", "batch_size") == "256");
  CHECK(dflt("td3", "learning_rate") == "1e-3");
  CHECK(dflt("ddpg", "learning_rate") == "1e-3");
  CHECK(dflt("td3", "hidden") == "[400, 300]");
  CHECK(dflt("td3", "policy_delay") == "2");
  CHECK(dflt("td3", "target_policy_noise") == "0.2");
  CHECK(dflt("td3", "target_noise_clip") == "0.5");
  CHECK(dflt("ddpg", "hidden") == "[400, 300]");
  CHECK(dflt("ddpg", "critic_loss") == "mse");
  CHECK(dflt("td3", "noise_dt") == "0");
  CHECK(dflt("ddpg", "policy_delay") == "<absent>");  // fixed at 1 for DDPG
  for (const char* l : {"sac", "td3", "ddpg"}) {
    CHECK(dflt(l, "buffer_size") == "1000000");
    CHECK(dflt(l, "learning_starts") == "100");
    CHECK(dflt(l, "tau") == "0.005");
    CHECK(dflt(l, "gamma") == "0.99");
  }
  auto bad_key = [](const std::string& type, const std::string& k, const std::string& v) {
    try {
      make(type, {{k, v}}, 0);
    } catch (const ConfigError& e) {
      return e.key();
    }
    return std::string("<no error>");
  };
  CHECK(bad_key("sac", "ent_coef", "autox") == "learner.ent_coef");
  CHECK(bad_key("sac", "ent_coef", "-1") == "learner.ent_coef");
  CHECK(bad_key("sac", "target_entropy", "high") == "learner.target_entropy");
  CHECK(bad_key("td3", "noise_type", "pink") == "learner.noise_type");
  CHECK(bad_key("ddpg", "critic_loss", "l3") == "learner.critic_loss");
  CHECK(bad_key("ddpg", "activation", "swish") == "learner.activation");
  LearnerContext discrete = pendulum_ctx();
  discrete.n_actions = 3;
  CHECK_THROWS_WITH(make("sac", {}, 0, discrete), Catch::Contains("continuous"));
}

TEST_CASE("Off-policy actions: uniform warm-up, then bounded policy actions", "[unit][offp]") {
  for (const std::string type : {"sac", "td3", "ddpg"}) {
    CAPTURE(type);
    auto learner = make(type, tiny(type), 1);
    EnvLoop loop(pendulum(), 5);
    Rng rng(6);
    double s2 = 0;
    for (int t = 0; t < 50; ++t) {  // learning_starts = 50: all uniform (plus noise)
      loop.step(*learner, rng);
      const float a = loop.actions(0, 0);
      REQUIRE(std::abs(a) <= 1.0f);
      s2 += a * a;
    }
    CHECK(s2 / 50 > 0.15);  // U(-1, 1) has E[a^2] = 1/3; a policy at init would be near 0
    for (int t = 0; t < 150; ++t) {
      loop.step(*learner, rng);
      REQUIRE(std::abs(loop.actions(0, 0)) <= 1.0f);
    }
    Eigen::MatrixXf obs = random_matrix(3, 7, rng), act;
    learner->act_greedy(obs, act);
    CHECK(act.rows() == 1);
    CHECK(act.cols() == 7);
    CHECK(act.cwiseAbs().maxCoeff() <= 1.0f);
  }
}

TEST_CASE("Off-policy learners are deterministic for a seed", "[unit][offp]") {
  for (const std::string type : {"sac", "td3", "ddpg"}) {
    CAPTURE(type);
    TensorStore s[2];
    for (int run = 0; run < 2; ++run) {
      auto learner = make(type, tiny(type), 11);
      EnvLoop loop(pendulum(), 12);
      Rng rng(13);
      loop.train(*learner, rng, 400);
      learner->save(s[run]);
    }
    CHECK(test::store_difference(s[0], s[1]) == "");
    // A different learner seed gives different weights.
    auto other = make(type, tiny(type), 99);
    TensorStore s3;
    other->save(s3);
    CHECK(s3.at("actor.0.weight").bytes != s[0].at("actor.0.weight").bytes);
  }
}

TEST_CASE("Off-policy checkpoint round trip continues bit for bit", "[unit][offp]") {
  for (const std::string type : {"sac", "td3", "ddpg"}) {
    CAPTURE(type);
    auto a = make(type, tiny(type), 21);
    auto b = make(type, tiny(type), 777);  // other init: load must overwrite everything
    EnvLoop loop(pendulum(), 22);
    Rng rng_a(23);
    // 330 steps: past learning_starts and past the 250-slot buffer wrap; mid-episode. Then
    // both continue 200 steps in lockstep on the same env: every action must agree exactly.
    const TensorStore store = test::check_lockstep_resume(loop, *a, rng_a, *b, 330, 200);

    // A tensor missing or of the wrong size is named.
    TensorStore broken = store;
    broken.tensors().erase("critic1_opt.v");
    auto c = make(type, tiny(type), 5);
    CHECK_THROWS_WITH(c->load(broken), Catch::Contains("critic1_opt.v"));
    auto wider = make(type, {{"hidden", "[17, 16]"}, {"buffer_size", "250"}}, 5);
    CHECK_THROWS_WITH(wider->load(store), Catch::Contains("actor.0.weight"));
  }
}

TEST_CASE("SAC actor-output gradient matches finite differences", "[unit][sac]") {
  // J(out) = alpha_w sum log pi + sum C .* a with eps held fixed (same Rng seed each call).
  Eigen::MatrixXf out(4, 3);
  out << 0.3f, -0.8f, 0.1f,  //
      0.1f, 0.5f, -0.2f,     //
      -0.5f, -1.0f, 0.4f,    //
      0.2f, -25.0f, 3.0f;    // clamped entries: zero log_std gradient
  const Eigen::MatrixXf C =
      (Eigen::MatrixXf(2, 3) << 0.7f, -0.2f, 0.4f, -1.1f, 0.3f, 0.9f).finished();
  const float alpha_w = 0.35f;
  auto J = [&](const Eigen::MatrixXf& o) {
    Rng rng(8);
    Eigen::MatrixXf eps, a, logp;
    sac::sample_squashed(o, rng, eps, a, logp);
    return double(alpha_w) * logp.cast<double>().sum() +
           (C.cast<double>().array() * a.cast<double>().array()).sum();
  };
  Rng rng(8);
  Eigen::MatrixXf eps, a, logp, dout;
  sac::sample_squashed(out, rng, eps, a, logp);
  sac::squashed_backward(out, eps, a, C, alpha_w, dout);
  for (int k = 0; k < out.size(); ++k) {
    const float h = 1e-2f;
    Eigen::MatrixXf p = out, m = out;
    p(k) += h;
    m(k) -= h;
    const double fd = (J(p) - J(m)) / (2.0 * h);
    CAPTURE(k);
    CHECK(dout(k) == Approx(fd).epsilon(2e-2).margin(2e-3));
  }
  CHECK(dout(3, 1) == 0.0f);  // log_std -25 sits below the clamp
  CHECK(dout(3, 2) == 0.0f);  // log_std 3 sits above it
}

// ---- Learning ------------------------------------------------------------------------------

namespace {

// SB3 RL-Zoo-like Pendulum-v1 settings (64-64 networks).
Values zoo_sac() { return {{"learning_rate", "1e-3"}, {"hidden", "[64, 64]"}}; }
Values zoo_td3() {
  return {{"hidden", "[64, 64]"}, {"noise_type", "normal"}, {"noise_sigma", "0.1"}};
}

using RunResult = test::LearningRun;

RunResult run_pendulum(const std::string& type, const Values& values, std::uint64_t seed,
                       long steps, long eval_every, int eval_episodes, double threshold) {
  return test::train_with_evaluations(pendulum(), type, values, pendulum_ctx(steps), seed,
                                      {steps, eval_every, eval_episodes, threshold});
}

// The timing configuration: batch 100 instead of SB3's 256.
Values with_batch_100(Values v) {
  v.push_back({"batch_size", "100"});
  return v;
}

// The default-suite learning check (seed 0, 5 greedy episodes every 2000 steps): the best
// evaluation within `steps` steps beats -400.
void check_swings_up(const std::string& type, const Values& values, long steps) {
  const RunResult r = run_pendulum(type, values, 0, steps, 2000, 5, -400);
  CAPTURE(r.final_return, r.seconds);
  CHECK(r.best_return > -400);
}

}  // namespace

// Default-suite learning checks, ~1 s each: batch 100 (the timing configuration), evaluated
// every 2000 steps on 5 greedy episodes; a random or a non-swinging policy scores about -1200
// to -800, a swing-up about -150. Measured (this machine, seed 0): SAC best -132 by 6000 steps,
// TD3 -170 by 10000, DDPG -130 by 8000; seeds 1-3 gave bests -121 to -193.
TEST_CASE("SAC learns to swing up Gymnasium Pendulum", "[learning][sac]") {
  check_swings_up("sac", with_batch_100(zoo_sac()), 6000);
}

TEST_CASE("TD3 learns to swing up Gymnasium Pendulum", "[learning][td3]") {
  check_swings_up("td3", with_batch_100(zoo_td3()), 10000);
}

TEST_CASE("DDPG with 003-style networks and OU noise learns Gymnasium Pendulum",
          "[learning][ddpg]") {
  check_swings_up("ddpg",
                  {{"actor_hidden", "[64, 64, 64]"},
                   {"critic_hidden", "[32, 32, 32]"},
                   {"noise_type", "ornstein_uhlenbeck"},
                   {"noise_sigma", "0.2"},
                   {"batch_size", "100"}},
                  8000);
}

// Acceptance: mean greedy return >= -200 over 10 episodes within 20,000 steps, seeds 0-2.
TEST_CASE("SAC and TD3 acceptance on Gymnasium Pendulum", "[slow][sac][td3]") {
  for (const std::string type : {"sac", "td3"}) {
    for (std::uint64_t seed : {0, 1, 2}) {
      const RunResult r =
          run_pendulum(type, type == "sac" ? zoo_sac() : zoo_td3(), seed, 20000, 2000, 10, -200);
      std::printf(
          "%s seed %lu: final %.1f best %.1f first >= -200 at %ld steps; %.2f s train "
          "(%.0f steps/s)\n",
          type.c_str(), static_cast<unsigned long>(seed), r.final_return, r.best_return,
          r.first_step_reaching, r.seconds, 20000 / r.seconds);
      CAPTURE(type, seed, r.final_return, r.best_return);
      CHECK(r.first_step_reaching > 0);  // a 10-episode evaluation reached -200
    }
  }
}

// Figures only (no timed assertion): the reference figures are SAC 10k steps, batch 100, 64-64,
// one gradient step per env step ~2.9 s; TD3 20k steps ~3.7 s.
TEST_CASE("Off-policy training speed on Gymnasium Pendulum", "[slow][timing]") {
  const RunResult s = run_pendulum("sac", with_batch_100(zoo_sac()), 0, 10000, 2000, 5, -200);
  const RunResult t = run_pendulum("td3", with_batch_100(zoo_td3()), 0, 20000, 2000, 5, -200);
  std::printf(
      "timing: sac 10k steps batch 100 64-64: %.2f s (%.0f steps/s, best %.1f); td3 20k "
      "steps batch 100 64-64: %.2f s (%.0f steps/s, best %.1f)\n",
      s.seconds, 10000 / s.seconds, s.best_return, t.seconds, 20000 / t.seconds, t.best_return);
  // The timed configuration must also be one that learns.
  CHECK(s.best_return > -400);
  CHECK(t.best_return > -400);
}

TEST_CASE("Off-policy schedule follows SB3's train_freq / gradient_steps / learning_starts",
          "[unit][offp]") {
  // n_envs 2, train_freq 4, gradient_steps -1 (= transitions collected, 8), learning_starts 50:
  // SB3 trains after every 4th lockstep step once num_timesteps > 50, i.e. first at step 28.
  LearnerContext ctx = pendulum_ctx();
  ctx.n_envs = 2;
  for (const std::string type : {"sac", "td3"}) {
    CAPTURE(type);
    auto v = tiny(type);
    v.push_back({"train_freq", "4"});
    v.push_back({"gradient_steps", "-1"});
    auto learner = make(type, v, 3, ctx);
    Rng rng(4), data(5);
    Eigen::MatrixXf obs(3, 2), next(3, 2), act;
    Eigen::VectorXf rew(2);
    std::vector<std::uint8_t> term = {0, 1}, trunc = {0, 0};
    std::vector<int> update_steps;
    double last_n_updates = 0;
    for (int t = 1; t <= 40; ++t) {
      obs = random_matrix(3, 2, data);
      next = random_matrix(3, 2, data);
      rew = random_matrix(2, 1, data);
      learner->act(obs, rng, act);
      REQUIRE(act.rows() == 1);
      REQUIRE(act.cols() == 2);
      learner->observe({&obs, &act, &rew, &next, &term, &trunc});
      LearnerMetrics m;
      if (learner->update(rng, m)) {
        update_steps.push_back(t);
        for (const auto& [k, x] : m.values)
          if (k == "n_updates") last_n_updates = x;
        CHECK(std::isfinite(m.values.front().second));
      }
    }
    CHECK(update_steps == std::vector<int>{28, 32, 36, 40});
    CHECK(last_n_updates == 32);
  }
}
