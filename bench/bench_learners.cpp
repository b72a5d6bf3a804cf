// GCC 12 false positive in its own AVX-512 intrinsics (GCC bug 105593) under -march=native.
#if defined(__GNUC__) && !defined(__clang__)  // clang has no such warning
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
// The update of every network learner at 64-64 and 256-256 hidden layers, on synthetic
// Pendulum-shaped transitions (obs 3, act 1; DQN obs 4 with 2 actions), and the heap
// allocations per update after warm-up (counting malloc wrappers below, this binary only).
//
// One benchmark iteration is one call of Learner::update() that trains, with the observe()
// calls that make it due:
//   sac, td3, ddpg, dqn   one gradient step on a replay batch (batch 100 at 64-64, as
//                          ../shared/anchors/vs_rltools.sh; 256 at 256-256, SB3's SAC)
//   ppo, a2c, reinforce    one rollout's update (ppo: 1024 steps x 2 epochs of batch 256;
//                          a2c: 5 steps x 4 envs; reinforce: 1 episode of 200 steps)
//   dqn_continuous         one per-episode fit (002: 2,000-sample window, 100 epochs of 128)
//   a2c_meur               one training step (002: 1,000 experiences, 100 epochs of 100)
// items_per_second is updates per second; allocs_per_update counts malloc calls in
// the timed iterations (observe and update) divided by the iterations.
// Run: build/bench_learners [--benchmark_filter=sac]
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/learn/learner.hpp"
#include "core/random/rng.hpp"
#include "learners/registry.hpp"

namespace {
std::atomic<long> g_allocs{0};
}  // namespace

// Counting wrappers of glibc's allocator (this binary only): operator new and Eigen's
// aligned_malloc both end in malloc, so every heap block is counted.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  g_allocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  g_allocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  g_allocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void* memalign(std::size_t align, std::size_t n) {
  g_allocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(align, n);
}
void* aligned_alloc(std::size_t align, std::size_t n) { return memalign(align, n); }
int posix_memalign(void** out, std::size_t align, std::size_t n) {
  *out = memalign(align, n);
  return *out == nullptr ? 12 /* ENOMEM */ : 0;
}
void free(void* p) { __libc_free(p); }
}

namespace {

using namespace rlx;
using Values = std::vector<std::pair<std::string, std::string>>;

struct Case {
  std::string learner;
  Values values;  // at 64-64; the 256-256 variant overrides hidden (and batch where noted)
  bool discrete = false;
  int n_envs = 1;
  int episode = 200;  // env steps per synthetic episode (truncation)
};

std::vector<Case> cases() {
  const Values off = {{"learning_starts", "100"}, {"buffer_size", "10000"}};
  auto with = [](Values v, Values more) {
    v.insert(v.end(), more.begin(), more.end());
    return v;
  };
  return {
      {"sac", with(off, {{"ent_coef", "auto_0.5"}, {"learning_rate", "1e-3"}})},
      {"td3", with(off, {{"noise_type", "normal"}, {"policy_delay", "2"}})},
      {"ddpg", off},
      {"dqn", with(off, {{"train_freq", "1"}, {"gradient_steps", "1"}}), true},
      {"ppo", {{"n_steps", "1024"}, {"n_epochs", "2"}, {"batch_size", "256"}}, false, 4},
      {"a2c", {{"n_steps", "5"}}, false, 4},
      {"reinforce", {}},
      {"dqn_continuous", {}},
      {"a2c_meur", {}},
  };
}

// Feeds synthetic transitions until update() trains; returns the number of observe() calls.
struct Driver {
  Driver(const Case& c, int hidden) : rng(1), env_rng(2) {
    Values v = c.values;
    const std::string h = "[" + std::to_string(hidden) + ", " + std::to_string(hidden) + "]";
    v.emplace_back("hidden", h);
    const bool replay =
        c.learner == "sac" || c.learner == "td3" || c.learner == "ddpg" || c.learner == "dqn";
    if (replay) v.emplace_back("batch_size", hidden >= 256 ? "256" : "100");
    ctx.obs_dim = c.discrete ? 4 : 3;
    ctx.act_dim = 1;
    ctx.n_actions = c.discrete ? 2 : 0;
    ctx.n_envs = c.n_envs;
    ctx.total_steps = 1'000'000'000;
    ctx.dt = 0.05f;
    const LearnerConfig cfg{c.learner, v};
    validate_learner_config(cfg);
    Rng init(0);
    learner = find_learner(c.learner).make(cfg, ctx, init);
    episode = c.episode;
    obs = Eigen::MatrixXf::Zero(ctx.obs_dim, c.n_envs);
    next_obs = obs;
    rewards = Eigen::VectorXf::Zero(c.n_envs);
    terminated.assign(static_cast<std::size_t>(c.n_envs), 0);
    truncated.assign(static_cast<std::size_t>(c.n_envs), 0);
    for (Eigen::Index k = 0; k < obs.size(); ++k)
      obs(k) = static_cast<float>(env_rng.uniform(-1, 1));
  }

  void run_until_update() {
    for (;;) {
      learner->act(obs, rng, actions);
      for (Eigen::Index k = 0; k < next_obs.size(); ++k)
        next_obs(k) = static_cast<float>(env_rng.uniform(-1, 1));
      for (Eigen::Index e = 0; e < rewards.size(); ++e)
        rewards(e) = static_cast<float>(env_rng.uniform(-2, 0));
      ++t;
      for (auto& x : truncated) x = t % episode == 0 ? 1 : 0;
      const TransitionBatch b{&obs, &actions, &rewards, &next_obs, &terminated, &truncated};
      learner->observe(b);
      std::swap(obs, next_obs);
      if (learner->update(rng, metrics)) return;
    }
  }

  LearnerContext ctx;
  std::unique_ptr<Learner> learner;
  Rng rng, env_rng;
  Eigen::MatrixXf obs, next_obs, actions;
  Eigen::VectorXf rewards;
  std::vector<std::uint8_t> terminated, truncated;
  LearnerMetrics metrics;
  long t = 0;
  int episode = 200;
};

void Update(benchmark::State& state, const Case& c, int hidden) {
  Driver d(c, hidden);
  for (int k = 0; k < 3; ++k) d.run_until_update();  // warm-up: buffers sized, past learning_starts
  const long before = g_allocs.load();
  for (auto _ : state) d.run_until_update();
  const long allocs = g_allocs.load() - before;
  state.SetItemsProcessed(state.iterations());
  state.counters["allocs_per_update"] =
      static_cast<double>(allocs) / static_cast<double>(state.iterations());
}

const int kRegistered = [] {
  for (const Case& c : cases())
    for (const int hidden : {64, 256}) {
      const std::string name =
          c.learner + "/" + std::to_string(hidden) + "-" + std::to_string(hidden);
      auto* b = benchmark::RegisterBenchmark(
          name.c_str(), [c, hidden](benchmark::State& s) { Update(s, c, hidden); });
      b->Unit(benchmark::kMillisecond);
      if (c.learner == "dqn_continuous" || c.learner == "a2c_meur") b->Iterations(3);
    }
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
