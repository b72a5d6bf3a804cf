// REINFORCE (Williams 1992; seed 001 eqs. 2.42-2.44): the policy gradient of one update
// against finite differences of an independently computed surrogate (returns, mean and value
// baselines, the time-limit bootstrap), determinism, bit-exact checkpoint resume mid-episode,
// and measurable improvement on the Gymnasium Pendulum-v1 twin with a test-local loop.
// GCC 12 false positive in its own AVX-512 intrinsics (GCC bug 105593) under -march=native.
#if defined(__GNUC__) && !defined(__clang__)  // clang has no such warning
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/config_error.hpp"
#include "core/env/env.hpp"
#include "learners/registry.hpp"
#include "learners/reinforce.hpp"
#include "scenarios/scenario.hpp"
#include "tests/learner_harness.hpp"

namespace {

using rlx::Rng;
using rlx::test::EnvLoop;
using rlx::test::Values;

const rlx::Scenario& pendulum() { return rlx::test::shipped_scenario("pendulum/gym.yaml"); }

std::unique_ptr<rlx::Learner> make(Values values, const rlx::LearnerContext& ctx, Rng& rng) {
  return rlx::test::build_learner("reinforce", std::move(values), ctx, rng);
}

double greedy_return(rlx::Learner& l, int episodes, std::uint64_t seed) {
  return rlx::test::mean_greedy_return(l, pendulum(), episodes, seed);
}

}  // namespace

TEST_CASE("REINFORCE gradient matches finite differences of eq. 2.44's surrogate",
          "[unit][reinforce]") {
  // One 6-step episode of hand-made transitions; the surrogate
  //   J = -(1/N) sum_k log N(u_k; mu(s_k), sigma^2) (G_k - b_k)
  // is computed here from the networks as they were before the update.
  struct Case {
    std::string baseline;
    bool truncated;
  };
  for (const Case& c : {Case{"mean", false}, Case{"value", true}, Case{"none", false}}) {
    rlx::LearnerContext ctx;
    ctx.obs_dim = 2;
    ctx.act_dim = 1;
    Rng rng(4);
    auto learner = make({{"baseline", c.baseline},
                         {"hidden", "[3]"},
                         {"init", "glorot_uniform"},
                         {"gamma", "0.9"},
                         {"squash", "tanh"},
                         {"log_std_init", "-0.3"}},
                        ctx, rng);
    auto& l = dynamic_cast<rlx::Reinforce&>(*learner);
    const rlx::nn::Mlp<float> actor0 = l.actor();
    const rlx::nn::Mlp<float> critic0 = l.critic();
    const float log_std = l.log_std()(0);
    constexpr int kN = 6;
    Eigen::MatrixXf s(2, kN + 1);
    Eigen::VectorXf r(kN), u(kN);
    Rng data(9);
    for (int k = 0; k <= kN; ++k)
      s.col(k) << static_cast<float>(data.normal()), static_cast<float>(data.normal());
    for (int k = 0; k < kN; ++k) r(k) = static_cast<float>(data.normal());
    rlx::LearnerMetrics m;
    for (int k = 0; k < kN; ++k) {
      Eigen::MatrixXf so = s.col(k), sn = s.col(k + 1), act;
      l.act(so, rng, act);
      u(k) = std::atanh(act(0, 0));  // tanh squash: the sample u behind the action
      Eigen::VectorXf rw = r.segment(k, 1);
      const bool last = k == kN - 1;
      std::vector<std::uint8_t> te{static_cast<std::uint8_t>(last && !c.truncated)},
          tr{static_cast<std::uint8_t>(last && c.truncated)};
      rlx::TransitionBatch b{&so, &act, &rw, &sn, &te, &tr};
      l.observe(b);
      CHECK(l.update(rng, m) == last);
    }
    // Independent returns and baseline.
    rlx::nn::Mlp<float>::Workspace ws;
    std::vector<double> g(kN), b(kN, 0.0);
    double next = 0;
    if (c.truncated) next = critic0.forward(s.col(kN), ws)(0, 0);  // the time-limit bootstrap
    for (int k = kN - 1; k >= 0; --k) g[static_cast<std::size_t>(k)] = next = r(k) + 0.9 * next;
    double mean_g = 0;
    for (double x : g) mean_g += x / kN;
    for (int k = 0; k < kN; ++k) {
      if (c.baseline == "mean") b[static_cast<std::size_t>(k)] = mean_g;
      if (c.baseline == "value")
        b[static_cast<std::size_t>(k)] = critic0.forward(s.col(k), ws)(0, 0);
    }
    auto surrogate = [&](const rlx::nn::Mlp<double>& actor, double ls) {
      rlx::nn::Mlp<double>::Workspace wsd;
      double j = 0;
      for (int k = 0; k < kN; ++k) {
        const Eigen::VectorXd sk = s.col(k).cast<double>();
        const double mu = actor.forward(sk, wsd)(0, 0);
        const double z = (u(k) - mu) / std::exp(ls);
        const double logp = -0.5 * z * z - ls - 0.5 * std::log(2 * M_PI);
        j -= logp * (g[static_cast<std::size_t>(k)] - b[static_cast<std::size_t>(k)]) / kN;
      }
      return j;
    };
    rlx::nn::Mlp<double> ad(actor0.sizes(), actor0.hidden_activation(), actor0.output_activation());
    ad.params() = actor0.params().cast<double>();
    INFO("baseline " << c.baseline);
    const double h = 1e-5;
    for (Eigen::Index p = 0; p < ad.num_params(); ++p) {
      rlx::nn::Mlp<double> plus = ad, minus = ad;
      plus.params()(p) += h;
      minus.params()(p) -= h;
      const double fd = (surrogate(plus, log_std) - surrogate(minus, log_std)) / (2 * h);
      CHECK(l.actor().grad()(p) == Approx(fd).margin(2e-5).epsilon(2e-3));
    }
    const double fd_ls = (surrogate(ad, log_std + h) - surrogate(ad, log_std - h)) / (2 * h);
    CHECK(l.log_std_grad()(0) == Approx(fd_ls).margin(2e-5).epsilon(2e-3));
    CHECK(l.n_updates() == 1);
  }
}

TEST_CASE("REINFORCE refuses unknown baselines and squashings", "[unit][reinforce]") {
  rlx::LearnerContext ctx;
  ctx.obs_dim = 3;
  ctx.act_dim = 1;
  Rng rng(0);
  CHECK_THROWS_AS(make({{"baseline", "median"}}, ctx, rng), rlx::ConfigError);
  CHECK_THROWS_AS(make({{"squash", "sigmoid"}}, ctx, rng), rlx::ConfigError);
  CHECK_THROWS_AS(make({{"init", "kaiming"}}, ctx, rng), rlx::ConfigError);
}

TEST_CASE("REINFORCE is deterministic and resumes mid-episode bit for bit", "[unit][reinforce]") {
  const Values values{{"episodes_per_update", "2"}, {"hidden", "[16, 16]"}};
  auto train = [&](std::uint64_t seed, int steps) {
    EnvLoop loop(pendulum(), 2, seed);
    Rng rng(seed);
    auto l = make(values, loop.context(), rng);
    for (int k = 0; k < steps; ++k) loop.step(*l, rng);
    return std::make_pair(std::move(l), std::move(rng));
  };
  auto [a, ra] = train(3, 900);
  auto [b, rb] = train(3, 900);
  const auto& pa = dynamic_cast<rlx::Reinforce&>(*a);
  const auto& pb = dynamic_cast<rlx::Reinforce&>(*b);
  CHECK(pa.n_updates() == 4);  // 2 envs x 4 episodes of 200 steps, 2 episodes per update
  CHECK(pa.actor().params() == pb.actor().params());
  CHECK(pa.critic().params() == pb.critic().params());

  // Stop at step 1100 (mid-episode, with an unfinished batch), save, load into a fresh learner.
  EnvLoop loop1(pendulum(), 2, 5);
  Rng rng1(5);
  auto l1 = make(values, loop1.context(), rng1);
  for (int k = 0; k < 1100; ++k) loop1.step(*l1, rng1);
  rlx::TensorStore store;
  l1->save(store);
  EnvLoop loop2(pendulum(), 2, 77);
  Rng other(77);
  auto l2 = make(values, loop2.context(), other);
  l2->load(store);
  loop2.copy_state_from(loop1);
  Rng rng2 = rng1;
  for (int k = 0; k < 700; ++k) {
    loop1.step(*l1, rng1);
    loop2.step(*l2, rng2);
  }
  rlx::TensorStore s1, s2;
  l1->save(s1);
  l2->save(s2);
  CHECK(dynamic_cast<rlx::Reinforce&>(*l1).n_updates() == 9);  // 1800 steps x 2 envs / 400
  rlx::test::check_same_bytes(s1, s2);
  rlx::TensorStore broken = store;
  broken.tensors().erase("critic.1.weight");
  CHECK_THROWS_WITH(l2->load(broken), Catch::Contains("critic.1.weight"));
}

TEST_CASE("REINFORCE improves the greedy return on Gymnasium Pendulum", "[learning][reinforce]") {
  // gym_reinforce.yaml's settings (value baseline, normalised advantages, learning_rate 3e-3,
  // gamma 0.95, 4 envs, one update per 4 episodes), 1M env steps (1250 updates), seed 0.
  // Measured greedy return over 20 fixed episodes: -1221 before, -145 after (seeds 1 and 2 of
  // this loop: -1233 -> -148, -1219 -> -147). Required: a gain of at least 600 and better
  // than -400 (a random-torque or untrained policy scores about -1200).
  EnvLoop loop(pendulum(), 4, 0);
  Rng rng(0);
  auto l = make({{"gamma", "0.95"},
                 {"learning_rate", "3e-3"},
                 {"normalize_advantage", "true"},
                 {"episodes_per_update", "4"}},
                loop.context(), rng);
  const double before = greedy_return(*l, 20, 12345);
  for (int k = 0; k < 250000; ++k) loop.step(*l, rng);
  const double after = greedy_return(*l, 20, 12345);
  std::printf("reinforce on pendulum_gym: greedy return %.1f before, %.1f after 1M steps\n", before,
              after);
  CHECK(after > before + 600);
  CHECK(after > -400);
}
