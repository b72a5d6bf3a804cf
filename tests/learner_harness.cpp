#include "tests/learner_harness.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <stdexcept>

#include "core/learn/trainer.hpp"
#include "scenarios/build_env.hpp"

namespace rlx::test {

// ---- Scenarios and learners -----------------------------------------------------------------

std::string scenario_path(const std::string& relative) {
  return std::string(RLX_SOURCE_DIR) + "/scenarios/" + relative;
}

const Scenario& shipped_scenario(const std::string& relative) {
  static std::map<std::string, Scenario> cache;
  auto it = cache.find(relative);
  if (it == cache.end()) it = cache.emplace(relative, load_scenario(scenario_path(relative))).first;
  return it->second;
}

std::unique_ptr<Learner> build_learner(const LearnerConfig& cfg, const LearnerContext& ctx,
                                       Rng& rng) {
  validate_learner_config(cfg);
  return find_learner(cfg.type).make(cfg, ctx, rng);
}

std::unique_ptr<Learner> build_learner(const std::string& type, Values values,
                                       const LearnerContext& ctx, Rng& rng) {
  return build_learner(LearnerConfig{type, std::move(values)}, ctx, rng);
}

std::unique_ptr<Learner> build_learner(const std::string& type, Values values,
                                       const LearnerContext& ctx, std::uint64_t seed) {
  Rng rng(seed);
  return build_learner(type, std::move(values), ctx, rng);
}

// ---- The env loop ---------------------------------------------------------------------------

namespace {
void to_column(const std::vector<double>& from, Eigen::MatrixXf& to, int col) {
  for (std::size_t i = 0; i < from.size(); ++i)
    to(static_cast<Eigen::Index>(i), col) = static_cast<float>(from[i]);
}
}  // namespace

EnvLoop::EnvLoop(Scenario sc, std::uint64_t env_seed) : scenario(std::move(sc)) {
  envs.push_back(make_env(scenario));
  env_rngs.emplace_back(env_seed);
  discrete = envs[0]->n_discrete_actions() > 0;
  const int od = envs[0]->obs_dim(), ad = discrete ? 1 : envs[0]->act_dim();
  obs = next_obs = Eigen::MatrixXf::Zero(od, 1);
  actions = Eigen::MatrixXf::Zero(ad, 1);
  rewards = Eigen::VectorXf::Zero(1);
  terminated.assign(1, 0);
  truncated.assign(1, 0);
  raw_obs.assign(static_cast<std::size_t>(od), 0.0);
  episode_returns.assign(1, 0.0);
  reset(0);
}

EnvLoop::EnvLoop(Scenario sc, int n_envs, std::uint64_t seed) : scenario(std::move(sc)) {
  for (int e = 0; e < n_envs; ++e) {
    envs.push_back(make_env(scenario));
    env_rngs.emplace_back(Rng::derive_seed(seed, 100 + static_cast<std::uint64_t>(e)));
  }
  discrete = envs[0]->n_discrete_actions() > 0;
  const int od = envs[0]->obs_dim(), ad = discrete ? 1 : envs[0]->act_dim();
  obs = next_obs = Eigen::MatrixXf::Zero(od, n_envs);
  actions = Eigen::MatrixXf::Zero(ad, n_envs);
  rewards = Eigen::VectorXf::Zero(n_envs);
  terminated.assign(static_cast<std::size_t>(n_envs), 0);
  truncated.assign(static_cast<std::size_t>(n_envs), 0);
  raw_obs.assign(static_cast<std::size_t>(od), 0.0);
  episode_returns.assign(static_cast<std::size_t>(n_envs), 0.0);
  for (int e = 0; e < n_envs; ++e) reset(e);
}

LearnerContext scenario_context(const Scenario& sc, long total_steps) {
  return EnvLoop(sc, 0).context(total_steps);
}

LearnerContext EnvLoop::context(long total_steps) const {
  LearnerContext c;
  c.obs_dim = envs[0]->obs_dim();
  c.act_dim = discrete ? 1 : envs[0]->act_dim();
  c.n_actions = envs[0]->n_discrete_actions();
  c.n_envs = n_envs();
  c.total_steps = total_steps;
  c.dt = static_cast<float>(envs[0]->dt());
  return c;
}

void EnvLoop::reset(int e) {
  o_.resize(raw_obs.size());
  envs[static_cast<std::size_t>(e)]->reset(env_rngs[static_cast<std::size_t>(e)], o_.data());
  to_column(o_, obs, e);
  if (e == 0) raw_obs = o_;
}

StepResult EnvLoop::step_env(int e, const Eigen::MatrixXf& a, double* out_obs) {
  const auto se = static_cast<std::size_t>(e);
  if (discrete) return envs[se]->step_discrete(static_cast<int>(a(0, e)), env_rngs[se], out_obs);
  u_.resize(static_cast<std::size_t>(a.rows()));
  for (Eigen::Index j = 0; j < a.rows(); ++j) u_[static_cast<std::size_t>(j)] = a(j, e);
  return envs[se]->step(u_.data(), env_rngs[se], out_obs);
}

bool EnvLoop::step(Learner& learner, Rng& rng) {
  learner.act(obs, rng, actions);
  o_.resize(raw_obs.size());
  done_.clear();
  for (int e = 0; e < n_envs(); ++e) {
    const auto se = static_cast<std::size_t>(e);
    const StepResult r = step_env(e, actions, o_.data());
    to_column(o_, next_obs, e);
    if (e == 0) raw_obs = o_;
    rewards(e) = static_cast<float>(r.reward);
    terminated[se] = r.terminated;
    truncated[se] = r.truncated;
    episode_returns[se] += r.reward;
    if (r.done()) done_.push_back(e);
  }
  learner.observe({&obs, &actions, &rewards, &next_obs, &terminated, &truncated});
  LearnerMetrics m;
  const bool updated = learner.update(rng, m);
  obs = next_obs;
  for (int e : done_) {
    const auto se = static_cast<std::size_t>(e);
    finished_returns.push_back(episode_returns[se]);
    episode_returns[se] = 0.0;
    ++episodes;
    reset(e);
  }
  steps += n_envs();
  return updated;
}

void EnvLoop::train(Learner& learner, Rng& rng, long n) {
  for (long t = 0; t < n; ++t) step(learner, rng);
}

void EnvLoop::run_episodes(Learner& learner, Rng& rng, long n) {
  const long target = episodes + n;
  while (episodes < target) step(learner, rng);
}

StepResult EnvLoop::greedy_step(Learner& learner) {
  if (n_envs() != 1) throw std::logic_error("EnvLoop::greedy_step: a one-env loop only");
  learner.act_greedy(obs, actions);
  const StepResult r = step_env(0, actions, raw_obs.data());
  to_column(raw_obs, obs, 0);
  return r;
}

void EnvLoop::copy_state_from(const EnvLoop& other) {
  if (other.n_envs() != n_envs()) throw std::logic_error("EnvLoop::copy_state_from: n_envs");
  for (std::size_t e = 0; e < envs.size(); ++e) {
    envs[e]->load_state(other.envs[e]->save_state());
    env_rngs[e] = other.env_rngs[e];
  }
  obs = other.obs;
  raw_obs = other.raw_obs;
  episode_returns = other.episode_returns;
  steps = other.steps;
  episodes = other.episodes;
}

// ---- Greedy evaluation ----------------------------------------------------------------------

double mean_greedy_return(Learner& learner, Env& env, Rng& rng, int episodes) {
  double total = 0.0;
  for (const GreedyEpisode& ep : run_greedy_episodes(env, learner, episodes, rng)) total += ep.ret;
  return total / episodes;
}

double mean_greedy_return(Learner& learner, const Scenario& sc, int episodes, std::uint64_t seed) {
  auto env = make_env(sc);
  Rng rng(seed);
  return mean_greedy_return(learner, *env, rng, episodes);
}

double mean_greedy_return(Learner& learner, EnvLoop& loop, int episodes) {
  return mean_greedy_return(learner, loop.env(0), loop.env_rngs[0], episodes);
}

LearningRun train_with_evaluations(const Scenario& sc, const std::string& type,
                                   const Values& values, const LearnerContext& ctx,
                                   std::uint64_t seed, const EvalSchedule& s) {
  auto learner = build_learner(type, values, ctx, seed);
  EnvLoop loop(sc, Rng::derive_seed(seed, 1));
  Rng rng(Rng::derive_seed(seed, 2));
  LearningRun r;
  for (long t = 0; t < s.steps; t += s.eval_every) {
    r.seconds +=
        seconds_of([&] { loop.train(*learner, rng, std::min(s.eval_every, s.steps - t)); });
    EnvLoop eval(sc, Rng::derive_seed(seed, 1000 + static_cast<std::uint64_t>(t)));
    const double ret = mean_greedy_return(*learner, eval, s.eval_episodes);
    r.final_return = ret;
    r.best_return = std::max(r.best_return, ret);
    if (ret >= s.threshold && r.first_step_reaching < 0) r.first_step_reaching = t + s.eval_every;
  }
  return r;
}

// ---- Checkpoints ----------------------------------------------------------------------------

std::string store_difference(const TensorStore& a, const TensorStore& b) {
  if (a.tensors().size() != b.tensors().size()) return "tensor count";
  for (const auto& [name, t] : a.tensors()) {
    if (!b.has(name)) return name + " missing";
    const Tensor& u = b.at(name);
    if (t.dtype != u.dtype || t.shape != u.shape || t.bytes != u.bytes) return name;
  }
  return "";
}

void check_same_bytes(const TensorStore& a, const TensorStore& b) {
  for (const auto& [name, t] : a.tensors()) {
    INFO(name);
    CHECK(t.bytes == b.at(name).bytes);
  }
}

void train_in_lockstep(EnvLoop& loop, Learner& trained, Rng& trained_rng, Learner& fresh,
                       Rng& fresh_rng, long n, bool require_same_actions) {
  Eigen::MatrixXf fresh_actions;
  for (long t = 0; t < n; ++t) {
    const Eigen::MatrixXf obs_before = loop.obs;
    fresh.act(obs_before, fresh_rng, fresh_actions);
    loop.step(trained, trained_rng);  // acts, steps, observes and updates `trained`
    if (require_same_actions) REQUIRE(fresh_actions == loop.actions);
    // Copies: the loop's buffers are overwritten on its next step.
    const Eigen::MatrixXf next = loop.next_obs;
    const Eigen::VectorXf rewards = loop.rewards;
    const std::vector<std::uint8_t> term = loop.terminated, trunc = loop.truncated;
    fresh.observe({&obs_before, &fresh_actions, &rewards, &next, &term, &trunc});
    LearnerMetrics m;
    fresh.update(fresh_rng, m);
  }
}

TensorStore check_lockstep_resume(EnvLoop& loop, Learner& a, Rng& rng_a, Learner& b, long before,
                                  long after) {
  loop.train(a, rng_a, before);
  TensorStore checkpoint;
  a.save(checkpoint);
  b.load(checkpoint);
  Rng rng_b = rng_a;
  train_in_lockstep(loop, a, rng_a, b, rng_b, after, true);
  TensorStore sa, sb;
  a.save(sa);
  b.save(sb);
  CHECK(store_difference(sa, sb) == "");
  return checkpoint;
}

}  // namespace rlx::test
