// On-policy learners (PPO, A2C, seed 002's A2C a2c_meur) and their value types: GAE against
// an independent sum, VecNormalize statistics against pooled moments, RMSprop and orthogonal
// init against their definitions, the time-limit bootstrap, the Gaussian log-prob gradient
// against finite differences, determinism, bit-exact checkpoint resume, and learning on the
// Gymnasium Pendulum-v1 twin and the 001 cart-pole balance task with a test-local env loop.
// GCC 12 false positive in its own AVX-512 intrinsics (GCC bug 105593) under -march=native.
#if defined(__GNUC__) && !defined(__clang__)  // clang has no such warning
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "core/config_error.hpp"
#include "core/env/env.hpp"
#include "core/learn/policy_graph.hpp"
#include "core/learn/rollout_buffer.hpp"
#include "core/learn/running_mean_std.hpp"
#include "learners/gaussian_policy.hpp"
#include "learners/ppo.hpp"
#include "learners/registry.hpp"
#include "learners/rmsprop.hpp"
#include "scenarios/scenario.hpp"
#include "tests/learner_harness.hpp"

namespace {

using rlx::Rng;
using rlx::test::EnvLoop;
using rlx::test::Values;

std::unique_ptr<rlx::Learner> make(const std::string& type, Values values,
                                   const rlx::LearnerContext& ctx, Rng& rng) {
  return rlx::test::build_learner(type, std::move(values), ctx, rng);
}

double evaluate(rlx::Learner& l, const rlx::Scenario& sc, int episodes, std::uint64_t seed) {
  return rlx::test::mean_greedy_return(l, sc, episodes, seed);
}

const rlx::Scenario& pendulum() { return rlx::test::shipped_scenario("pendulum/gym.yaml"); }
const rlx::Scenario& balance() { return rlx::test::shipped_scenario("cartpole/balance.yaml"); }

// RL Zoo Pendulum-v1 PPO settings (use_sde false).
const Values kZooPendulumPpo = {{"n_steps", "1024"},       {"gamma", "0.9"},
                                {"learning_rate", "1e-3"}, {"gae_lambda", "0.95"},
                                {"n_epochs", "10"},        {"clip_range", "0.2"}};

struct Trained {
  std::unique_ptr<EnvLoop> loop;
  std::unique_ptr<rlx::Learner> learner;
  Rng rng;
};

Trained train(const rlx::Scenario& sc, const std::string& type, const Values& v, int n_envs,
              long steps, std::uint64_t seed) {
  Trained t{std::make_unique<EnvLoop>(sc, n_envs, seed), nullptr, Rng(seed)};
  t.learner = make(type, v, t.loop->context(steps), t.rng);
  while (t.loop->steps < steps) t.loop->step(*t.learner, t.rng);
  return t;
}

}  // namespace

// ---- GAE ---------------------------------------------------------------------------------

TEST_CASE("compute_gae equals the discounted sum of TD errors within each episode", "[unit]") {
  const int T = 6, E = 2;
  rlx::RolloutBuffer buf(T, E, 1, 1);
  Rng rng(3);
  for (int i = 0; i < T * E; ++i) {
    buf.rewards(i) = static_cast<float>(rng.uniform(-1, 1));
    buf.values(i) = static_cast<float>(rng.uniform(-1, 1));
  }
  buf.episode_end[2 * E + 0] = 1;  // env 0 ends at t = 2
  buf.episode_end[4 * E + 1] = 1;  // env 1 ends at t = 4
  buf.pos = T;
  Eigen::VectorXf last(E);
  last << 0.7f, -0.3f;
  const float gamma = 0.9f, lambda = 0.8f;
  rlx::compute_gae(buf, last, gamma, lambda);
  for (int e = 0; e < E; ++e)
    for (int t = 0; t < T; ++t) {
      // A_t = sum_k (gamma lambda)^k delta_{t+k}, stopping after the episode's last step.
      double a = 0, w = 1;
      for (int k = t; k < T; ++k) {
        const int i = k * E + e;
        const bool end = buf.episode_end[i];
        const double next_v = end ? 0.0 : (k == T - 1 ? last(e) : buf.values(i + E));
        a += w * (buf.rewards(i) + gamma * next_v - buf.values(i));
        if (end) break;
        w *= gamma * lambda;
      }
      CHECK(buf.advantages(t * E + e) == Approx(a).margin(1e-5));
      CHECK(buf.returns(t * E + e) == Approx(a + buf.values(t * E + e)).margin(1e-5));
    }
}

TEST_CASE("GAE with lambda 1 gives Monte-Carlo returns bootstrapped at the rollout end", "[unit]") {
  rlx::RolloutBuffer buf(4, 1, 1, 1);
  buf.rewards << 1, 2, 3, 4;
  buf.values << 0.5, -1, 2, 0.25;
  buf.pos = 4;
  Eigen::VectorXf last(1);
  last << 10.0f;
  rlx::compute_gae(buf, last, 0.5f, 1.0f);
  // R_3 = 4 + 0.5 * 10 = 9; R_2 = 3 + 0.5 * 9; R_1 = 2 + 0.5 R_2; R_0 = 1 + 0.5 R_1.
  const double r3 = 9, r2 = 3 + 0.5 * r3, r1 = 2 + 0.5 * r2, r0 = 1 + 0.5 * r1;
  CHECK(buf.returns(0) == Approx(r0));
  CHECK(buf.returns(1) == Approx(r1));
  CHECK(buf.returns(2) == Approx(r2));
  CHECK(buf.returns(3) == Approx(r3));
}

// ---- VecNormalize ------------------------------------------------------------------------

TEST_CASE("RunningMeanStd over batches equals the pooled moments", "[unit]") {
  Rng rng(5);
  rlx::RunningMeanStd rms(2);
  Eigen::MatrixXf all(2, 0);
  std::vector<Eigen::MatrixXf> batches;
  for (int b = 0; b < 5; ++b) {
    Eigen::MatrixXf x(2, 3 + b);
    for (int j = 0; j < x.cols(); ++j) {
      x(0, j) = static_cast<float>(rng.normal(3.0, 2.0));
      x(1, j) = static_cast<float>(rng.normal(-1.0, 0.1));
    }
    rms.update(x);
    Eigen::MatrixXf grown(2, all.cols() + x.cols());
    grown << all, x;
    all = grown;
  }
  const double n = static_cast<double>(all.cols());
  // The prior (mean 0, var 1, count 1e-4) shifts the result by O(1e-4 / n).
  for (int i = 0; i < 2; ++i) {
    const double mean = all.row(i).cast<double>().mean();
    const double var = (all.row(i).cast<double>().array() - mean).square().sum() / n;
    CHECK(rms.mean(i) == Approx(mean).epsilon(1e-4));
    CHECK(rms.var(i) == Approx(var).epsilon(1e-3));
  }
  CHECK(rms.count == Approx(n + 1e-4));
  Eigen::MatrixXf big(2, 1), out(2, 1);
  big << 1e6f, -1e6f;
  rlx::normalize_obs(rms, big, out, 10.0);
  CHECK(out(0, 0) == 10.0f);
  CHECK(out(1, 0) == -10.0f);
}

// ---- RMSprop, orthogonal init ------------------------------------------------------------

TEST_CASE("RmsProp follows torch.optim.RMSprop", "[unit]") {
  rlx::RmsProp opt(2, {0.1, 0.9, 1e-5});
  Eigen::VectorXf p(2), g(2);
  p << 1.0f, -2.0f;
  g << 0.5f, -1.0f;
  opt.step(p, g);
  // v = 0.1 g^2; p -= 0.1 g / (sqrt(v) + eps)
  for (int i = 0; i < 2; ++i) {
    const double v = 0.1 * g(i) * g(i);
    const double expect = (i == 0 ? 1.0 : -2.0) - 0.1 * g(i) / (std::sqrt(v) + 1e-5);
    CHECK(p(i) == Approx(expect).epsilon(1e-6));
  }
  const Eigen::VectorXf p1 = p;
  opt.step(p, g);
  for (int i = 0; i < 2; ++i) {
    const double v = 0.9 * 0.1 * g(i) * g(i) + 0.1 * g(i) * g(i);
    CHECK(p(i) == Approx(p1(i) - 0.1 * g(i) / (std::sqrt(v) + 1e-5)).epsilon(1e-6));
  }
}

TEST_CASE("orthogonal_init gives gain times a (semi-)orthogonal matrix", "[unit]") {
  Rng rng(1);
  Eigen::MatrixXf tall(64, 3), wide(2, 64);
  rlx::orthogonal_init(tall, 1.5f, rng);
  rlx::orthogonal_init(wide, 0.01f, rng);
  CHECK((tall.transpose() * tall - 2.25f * Eigen::MatrixXf::Identity(3, 3)).norm() < 1e-4);
  CHECK((wide * wide.transpose() - 1e-4f * Eigen::MatrixXf::Identity(2, 2)).norm() < 1e-8);
}

// ---- The Gaussian policy -----------------------------------------------------------------

TEST_CASE("Gaussian log-prob gradients match finite differences", "[unit]") {
  Rng rng(7);
  rlx::OnPolicyConfig cfg;
  cfg.obs_dim = 3;
  cfg.act_dim = 2;
  cfg.n_steps = 4;
  cfg.hidden = {8};
  cfg.log_std_init = -0.3f;
  rlx::GaussianActorCritic ac(cfg, rng);
  ac.actor.init(rlx::nn::Init::kGlorotUniform, rng);  // non-tiny output weights
  const int n = 4;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) ac.buffer.obs(k, i) = static_cast<float>(rng.uniform(-1, 1));
    for (int j = 0; j < 2; ++j) ac.buffer.actions(j, i) = static_cast<float>(rng.uniform(-1, 1));
  }
  const std::vector<int> idx = {0, 1, 2, 3};
  Eigen::VectorXf c(n), d(n);
  c << 0.3f, -1.2f, 0.8f, 0.5f;
  d << 1.0f, -0.5f, 0.25f, 2.0f;
  // L = sum_k c_k log pi_k + d_k V_k  + 0.7 sum_j log_std_j
  auto loss = [&] {
    ac.gather(idx.data(), n);
    ac.evaluate_minibatch();
    return static_cast<double>(c.dot(ac.mb_logp.head(n)) + d.dot(ac.mb_values.head(n)) +
                               0.7f * ac.log_std.sum());
  };
  loss();
  ac.zero_grad();
  ac.backward_minibatch(c, d, 0.7f);
  const Eigen::VectorXf ga = ac.actor.grad(), gc = ac.critic.grad(), gs = ac.log_std_grad;
  const float h = 1e-2f;
  auto fd = [&](float& p) {
    const float p0 = p;
    p = p0 + h;
    const double up = loss();
    p = p0 - h;
    const double down = loss();
    p = p0;
    return (up - down) / (2 * h);
  };
  for (int j = 0; j < 2; ++j) CHECK(gs(j) == Approx(fd(ac.log_std(j))).margin(2e-3));
  for (Eigen::Index i = 0; i < ac.actor.num_params(); i += 5)
    CHECK(ga(i) == Approx(fd(ac.actor.params()(i))).margin(3e-3));
  for (Eigen::Index i = 0; i < ac.critic.num_params(); i += 5)
    CHECK(gc(i) == Approx(fd(ac.critic.params()(i))).margin(3e-3));
}

TEST_CASE("A truncated episode is bootstrapped in the reward, a terminated one is not", "[unit]") {
  Rng rng(2);
  rlx::LearnerContext ctx = rlx::test::scenario_context(pendulum(), 0);  // obs 3, one action
  ctx.n_envs = 2;
  auto l = make("ppo", {{"n_steps", "4"}, {"gamma", "0.9"}}, ctx, rng);
  auto& ppo = dynamic_cast<rlx::Ppo&>(*l);
  Eigen::MatrixXf obs = Eigen::MatrixXf::Random(3, 2), next = Eigen::MatrixXf::Random(3, 2), act;
  Eigen::VectorXf r(2);
  r << 1.0f, 2.0f;
  std::vector<std::uint8_t> term = {1, 0}, trunc = {0, 1};
  l->act(obs, rng, act);
  CHECK(act.cwiseAbs().maxCoeff() <= 1.0f);
  l->observe({&obs, &act, &r, &next, &term, &trunc});
  rlx::nn::Mlp<float>::Workspace ws;
  const float v1 = ppo.policy().critic.forward(next.col(1), ws)(0, 0);
  const auto& buf = ppo.policy().buffer;
  CHECK(buf.rewards(0) == 1.0f);
  CHECK(buf.rewards(1) == Approx(2.0f + 0.9f * v1));
  CHECK(buf.episode_end[0] == 1);
  CHECK(buf.episode_end[1] == 1);
  // The stored action is the unclipped sample; its log-prob is the Gaussian's.
  const float mu = ppo.policy().actor.forward(obs.col(0), ws)(0, 0);
  const float a = buf.actions(0, 0);
  CHECK(buf.log_probs(0) == Approx(-0.5 * (a - mu) * (a - mu) - 0.5 * std::log(2 * M_PI)));
}

TEST_CASE("On-policy specs reject bad values and missing checkpoint tensors", "[unit]") {
  Rng rng(0);
  rlx::LearnerContext ctx;
  ctx.obs_dim = 3;
  ctx.act_dim = 1;
  CHECK_THROWS_AS(make("a2c", {{"variant", "keras"}}, ctx, rng), rlx::ConfigError);
  CHECK_THROWS_AS(make("ppo", {{"clip_range_vf", "-1"}}, ctx, rng), rlx::ConfigError);
  CHECK_THROWS_AS(make("ppo", {{"init", "glorot"}}, ctx, rng), rlx::ConfigError);
  auto l = make("ppo", {}, ctx, rng);
  rlx::TensorStore st;
  l->save(st);
  st.tensors().erase("adam.critic.m");
  try {
    l->load(st);
    FAIL("load accepted a checkpoint without adam.critic.m");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("adam.critic.m") != std::string::npos);
  }
  rlx::LearnerContext other = ctx;
  other.obs_dim = 4;
  auto l4 = make("ppo", {}, other, rng);
  rlx::TensorStore st4;
  l4->save(st4);
  CHECK_THROWS_AS(l->load(st4), std::runtime_error);
}

// ---- Determinism and checkpoints ---------------------------------------------------------

namespace {

struct Case {
  std::string type;
  Values values;
  int n_envs;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {"ppo", {{"n_steps", "64"}, {"batch_size", "32"}, {"n_epochs", "2"}}, 2},
      {"ppo",
       {{"n_steps", "50"},
        {"normalize_obs", "true"},
        {"normalize_reward", "true"},
        {"clip_range_vf", "0.2"}},
       3},
      {"a2c", {}, 2},
      {"a2c", {{"use_rms_prop", "false"}, {"normalize_obs", "true"}}, 1},
      {"a2c_meur",
       {{"n_epochs", "2"},
        {"train_samples", "200"},
        {"batch_size", "50"},
        {"target_update_interval", "2"}},
       2},
      {"a2c_meur",
       {{"n_epochs", "3"},
        {"train_samples", "200"},
        {"batch_size", "50"},
        {"target_kl", "0.001"},
        {"importance_clip", "1"},
        {"actor_learning_rate", "3e-4"}},
       2},
      {"a2c_meur",
       {{"n_epochs", "2"},
        {"train_samples", "200"},
        {"batch_size", "50"},
        {"linear_mean", "true"},
        {"learning_rate", "1e-4"}},
       1},
  };
  return c;
}

}  // namespace

TEST_CASE("On-policy learners are deterministic for a seed", "[unit]") {
  for (const auto& c : cases()) {
    INFO(c.type << " case with " << c.values.size() << " values");
    auto a = train(pendulum(), c.type, c.values, c.n_envs, 700, 11);
    auto b = train(pendulum(), c.type, c.values, c.n_envs, 700, 11);
    rlx::TensorStore sa, sb;
    a.learner->save(sa);
    b.learner->save(sb);
    CHECK(rlx::test::store_difference(sa, sb) == "");
    auto d = train(pendulum(), c.type, c.values, c.n_envs, 700, 12);
    rlx::TensorStore sd;
    d.learner->save(sd);
    CHECK(rlx::test::store_difference(sa, sd) != "");
  }
}

TEST_CASE("On-policy checkpoints resume bit for bit", "[unit]") {
  for (const auto& c : cases()) {
    INFO(c.type << " case with " << c.values.size() << " values");
    // Stop mid-rollout (500 is not a multiple of the rollout sizes) so the buffer matters.
    auto a = train(pendulum(), c.type, c.values, c.n_envs, 500, 21);
    rlx::TensorStore st;
    a.learner->save(st);
    Rng other(999);
    auto fresh = make(c.type, c.values, a.loop->context(500), other);
    fresh->load(st);
    Rng rng_copy = a.rng;
    // Both learners see the same transitions: the env loop is stepped by `a`, the fresh
    // learner is fed the same obs through its own act() with an identical rng copy.
    rlx::test::train_in_lockstep(*a.loop, *a.learner, a.rng, *fresh, rng_copy, 300, false);
    rlx::TensorStore sa, sb;
    a.learner->save(sa);
    fresh->save(sb);
    CHECK(rlx::test::store_difference(sa, sb) == "");
  }
}

// ---- Learning ----------------------------------------------------------------------------

namespace {

// Trains, evaluating the greedy policy (10 episodes) every `every` steps; returns the
// evaluations and prints them with the training speed.
// With final_episodes > 0 the last entry is the final policy's mean over that many episodes.
std::vector<double> learning_curve(const rlx::Scenario& sc, const std::string& type,
                                   const Values& v, int n_envs, long steps, long every,
                                   std::uint64_t seed, int final_episodes = 0) {
  EnvLoop loop(sc, n_envs, seed);
  Rng rng(seed);
  auto l = make(type, v, loop.context(steps), rng);
  std::vector<double> evals;
  double train_s = 0;
  long next = every;
  while (loop.steps < steps) {
    train_s += rlx::test::seconds_of([&] { loop.step(*l, rng); });
    if (loop.steps >= next) {
      next += every;
      evals.push_back(evaluate(*l, sc, 10, 1000 + seed));
    }
  }
  if (final_episodes > 0) evals.push_back(evaluate(*l, sc, final_episodes, 777));
  std::printf("%s on %s seed %llu, %ld steps (%.0f steps/s):", type.c_str(), sc.name.c_str(),
              static_cast<unsigned long long>(seed), loop.steps, loop.steps / train_s);
  for (double e : evals) std::printf(" %.1f", e);
  std::printf("\n");
  return evals;
}

double best(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

}  // namespace

TEST_CASE("PPO learns the Gymnasium pendulum swing-up (short)", "[learning]") {
  const auto evals = learning_curve(pendulum(), "ppo", kZooPendulumPpo, 4, 61440, 61440, 0);
  CHECK(evals.back() > -400.0);  // measured -152 at 40k steps, seed 0
}

TEST_CASE("A2C (sb3) learns the cart-pole balance task (short)", "[learning]") {
  const auto evals = learning_curve(balance(), "a2c", {}, 4, 100000, 100000, 0);
  CHECK(evals.back() > 300.0);  // measured 464 at 100k steps, seed 0 (random policy ~50)
}

TEST_CASE("PPO reaches -200 on the Gymnasium pendulum within 200k steps, seeds 0-9", "[slow]") {
  // Final greedy policy over 100 episodes (a 10-episode mean of Pendulum-v1 varies by about
  // +-25 with the initial states alone). One final evaluation per seed is noisy: with the
  // rlx train CLI over seeds 0-9, 7 of 10 (Eigen products) and 8 of 10 (core/nn/gemm) final
  // evaluations were >= -200, so "all of seeds 0-2" passed by chance about one time in three.
  // The acceptance is the mean over ten seeds and a majority of them.
  double sum = 0.0;
  int reached = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const auto evals =
        learning_curve(pendulum(), "ppo", kZooPendulumPpo, 4, 200000, 20000, seed, 100);
    sum += evals.back();
    reached += evals.back() >= -200.0 ? 1 : 0;
  }
  CHECK(sum / 10 >= -200.0);
  CHECK(reached >= 7);
}

TEST_CASE(
    "PPO (SB3 defaults) reaches 400 of 500 on the cart-pole balance task within 100k "
    "steps, seeds 0-2",
    "[slow]") {
  for (std::uint64_t seed : {0, 1, 2}) {
    const auto evals = learning_curve(balance(), "ppo", {}, 1, 100000, 10000, seed);
    CHECK(best(evals) >= 400.0);
  }
}

// ---- a2c_meur's optional trust region and importance weights ----------------------------

namespace {

// Forwards to a learner and keeps the metrics of its last update.
class MetricsTap final : public rlx::Learner {
 public:
  explicit MetricsTap(rlx::Learner& inner) : inner_(inner) {}
  void act(const Eigen::MatrixXf& o, Rng& r, Eigen::MatrixXf& a) override { inner_.act(o, r, a); }
  void act_greedy(const Eigen::MatrixXf& o, Eigen::MatrixXf& a) override {
    inner_.act_greedy(o, a);
  }
  void observe(const rlx::TransitionBatch& b) override { inner_.observe(b); }
  bool update(Rng& r, rlx::LearnerMetrics& m) override {
    const bool updated = inner_.update(r, m);
    if (updated) last = m;
    return updated;
  }
  void visit_state(rlx::StateVisitor& v) override { inner_.visit_state(v); }
  std::string name() const override { return inner_.name(); }
  double get(const std::string& key) const {
    for (const auto& [k, x] : last.values)
      if (k == key) return x;
    return std::nan("");
  }
  bool has(const std::string& key) const { return !std::isnan(get(key)); }
  rlx::LearnerMetrics last;

 private:
  rlx::Learner& inner_;
};

// One pendulum episode (200 steps, so one training step at its end), metrics of that update.
MetricsTap first_update(const Values& v, Trained& t) {
  t.loop = std::make_unique<EnvLoop>(pendulum(), 1, 5);
  t.learner = make("a2c_meur", v, t.loop->context(200), t.rng);
  MetricsTap tap(*t.learner);
  while (t.loop->steps < 200) t.loop->step(tap, t.rng);
  return tap;
}

}  // namespace

TEST_CASE("a2c_meur's target_kl stops the actor's epochs once the policy has moved", "[unit]") {
  const Values base = {{"n_epochs", "50"}, {"train_samples", "200"}, {"batch_size", "50"}};
  Trained off{nullptr, nullptr, Rng(5)}, on{nullptr, nullptr, Rng(5)};
  const auto tap_off = first_update(base, off);
  CHECK_FALSE(tap_off.has("actor_epochs"));  // Algorithm 3 as printed: no KL bookkeeping
  Values kl = base;
  kl.emplace_back("target_kl", "0.0001");
  const auto tap_on = first_update(kl, on);
  REQUIRE(tap_on.has("actor_epochs"));
  CHECK(tap_on.get("actor_epochs") < 50.0);  // stopped early ...
  CHECK(tap_on.get("kl") > 1.5 * 0.0001);    // ... because the KL passed 1.5 target_kl
  CHECK(tap_on.get("critic_loss") == Approx(tap_off.get("critic_loss")));  // critic unaffected
}

TEST_CASE("a2c_meur's importance weight is 1 on the acting policy's own fresh actions", "[unit]") {
  // One epoch of one minibatch over one episode's 200 transitions: the actor has not moved
  // since it acted, so pi(u | s) / b(u | s) = 1 for every sample (up to float rounding) and
  // the weighted loss equals the unweighted one. A weight read from the wrong memory slot, or
  // a behaviour log-density computed differently, would not.
  const Values base = {{"n_epochs", "1"}, {"train_samples", "200"}, {"batch_size", "200"}};
  Values is = base;
  is.emplace_back("importance_clip", "1000");
  Trained a{nullptr, nullptr, Rng(5)}, b{nullptr, nullptr, Rng(5)};
  const auto plain = first_update(base, a);
  const auto weighted = first_update(is, b);
  REQUIRE(plain.has("actor_loss"));
  CHECK(weighted.get("actor_loss") == Approx(plain.get("actor_loss")).epsilon(1e-4));
  CHECK(weighted.get("critic_loss") == Approx(plain.get("critic_loss")));
}

TEST_CASE("a2c_meur's linear_mean acts with the clipped raw mean and exports a clip head",
          "[unit]") {
  Trained lin{nullptr, nullptr, Rng(5)}, tanh_mean{nullptr, nullptr, Rng(5)};
  const Values base = {{"n_epochs", "1"}, {"train_samples", "200"}, {"batch_size", "200"}};
  Values v = base;
  v.emplace_back("linear_mean", "true");
  (void)first_update(v, lin);
  (void)first_update(base, tanh_mean);
  const auto g_lin = lin.learner->policy_graph();
  const auto g_tanh = tanh_mean.learner->policy_graph();
  REQUIRE(g_lin.has_value());
  REQUIRE(g_tanh.has_value());
  CHECK(g_lin->head == rlx::PolicyHead::kClip);
  CHECK(g_tanh->head == rlx::PolicyHead::kTanh);
  // The same initial weights and data: the raw means agree before the first update, so the
  // greedy actions of an untrained pair differ only by tanh against the clip.
  Trained a{nullptr, nullptr, Rng(9)}, b{nullptr, nullptr, Rng(9)};
  a.loop = std::make_unique<EnvLoop>(pendulum(), 1, 5);
  b.loop = std::make_unique<EnvLoop>(pendulum(), 1, 5);
  a.learner = make("a2c_meur", v, a.loop->context(200), a.rng);
  b.learner = make("a2c_meur", base, b.loop->context(200), b.rng);
  Eigen::MatrixXf obs(3, 4), act_a, act_b;
  obs << 0.1f, -0.5f, 1.0f, 0.0f, 0.9f, 0.3f, -1.0f, 0.2f, 5.0f, -8.0f, 0.5f, 2.0f;
  a.learner->act_greedy(obs, act_a);
  b.learner->act_greedy(obs, act_b);
  for (int k = 0; k < 4; ++k) {
    CHECK(act_a(0, k) >= -1.0f);
    CHECK(act_a(0, k) <= 1.0f);
    const float raw = std::atanh(act_b(0, k));
    CHECK(act_a(0, k) == Approx(std::clamp(raw, -1.0f, 1.0f)).margin(1e-5));
  }
}
