#include "core/learn/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace rlx {
namespace {

double now_seconds() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

constexpr std::uint64_t kLearnerStream = 0;
constexpr std::uint64_t kEnvStream = 100;
constexpr std::uint64_t kEvalStream = 1000000;

void check_finite_actions(const Eigen::MatrixXf& a) {
  if (!a.allFinite())
    throw std::runtime_error("the learner produced a non-finite action (diverged)");
}

}  // namespace

std::vector<GreedyEpisode> run_greedy_episodes(Env& env, Learner& learner, int episodes, Rng& rng,
                                               MetricRecorder* recorder) {
  std::vector<GreedyEpisode> out;
  std::vector<double> obs(static_cast<std::size_t>(env.obs_dim()));
  std::vector<double> act(static_cast<std::size_t>(env.act_dim()));
  const bool discrete = env.n_discrete_actions() > 0;
  Eigen::MatrixXf o(env.obs_dim(), 1), a(discrete ? 1 : env.act_dim(), 1);
  for (int e = 0; e < episodes; ++e) {
    env.reset(rng, obs.data());
    learner.begin_greedy_episode();
    if (recorder) recorder->on_reset();
    GreedyEpisode ep;
    ep.steps_to_goal = -1;
    for (;;) {
      for (int i = 0; i < env.obs_dim(); ++i)
        o(i, 0) = static_cast<float>(obs[static_cast<std::size_t>(i)]);
      learner.act_greedy(o, a);
      check_finite_actions(a);
      StepResult r;
      if (discrete) {
        r = env.step_discrete(static_cast<int>(a(0, 0)), rng, obs.data());
      } else {
        for (int i = 0; i < env.act_dim(); ++i) act[static_cast<std::size_t>(i)] = a(i, 0);
        r = env.step(act.data(), rng, obs.data());
      }
      if (recorder) recorder->on_step();
      ep.ret += r.reward;
      if (ep.steps_to_goal < 0 && env.has_success() && env.success())
        ep.steps_to_goal = env.steps();
      if (r.done()) break;
    }
    ep.length = env.steps();
    ep.success = env.success();
    ep.final_error = env.has_error() ? env.error() : 0.0;
    ep.reached_goal = ep.steps_to_goal >= 0;
    if (!ep.reached_goal) ep.steps_to_goal = env.config().max_steps;
    if (recorder) ep.control = recorder->metrics();
    out.push_back(ep);
  }
  return out;
}

EvalRecord evaluate_greedy(Env& env, Learner& learner, int episodes, Rng& rng) {
  EvalRecord rec;
  double sum = 0, sum_sq = 0, len = 0;
  int successes = 0;
  for (const GreedyEpisode& ep : run_greedy_episodes(env, learner, episodes, rng)) {
    sum += ep.ret;
    sum_sq += ep.ret * ep.ret;
    len += static_cast<double>(ep.length);
    successes += ep.success ? 1 : 0;
  }
  rec.mean_return = sum / episodes;
  rec.std_return = std::sqrt(std::max(0.0, sum_sq / episodes - rec.mean_return * rec.mean_return));
  rec.mean_length = len / episodes;
  rec.success_rate = env.has_success() ? static_cast<double>(successes) / episodes : -1.0;
  return rec;
}

long Trainer::count_clipped(const Env& env, const double* action) {
  long clipped = 0;
  const auto& inputs = env.plant().info().inputs;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const bool normalized = env.config().normalize_actions && std::isfinite(inputs[k].lo) &&
                            std::isfinite(inputs[k].hi);
    const double lo = normalized ? -1.0 : inputs[k].lo, hi = normalized ? 1.0 : inputs[k].hi;
    if (action[k] < lo || action[k] > hi) ++clipped;
  }
  return clipped;
}

Trainer::Trainer(std::vector<std::unique_ptr<Env>> envs, std::unique_ptr<Env> eval_env,
                 Learner& learner, const TrainConfig& cfg, std::uint64_t seed)
    : envs_(std::move(envs)),
      eval_env_(std::move(eval_env)),
      learner_(learner),
      cfg_(cfg),
      seed_(seed),
      learner_rng_(Rng::derive_seed(seed, kLearnerStream)) {
  const int n = static_cast<int>(envs_.size());
  if (n < 1) throw std::invalid_argument("the trainer needs at least one env");
  const int od = envs_[0]->obs_dim();
  const int ad = envs_[0]->n_discrete_actions() > 0 ? 1 : envs_[0]->act_dim();
  obs_.resize(od, n);
  next_obs_.resize(od, n);
  actions_.resize(ad, n);
  rewards_.resize(n);
  terminated_.assign(static_cast<std::size_t>(n), 0);
  truncated_.assign(static_cast<std::size_t>(n), 0);
  env_obs_.assign(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(od)));
  env_act_.assign(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(ad)));
  clipped_.assign(static_cast<std::size_t>(n), 0);
  ep_return_.assign(static_cast<std::size_t>(n), 0.0);
  ep_length_.assign(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    env_rngs_.emplace_back(Rng::derive_seed(seed, kEnvStream + static_cast<std::uint64_t>(i)));
    std::vector<double>& first = env_obs_[static_cast<std::size_t>(i)];
    envs_[static_cast<std::size_t>(i)]->reset(env_rngs_.back(), first.data());
    for (int k = 0; k < od; ++k)
      obs_(k, i) = static_cast<float>(first[static_cast<std::size_t>(k)]);
  }
  start_time_ = now_seconds();
}

void Trainer::restore_wall(const std::vector<double>& episode_wall_s, double elapsed_s) {
  for (std::size_t i = 0; i < episodes_.size() && i < episode_wall_s.size(); ++i)
    episodes_[i].wall_s = episode_wall_s[i];
  wall_offset_ = elapsed_s;
  // A trial stops at the evaluation that meets the rule, so its elapsed time is that moment.
  if (threshold_reached()) threshold_wall_s_ = elapsed_s;
  start_time_ = now_seconds();
}

double Trainer::wall_seconds() const { return wall_offset_ + now_seconds() - start_time_; }

long Trainer::next_boundary() const {
  long b = cfg_.steps;
  if (cfg_.checkpoint_every > 0)
    b = std::min(b, (step_ / cfg_.checkpoint_every + 1) * cfg_.checkpoint_every);
  return b;
}

bool Trainer::at_checkpoint() const {
  return cfg_.checkpoint_every > 0 && step_ > 0 && step_ % cfg_.checkpoint_every == 0;
}

void Trainer::evaluate_now() {
  const double t0 = now_seconds();
  Rng rng(Rng::derive_seed(seed_, kEvalStream + static_cast<std::uint64_t>(evals_done_)));
  EvalRecord rec = evaluate_greedy(*eval_env_, learner_, cfg_.eval.episodes, rng);
  rec.steps = step_;
  // train.keep_best: strictly better than every earlier evaluation (the first always is).
  at_new_best_ = cfg_.keep_best;
  for (const EvalRecord& e : evals_) at_new_best_ = at_new_best_ && rec.mean_return > e.mean_return;
  evals_.push_back(rec);
  ++evals_done_;
  timings_.eval_s += now_seconds() - t0;
  if (!threshold_reached() && meets_stop_rule(rec)) {
    threshold_step_ = step_;
    threshold_wall_s_ = wall_seconds();
  }
}

bool Trainer::meets_stop_rule(const EvalRecord& e) const {
  const StopRule& rule = cfg_.stop_when;
  if (!rule.active()) return false;
  if (rule.metric == "train_mean_return") {
    // The training episodes that had ended by the evaluation's step, the last `window`.
    std::size_t end = 0;
    while (end < episodes_.size() && episodes_[end].steps <= e.steps) ++end;
    if (end == 0) return false;
    const std::size_t n = std::min<std::size_t>(end, static_cast<std::size_t>(rule.window));
    double sum = 0;
    for (std::size_t i = end - n; i < end; ++i) sum += episodes_[i].ret;
    return sum / static_cast<double>(n) >= rule.at_least;
  }
  const double v = rule.metric == "success_rate" ? e.success_rate : e.mean_return;
  return v >= rule.at_least;
}

// One env's lockstep step. It writes only env i's slots (its buffers, column i of next_obs_,
// entry i of the rewards and flags), so envs may step on several threads at once.
void Trainer::step_env(int i) {
  const auto si = static_cast<std::size_t>(i);
  Env& env = *envs_[si];
  std::vector<double>& obs = env_obs_[si];
  StepResult r;
  clipped_[si] = 0;
  if (env.n_discrete_actions() > 0) {
    r = env.step_discrete(static_cast<int>(actions_(0, i)), env_rngs_[si], obs.data());
  } else {
    std::vector<double>& act = env_act_[si];
    for (std::size_t k = 0; k < act.size(); ++k) act[k] = actions_(static_cast<Eigen::Index>(k), i);
    clipped_[si] = count_clipped(env, act.data());
    r = env.step(act.data(), env_rngs_[si], obs.data());
  }
  for (std::size_t k = 0; k < obs.size(); ++k)
    next_obs_(static_cast<Eigen::Index>(k), i) = static_cast<float>(obs[k]);
  rewards_(i) = static_cast<float>(r.reward);
  terminated_[si] = r.terminated;
  truncated_[si] = r.truncated;
  ep_return_[si] += r.reward;
  ++ep_length_[si];
}

void Trainer::set_env_threads(int threads) {
  const int t = std::min(threads, static_cast<int>(envs_.size()));
  pool_ = t > 1 ? std::make_unique<WorkerPool>(t) : nullptr;
}

void Trainer::set_updates_every(int every) {
  if (every < 1) throw std::invalid_argument("updates_every must be at least 1");
  updates_every_ = every;
}

void Trainer::run_for(long max_steps, double max_wall_s) {
  const double started = now_seconds();
  const int n = static_cast<int>(envs_.size());
  const int od = static_cast<int>(obs_.rows());
  // Lockstep steps advance the counter by n; boundaries are crossed, not hit exactly, when
  // n does not divide them.
  const long stop = std::min(step_ + std::max(1L, max_steps), next_boundary());
  TransitionBatch batch{&obs_, &actions_, &rewards_, &next_obs_, &terminated_, &truncated_};
  at_new_best_ = false;
  while (step_ < stop && !finished()) {
    const double t0 = now_seconds();
    learner_.act(obs_, learner_rng_, actions_);
    check_finite_actions(actions_);
    const double t1 = now_seconds();
    if (pool_) {
      pool_->run(n, [this](int i) { step_env(i); });
    } else {
      for (int i = 0; i < n; ++i) step_env(i);
    }
    for (const long c : clipped_) timings_.clipped_actions += c;
    const long before = step_;
    step_ += n;
    const double t2 = now_seconds();
    learner_.observe(batch);
    LearnerMetrics m;
    if (learner_.update(learner_rng_, m)) {
      ++updates_done_;
      if ((updates_done_ - 1) % updates_every_ == 0) update_log_.add(step_, updates_done_, m);
      last_metrics_ = std::move(m);
    }
    const double t3 = now_seconds();
    timings_.act_s += t1 - t0;
    timings_.env_s += t2 - t1;
    timings_.update_s += t3 - t2;
    // Episodes that ended: record, reset, and continue from the first observation.
    for (int i = 0; i < n; ++i) {
      const auto si = static_cast<std::size_t>(i);
      if (terminated_[si] || truncated_[si]) {
        EpisodeRecord rec;
        rec.episode = static_cast<long>(episodes_.size()) + 1;
        rec.steps = step_;
        rec.ret = ep_return_[si];
        rec.length = ep_length_[si];
        rec.wall_s = wall_seconds();
        rec.success = envs_[si]->success();
        episodes_.push_back(rec);
        ep_return_[si] = 0;
        ep_length_[si] = 0;
        envs_[si]->reset(env_rngs_[si], env_obs_[si].data());
        for (int k = 0; k < od; ++k)
          obs_(k, i) = static_cast<float>(env_obs_[si][static_cast<std::size_t>(k)]);
      } else {
        obs_.col(i) = next_obs_.col(i);
      }
    }
    if (cfg_.eval.every > 0 && step_ / cfg_.eval.every > before / cfg_.eval.every) {
      evaluate_now();
      if (at_new_best_) return;  // the caller saves this agent before it learns on
    }
    if (t3 - started >= max_wall_s) break;  // t3: no extra clock read per step
  }
  // The final evaluation, unless the schedule just made one.
  if (finished() && (evals_.empty() || evals_.back().steps != step_)) evaluate_now();
}

void Trainer::save(TensorStore& out) const {
  out.put_int("trainer.step", step_);
  out.put_int("trainer.evals_done", evals_done_);
  out.put_int("trainer.updates_done", updates_done_);
  update_log_.save(out, "trainer.updates");
  auto put_rng = [&](const std::string& name, const Rng& rng) {
    const Rng::State st = rng.state();
    std::int64_t w[5];
    for (int i = 0; i < 4; ++i)
      w[i] = static_cast<std::int64_t>(st.words[static_cast<std::size_t>(i)]);
    w[4] = st.has_spare;
    out.put_i64(name + ".words", w, {5});
    out.put_scalar(name + ".spare", st.spare);
  };
  put_rng("trainer.rng.learner", learner_rng_);
  for (std::size_t i = 0; i < envs_.size(); ++i) {
    put_rng("trainer.rng.env" + std::to_string(i), env_rngs_[i]);
    out.put_vector("trainer.env" + std::to_string(i) + ".state", envs_[i]->save_state());
  }
  out.put_f32("trainer.obs", obs_.data(), {obs_.cols(), obs_.rows()});
  out.put_vector("trainer.ep_return", ep_return_);
  std::vector<std::int64_t> len(ep_length_.begin(), ep_length_.end());
  out.put_i64("trainer.ep_length", len.data(), {static_cast<std::int64_t>(len.size())});
  std::vector<double> ep;
  for (const auto& e : episodes_)
    ep.insert(ep.end(), {static_cast<double>(e.episode), static_cast<double>(e.steps), e.ret,
                         static_cast<double>(e.length), e.success ? 1.0 : 0.0});
  out.put_f64("trainer.episodes", ep.data(), {static_cast<std::int64_t>(episodes_.size()), 5});
  std::vector<double> ev;
  for (const auto& e : evals_)
    ev.insert(ev.end(), {static_cast<double>(e.steps), e.mean_return, e.std_return, e.success_rate,
                         e.mean_length});
  out.put_f64("trainer.evals", ev.data(), {static_cast<std::int64_t>(evals_.size()), 5});
}

void Trainer::load(const TensorStore& in) {
  step_ = in.get_int("trainer.step");
  evals_done_ = in.get_int("trainer.evals_done");
  // Checkpoints written before the update log existed have neither: no recorded update.
  updates_done_ = in.has("trainer.updates_done") ? in.get_int("trainer.updates_done") : 0;
  update_log_.load(in, "trainer.updates");
  // Counts read from the file are checked before anything is sized or indexed by them.
  if (step_ < 0 || evals_done_ < 0 || updates_done_ < 0)
    throw std::runtime_error("trainer.step " + std::to_string(step_) + ", trainer.evals_done " +
                             std::to_string(evals_done_) + " or trainer.updates_done " +
                             std::to_string(updates_done_) + " is negative");
  auto get_rng = [&](const std::string& name, Rng& rng) {
    std::int64_t w[5];
    in.get_i64(name + ".words", w, 5);
    Rng::State st;
    for (int i = 0; i < 4; ++i)
      st.words[static_cast<std::size_t>(i)] = static_cast<std::uint64_t>(w[i]);
    st.has_spare = w[4] != 0;
    st.spare = in.get_scalar(name + ".spare");
    rng.set_state(st);
  };
  get_rng("trainer.rng.learner", learner_rng_);
  for (std::size_t i = 0; i < envs_.size(); ++i) {
    get_rng("trainer.rng.env" + std::to_string(i), env_rngs_[i]);
    envs_[i]->load_state(in.get_vector_f64("trainer.env" + std::to_string(i) + ".state"));
  }
  in.get_f32("trainer.obs", obs_.data(), static_cast<std::size_t>(obs_.size()));
  in.get_f64("trainer.ep_return", ep_return_.data(), ep_return_.size());
  std::vector<std::int64_t> len(ep_length_.size());
  in.get_i64("trainer.ep_length", len.data(), len.size());
  for (std::size_t i = 0; i < len.size(); ++i) ep_length_[i] = static_cast<long>(len[i]);
  // Rows of (episode, steps, return, length, success); checkpoints written before the
  // success column existed have 4 columns and read back as unsuccessful episodes.
  const auto& et = in.at("trainer.episodes");
  if (et.shape.empty() || in.at("trainer.evals").shape.empty())
    throw std::runtime_error("trainer.episodes and trainer.evals must be tables (rows x columns)");
  const std::size_t cols = et.shape.size() > 1 ? static_cast<std::size_t>(et.shape[1]) : 4;
  if (cols != 4 && cols != 5)
    throw std::runtime_error("trainer.episodes has " + std::to_string(cols) +
                             " columns; expected 5");
  std::vector<double> ep(static_cast<std::size_t>(et.shape.at(0)) * cols);
  in.get_f64("trainer.episodes", ep.data(), ep.size());
  episodes_.clear();
  for (std::size_t k = 0; k + cols - 1 < ep.size(); k += cols)
    episodes_.push_back({static_cast<long>(ep[k]), static_cast<long>(ep[k + 1]), ep[k + 2],
                         static_cast<long>(ep[k + 3]), 0.0, cols == 5 && ep[k + 4] != 0.0});
  const auto& vt = in.at("trainer.evals");
  std::vector<double> ev(static_cast<std::size_t>(vt.shape.at(0)) * 5);
  in.get_f64("trainer.evals", ev.data(), ev.size());
  evals_.clear();
  for (std::size_t k = 0; k + 4 < ev.size(); k += 5)
    evals_.push_back({static_cast<long>(ev[k]), ev[k + 1], ev[k + 2], ev[k + 3], ev[k + 4]});
  // train.stop_when is a function of the evaluations: the first that met it, if any.
  threshold_step_ = -1;
  for (const auto& e : evals_)
    if (meets_stop_rule(e)) {
      threshold_step_ = e.steps;
      break;
    }
}

}  // namespace rlx
