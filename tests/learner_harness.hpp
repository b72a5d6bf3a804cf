#pragma once
// Scaffolding the learner tests share (test_off_policy, test_value_based, test_rbf_learners,
// test_on_policy, test_reinforce, test_dqn_continuous): shipped scenarios, building a learner
// the way the loader validates it, a test-local env loop in the trainer's order (the runner
// itself is not used, so a test sees every transition), greedy evaluation, checkpoint
// comparison and the "save mid-run, reload into a fresh learner, continue in lockstep" resume
// check. Running the rlx binary is tests/cli_helpers.hpp's job; what every learner must do
// through the real trial runner (results/train/train_run) is tests/test_learner_conformance.cpp's.
#include <Eigen/Dense>
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/env/env.hpp"
#include "core/io/tensor_store.hpp"
#include "core/learn/learner.hpp"
#include "core/random/rng.hpp"
#include "learners/registry.hpp"
#include "scenarios/scenario.hpp"

namespace rlx::test {

using Values = std::vector<std::pair<std::string, std::string>>;

// ---- Scenarios and learners -----------------------------------------------------------------

// RLX_SOURCE_DIR/scenarios/RELATIVE, e.g. scenario_path("pendulum/gym.yaml").
std::string scenario_path(const std::string& relative);
// A shipped scenario, loaded once per test run (strict loader, no --set overrides).
const Scenario& shipped_scenario(const std::string& relative);

// Validates `cfg` as the scenario loader does (unknown keys, bad values: ConfigError), then
// builds it through the registry with initial weights drawn from `rng`.
std::unique_ptr<Learner> build_learner(const LearnerConfig& cfg, const LearnerContext& ctx,
                                       Rng& rng);
std::unique_ptr<Learner> build_learner(const std::string& type, Values values,
                                       const LearnerContext& ctx, Rng& rng);
// The same with a fresh Rng(seed): two learners of one seed start from the same weights.
std::unique_ptr<Learner> build_learner(const std::string& type, Values values,
                                       const LearnerContext& ctx, std::uint64_t seed);

// The context the trainer gives a learner on one env of `sc` (its dims, n_actions and dt)
// with a training budget of `total_steps`.
LearnerContext scenario_context(const Scenario& sc, long total_steps);

// Wall time of f() in seconds (for the printed steps/s figures; no test asserts on it).
template <class F>
double seconds_of(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// ---- The env loop ---------------------------------------------------------------------------

// n envs of one scenario stepped in lockstep in the trainer's order: act on every env's
// observation (one column each), step every env, observe the batch, update, then reset the
// envs whose episode ended (next_obs keeps their final observation, as TransitionBatch
// requires). Discrete scenarios (env.actions) are stepped with the action index in row 0.
// The env never sets truncated together with terminated, so `truncated` is the time limit.
struct EnvLoop {
  Scenario scenario;  // the envs are built from this copy
  std::vector<std::unique_ptr<Env>> envs;
  std::vector<Rng> env_rngs;
  bool discrete = false;
  Eigen::MatrixXf obs, next_obs, actions;  // features x n_envs
  Eigen::VectorXf rewards;
  std::vector<std::uint8_t> terminated, truncated;
  std::vector<double> raw_obs;           // env 0's last observation, in double
  std::vector<double> episode_returns;   // running return of each env's episode
  std::vector<double> finished_returns;  // returns of the finished training episodes
  long steps = 0;                        // env steps, all envs together
  long episodes = 0;                     // finished training episodes, all envs together

  // One env whose rng is Rng(env_seed); reset once here.
  EnvLoop(Scenario sc, std::uint64_t env_seed);
  // n_envs envs, env e seeded Rng::derive_seed(seed, 100 + e); each reset once here.
  EnvLoop(Scenario sc, int n_envs, std::uint64_t seed);
  EnvLoop(const EnvLoop&) = delete;
  EnvLoop& operator=(const EnvLoop&) = delete;

  int n_envs() const { return static_cast<int>(envs.size()); }
  Env& env(int e = 0) { return *envs[static_cast<std::size_t>(e)]; }
  // The context the trainer would give a learner on these envs (dims, n_envs, dt, budget).
  LearnerContext context(long total_steps = 0) const;

  // Starts a new episode on env e and writes its first observation into column e of obs.
  void reset(int e = 0);
  // One lockstep step (see above); returns what update() returned.
  bool step(Learner& learner, Rng& rng);
  // `n` lockstep steps.
  void train(Learner& learner, Rng& rng, long n);
  // Steps until `n` more training episodes have finished (all envs together).
  void run_episodes(Learner& learner, Rng& rng, long n);
  // One greedy step of env 0 (act_greedy on obs column 0, no observe/update); updates obs
  // and raw_obs but not the training counters. For greedy episodes on an evaluation loop.
  StepResult greedy_step(Learner& learner);
  // Continues exactly where `other` (same scenario and n_envs) stands: env states, env rngs,
  // observations and counters, so both loops produce the same transitions from here on.
  void copy_state_from(const EnvLoop& other);

 private:
  StepResult step_env(int e, const Eigen::MatrixXf& a, double* out_obs);
  std::vector<double> o_, u_;  // scratch: one env's observation and action
  std::vector<int> done_;      // scratch: the envs whose episode ended this step
};

// ---- Greedy evaluation ----------------------------------------------------------------------

// Mean return of `episodes` greedy episodes on `env`, each from env.reset(rng): the
// trainer's own run_greedy_episodes (core/learn/trainer.hpp), as an evaluation runs them.
double mean_greedy_return(Learner& learner, Env& env, Rng& rng, int episodes);
// The same on a fresh env of `sc` with Rng(seed) (no reset before the first episode's).
double mean_greedy_return(Learner& learner, const Scenario& sc, int episodes, std::uint64_t seed);
// The same on env 0 of `loop`, continuing its env rng (its constructor has reset once).
double mean_greedy_return(Learner& learner, EnvLoop& loop, int episodes);

// A training run with periodic greedy evaluations: `steps` training steps of one learner
// on one env, evaluated after every `eval_every` steps (and at the end) on `eval_episodes`
// fresh episodes. Learner weights from Rng(seed), the training env from
// Rng::derive_seed(seed, 1), the training rng Rng::derive_seed(seed, 2), the evaluation at
// step t from a fresh loop seeded Rng::derive_seed(seed, 1000 + t) (t = steps before it).
struct EvalSchedule {
  long steps = 0;
  long eval_every = 0;
  int eval_episodes = 0;
  double threshold = 0.0;  // first_step_reaching: first evaluation with mean >= threshold
};
struct LearningRun {
  double final_return = 0.0;
  double best_return = -std::numeric_limits<double>::infinity();
  long first_step_reaching = -1;  // -1: never reached the threshold
  double seconds = 0.0;           // training time only
};
LearningRun train_with_evaluations(const Scenario& sc, const std::string& type,
                                   const Values& values, const LearnerContext& ctx,
                                   std::uint64_t seed, const EvalSchedule& schedule);

// ---- Checkpoints ----------------------------------------------------------------------------

// The first difference between two checkpoints: "tensor count", "<name> missing", or the
// name of a tensor whose dtype, shape or bytes differ; "" when they are equal. Used as
// CHECK(store_difference(a, b) == "") so a failure names the tensor.
std::string store_difference(const TensorStore& a, const TensorStore& b);
// One CHECK per tensor of `a`: `b` holds it with the same bytes (the tensor name is INFO).
void check_same_bytes(const TensorStore& a, const TensorStore& b);

// Feeds `fresh` exactly what `trained` sees while `loop` trains `trained` for `n` steps:
// `fresh` acts on the same observations with its own rng (a copy of trained's at the
// checkpoint), observes the same transitions and updates. With require_same_actions every
// step REQUIREs that both chose the same actions (a resumed learner must, bit for bit).
void train_in_lockstep(EnvLoop& loop, Learner& trained, Rng& trained_rng, Learner& fresh,
                       Rng& fresh_rng, long n, bool require_same_actions);

// The bit-exact resume check: trains `a` for `before` steps on `loop` (stopping mid-episode
// and past any buffer wrap is the caller's choice of `before`), saves it, loads the
// checkpoint into `b` (built with other weights, so load must overwrite everything), runs
// both `after` more steps in lockstep (REQUIRE: same actions every step), then CHECKs that
// their checkpoints are identical. Returns the mid-run checkpoint for further checks.
TensorStore check_lockstep_resume(EnvLoop& loop, Learner& a, Rng& rng_a, Learner& b, long before,
                                  long after);

}  // namespace rlx::test
