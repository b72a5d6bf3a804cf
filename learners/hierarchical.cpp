// Morimoto and Doya's hierarchical learner, one file top to bottom (brief robot_leg_000.md
// sections 4-6; what each choice rests on is in hierarchical_schema(), hierarchical_options.cpp).
//
// Upper level (a discrete sub-goal planner). The state z is a cell of a lattice over
// (pitch, joint angles): the pitch in bins of width Delta (the search step) over [-pi, pi),
// each joint at its nearest lattice point goal + k Delta within [low, high]. An action is a
// displacement in {-Delta, 0, +Delta}^J other than 0 (8 for the two-joint robot); the sub-goal
// is the cell's joint lattice point plus it, and an action whose sub-goal leaves the range is
// not offered (learners/subgoal_lattice.hpp). Watkins's Q(lambda) with replacing traces, per upper
// step k:
//   delta_k = R_k + gamma_u max_a' Q(z_{k+1}, a') - Q(z_k, a_k)   (no bootstrap at a terminal)
//   e(z_k, .) = 0, e(z_k, a_k) = 1;  Q += alpha delta_k e;  e *= gamma_u lambda_u
// and e = 0 after an exploratory choice. R_k sums the env's rewards during the step, plus the
// supplementary reward at a reached sub-goal: subgoal_reward * Y / L ("height", the lecture's
// form) or subgoal_reward * (Y - Y_best) / L when the sub-goal raises the trial's best height
// ("progress", ours: it telescopes to below subgoal_reward, so moving back and forth between
// two postures cannot farm it). An upper step ends when the sub-goal is reached (every joint
// within Delta / 4 and every velocity below settle_rate), after subgoal_time, or with the
// episode. Once the head rises above goal_height * L the hold module takes over towards the
// goal posture and the upper step stays open until the episode ends (the success reward, or
// the failure the env rewards) or the head drops below hold_exit * L.
//
// Lower level (Doya 2000, brief section 5). One module per upper action and one hold module,
// each V(x) = w . b(x) and A(x) = W b(x) on its own NGnet (learners/ngnet_module.hpp) over
// x = (pitch, velocities, sub-goal - joints), with the joints too for module_input: full. As in
// learners/td_rbf.cpp, Doya's backward-Euler TD error times dt is
//   delta = r dt + gamma V(x') - V(x),  gamma = 1 - dt / tau,
// with the critic trace e <- gamma lambda e + b(x) (gamma lambda = 1 - dt / kappa),
// w += critic_lr delta e, and the actor W += actor_lr delta (sigma n) b(x)^T along the applied
// perturbation. u = s(A(x) + sigma n), s(z) = (2 / pi) atan(pi z / 2), n Doya's low-pass
// filtered noise (time constant noise_tau). The reward rate is -shaping |q_sub - q|^2; a
// module's episode ends at its sub-goal (+reach_reward), at the timeout (+timeout_reward), when
// holding fails (+fail_reward) or with the env's episode (the env's reward). A new unit is
// allocated at x when no unit is active above a_min there, with the module's current V(x) and
// A(x) as its weights so the functions stay put.
//
// hierarchy: false is the flat baseline: the hold module alone, towards the goal posture,
// from the first step.
#include "learners/hierarchical.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/config_error.hpp"
#include "learners/ngnet_module.hpp"
#include "learners/number_list.hpp"
#include "learners/subgoal_lattice.hpp"

namespace rlx {
namespace {

using hierarchical_detail::CachedFeatures;
using hierarchical_detail::Module;

constexpr double kPi = std::numbers::pi;

double atan_squash(double z) { return 2.0 / kPi * std::atan(kPi / 2.0 * z); }

double wrap_pi(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a - kPi;
}

// What the greedy policy tracks between calls, per observation column.
struct GreedyTrack {
  bool active = false, hold = false;
  int module = 0;
  long steps = 0;
  std::vector<double> goal;
};

class Hierarchical final : public Learner {
 public:
  Hierarchical(const HierarchicalConfig& cfg, const LearnerContext& ctx) : cfg_(cfg), ctx_(ctx) {
    if (ctx.n_actions > 0)
      throw ConfigError("env.actions", "hierarchical outputs joint torques; remove env.actions");
    if (ctx.n_envs != 1)
      throw ConfigError("train.n_envs", "hierarchical learns from one env (n_envs: 1)");
    if (!(ctx.dt > 0.0f))
      throw std::invalid_argument("hierarchical needs the control period (LearnerContext::dt)");
    dt_ = static_cast<double>(ctx.dt);
    joints_ = ctx.act_dim;
    check_layout();
    const auto nj = static_cast<std::size_t>(joints_);
    low_ = parse_number_list(cfg.joint_low, "learner.joint_low");
    high_ = parse_number_list(cfg.joint_high, "learner.joint_high");
    goal_posture_ = parse_number_list(cfg.goal_posture, "learner.goal_posture");
    const std::pair<const std::vector<double>*, const char*> lists[] = {
        {&low_, "joint_low"}, {&high_, "joint_high"}, {&goal_posture_, "goal_posture"}};
    for (const auto& entry : lists)
      if (entry.first->size() != nj)
        throw ConfigError(std::string("learner.") + entry.second,
                          fmt::format("needs {} entries (one per joint of learner.joint_obs)", nj));
    step_ = cfg.search_step * kPi / 180.0;
    try {
      lattice_ = SubgoalLattice(cfg.pitch_obs >= 0, step_, low_, high_, goal_posture_);
    } catch (const std::invalid_argument& e) {
      const bool goal = std::string(e.what()).find("outside") != std::string::npos;
      throw ConfigError(goal ? "learner.goal_posture" : "learner.search_step", e.what());
    }
    n_cells_ = lattice_.cells();
    n_moves_ = lattice_.moves();
    q_.assign(static_cast<std::size_t>(n_cells_) * static_cast<std::size_t>(n_moves_), 0.0);
    q_trace_.assign(q_.size(), 0.0);
    gamma_l_ = 1.0 - dt_ / cfg.tau;
    gl_l_ = std::max(0.0, 1.0 - dt_ / cfg.kappa);
    if (!(gamma_l_ > 0.0 && gamma_l_ < 1.0))
      throw ConfigError("learner.tau", "tau must exceed the control period dt");
    rho_ = cfg.noise_tau > 0.0 ? std::exp(-dt_ / cfg.noise_tau) : 0.0;
    timeout_steps_ = std::max(1L, std::lround(cfg.subgoal_time / dt_));
    // Module inputs: pitch, joints, velocities, sub-goal errors.
    std::vector<double> widths;
    if (cfg.pitch_obs >= 0) widths.push_back(cfg.angle_width);
    if (cfg.module_input == "full")
      for (std::size_t i = 0; i < nj; ++i) widths.push_back(cfg.angle_width);
    for (std::size_t i = 0; i < cfg.rate_obs.size(); ++i) widths.push_back(cfg.rate_width);
    for (std::size_t i = 0; i < nj; ++i) widths.push_back(cfg.angle_width);
    const int n_modules = cfg.hierarchy ? n_moves_ + 1 : 1;
    for (int m = 0; m < n_modules; ++m) modules_.emplace_back(widths, cfg.a_min, cfg.max_units);
    hold_module_ = n_modules - 1;
    x_.resize(widths.size());
    x_next_.resize(widths.size());
    goal_.assign(nj, 0.0);
    noise_.assign(nj, 0.0);
    eps_.assign(nj, 0.0);
    pre_.assign(nj, 0.0);
    obs_ = Eigen::VectorXf::Zero(ctx.obs_dim);
    next_obs_ = Eigen::VectorXf::Zero(ctx.obs_dim);
  }

  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override {
    actions.resize(joints_, obs.cols());
    for (Eigen::Index c = 0; c < obs.cols(); ++c) {
      const float* o = obs.col(c).data();
      if (!active_) decide(o, rng);
      module_input(o, goal_.data(), x_.data());
      Module& m = modules_[static_cast<std::size_t>(module_)];
      m.action_pre(features(module_, x_).b, joints_, pre_.data());
      const double innov = std::sqrt(1.0 - rho_ * rho_);
      for (int j = 0; j < joints_; ++j) {
        const auto k = static_cast<std::size_t>(j);
        // AR(1) = the exact discretisation of tau_n dn/dt = -n + N(t); stationary N(0, 1).
        const double xi = rng.normal();
        noise_[k] = fresh_noise_ ? xi : rho_ * noise_[k] + innov * xi;
        eps_[k] = cfg_.noise_sigma * noise_[k];
        actions(j, c) = static_cast<float>(atan_squash(pre_[k] + eps_[k]));
      }
      fresh_noise_ = false;
    }
  }

  void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override {
    actions.resize(joints_, obs.cols());
    if (greedy_.size() != static_cast<std::size_t>(obs.cols()))
      greedy_.assign(static_cast<std::size_t>(obs.cols()), GreedyTrack{});
    for (Eigen::Index c = 0; c < obs.cols(); ++c) {
      const float* o = obs.col(c).data();
      GreedyTrack& g = greedy_[static_cast<std::size_t>(c)];
      // The events update() detects on next_obs, detected here on the observation acted on.
      if (cfg_.hierarchy && g.active) {
        if (g.hold && height(o) < cfg_.hold_exit) g.active = g.hold = false;
        if (g.active && !g.hold &&
            (height(o) >= cfg_.goal_height || reached(o, g.goal.data()) ||
             g.steps >= timeout_steps_))
          g.active = false;
      }
      if (!g.active) {
        g.active = true;
        g.steps = 0;
        g.goal.assign(goal_posture_.begin(), goal_posture_.end());
        g.module = hold_module_;
        g.hold = !cfg_.hierarchy || height(o) >= cfg_.goal_height;
        if (!g.hold) {
          const long cell = cell_of(o);
          const int a = best_move(cell, nullptr);
          if (a >= 0) {
            subgoal_of(cell, a, g.goal.data());
            g.module = a;
          } else {
            g.hold = true;
          }
        }
      }
      ++g.steps;
      module_input(o, g.goal.data(), x_.data());
      const Module& m = modules_[static_cast<std::size_t>(g.module)];
      m.net.features(x_.data(), b_);
      m.action_pre(b_, joints_, pre_.data());
      for (int j = 0; j < joints_; ++j)
        actions(j, c) = static_cast<float>(atan_squash(pre_[static_cast<std::size_t>(j)]));
    }
  }

  void begin_greedy_episode() override { greedy_.clear(); }

  void observe(const TransitionBatch& b) override {
    obs_ = b.obs->col(0);
    next_obs_ = b.next_obs->col(0);
    reward_ = static_cast<double>((*b.rewards)(0));
    terminated_ = (*b.terminated)[0] != 0;
    truncated_ = (*b.truncated)[0] != 0;
    pending_ = true;
  }

  bool update(Rng& /*rng*/, LearnerMetrics& metrics) override {
    if (!pending_) return false;
    pending_ = false;
    const float* o = obs_.data();
    const float* o2 = next_obs_.data();
    const bool env_end = terminated_ || truncated_;
    const double h2 = height(o2);
    ++sub_steps_;
    // The events of this step (section comment at the top).
    bool reached_sub = false, enter_hold = false, hold_failed = false, timed_out = false;
    if (cfg_.hierarchy) {
      if (hold_) {
        hold_failed = h2 < cfg_.hold_exit;
      } else {
        enter_hold = h2 >= cfg_.goal_height;
        reached_sub = !enter_hold && reached(o2, goal_.data());
        timed_out = !enter_hold && !reached_sub && sub_steps_ >= timeout_steps_;
      }
    }
    // Lower level.
    Module& m = modules_[static_cast<std::size_t>(module_)];
    module_input(o, goal_.data(), x_.data());
    {
      const CachedFeatures& f = features(module_, x_);
      if (f.a_max < m.net.a_min() && !m.net.full()) m.add_unit(x_.data(), f.b, joints_);
    }
    b_ = features(module_, x_).b;  // after the allocation
    const double v = m.value(b_);
    double err2 = 0.0;
    for (int j = 0; j < joints_; ++j) {
      const double e = goal_[static_cast<std::size_t>(j)] - joint(o2, j);
      err2 += e * e;
    }
    double r = -cfg_.shaping * err2 * dt_ + reward_;
    if (reached_sub || enter_hold) r += cfg_.reach_reward;
    if (timed_out) r += cfg_.timeout_reward;
    if (hold_failed) r += cfg_.fail_reward;
    const bool lower_end = reached_sub || enter_hold || timed_out || hold_failed;
    double v_next = 0.0;
    if (!terminated_ && !lower_end) {
      module_input(o2, goal_.data(), x_next_.data());
      v_next = m.value(features(module_, x_next_).b);
    }
    const double delta = r + gamma_l_ * v_next - v;
    for (std::size_t k = 0; k < b_.size(); ++k) {
      m.trace[k] = gl_l_ * m.trace[k] + b_[k];
      m.w[k] += cfg_.critic_lr * delta * m.trace[k];
      for (int j = 0; j < joints_; ++j)
        m.actor[k * static_cast<std::size_t>(joints_) + static_cast<std::size_t>(j)] +=
            cfg_.actor_lr * delta * eps_[static_cast<std::size_t>(j)] * b_[k];
    }
    if (lower_end || env_end) std::fill(m.trace.begin(), m.trace.end(), 0.0);
    last_td_ = delta / dt_;
    last_value_ = v;
    // Upper level.
    if (cfg_.hierarchy) {
      upper_return_ += reward_;
      if (reached_sub || enter_hold) {
        ++subgoals_reached_;
        upper_return_ += supplementary_reward(h2);
      }
      if (enter_hold) {  // the upper step stays open; the hold module takes over
        hold_ = true;
        module_ = hold_module_;
        goal_.assign(goal_posture_.begin(), goal_posture_.end());
      }
      if (upper_open_ && (reached_sub || timed_out || hold_failed || env_end)) {
        double target = upper_return_;
        if (!terminated_) {
          const long cell2 = cell_of(o2);
          const int a2 = best_move(cell2, nullptr);
          if (a2 >= 0) target += cfg_.q_gamma * q_at(cell2, a2);
        }
        const double d_u = target - q_at(upper_cell_, upper_action_);
        for (std::size_t i = 0; i < q_.size(); ++i) {
          if (q_trace_[i] == 0.0) continue;
          q_[i] += cfg_.q_learning_rate * d_u * q_trace_[i];
          q_trace_[i] *= cfg_.q_gamma * cfg_.q_lambda;
        }
        last_upper_td_ = d_u;
        ++upper_steps_;
        upper_open_ = false;
      }
      if (reached_sub || timed_out || hold_failed) active_ = hold_ = false;
    }
    if (env_end) {
      std::fill(q_trace_.begin(), q_trace_.end(), 0.0);
      for (Module& mm : modules_) std::fill(mm.trace.begin(), mm.trace.end(), 0.0);
      active_ = hold_ = upper_open_ = false;
      fresh_noise_ = true;
      best_height_ = -1.0;
      ++episodes_;
    }
    ++n_updates_;
    long units = 0;
    for (const Module& mm : modules_) units += mm.net.size();
    metrics.set("td_error", last_td_);  // Doya's delta(t), per unit time
    metrics.set("value", last_value_);
    metrics.set("module", static_cast<double>(module_));
    metrics.set("units", static_cast<double>(units));
    metrics.set("upper_steps", static_cast<double>(upper_steps_));
    metrics.set("subgoals_reached", static_cast<double>(subgoals_reached_));
    metrics.set("upper_td_error", last_upper_td_);
    metrics.set("epsilon", epsilon());
    return true;
  }

  void visit_state(StateVisitor& v) override {
    const auto cells = static_cast<std::int64_t>(n_cells_),
               moves = static_cast<std::int64_t>(n_moves_);
    v.f64("upper.q", q_.data(), {cells, moves});
    v.f64("upper.trace", q_trace_.data(), {cells, moves});
    for (std::size_t i = 0; i < modules_.size(); ++i) {
      Module& m = modules_[i];
      const std::string p = "module." + std::to_string(i);
      m.net.visit_state(v, p);
      v.vector(p + ".critic", m.w);
      v.vector(p + ".actor", m.actor);
      v.vector(p + ".trace", m.trace);
      const auto n = static_cast<std::size_t>(m.net.size());
      if (v.loading() && (m.w.size() != n || m.trace.size() != n ||
                          m.actor.size() != n * static_cast<std::size_t>(joints_)))
        throw std::runtime_error("tensors '" + p + ".*' disagree on the number of units");
    }
    const auto nj = static_cast<std::int64_t>(joints_);
    v.f64("episode.goal", goal_.data(), {nj});
    v.f64("noise.state", noise_.data(), {nj});
    v.f64("noise.eps", eps_.data(), {nj});
    v.value("noise.fresh", fresh_noise_);
    v.value("episode.active", active_);
    v.value("episode.hold", hold_);
    v.value("episode.upper_open", upper_open_);
    v.value("episode.module", module_);
    v.value("episode.upper_cell", upper_cell_);
    v.value("episode.upper_action", upper_action_);
    v.value("episode.upper_return", upper_return_);
    v.value("episode.sub_steps", sub_steps_);
    v.value("episode.best_height", best_height_);
    v.value("counters.episodes", episodes_);
    v.value("counters.n_updates", n_updates_);
    v.value("counters.upper_steps", upper_steps_);
    v.value("counters.subgoals_reached", subgoals_reached_);
    v.value("metrics.td_error", last_td_);
    v.value("metrics.value", last_value_);
    v.value("metrics.upper_td_error", last_upper_td_);
    v.value("pending.flag", pending_);
    v.f32("pending.obs", obs_.data(), {ctx_.obs_dim});
    v.f32("pending.next_obs", next_obs_.data(), {ctx_.obs_dim});
    v.value("pending.reward", reward_);
    v.value("pending.terminated", terminated_);
    v.value("pending.truncated", truncated_);
    // The greedy policy's sub-goal tracking (rlx eval between checkpoints continues it).
    std::vector<double> g;
    for (const GreedyTrack& t : greedy_) {
      g.insert(g.end(), {t.active ? 1.0 : 0.0, t.hold ? 1.0 : 0.0, static_cast<double>(t.module),
                         static_cast<double>(t.steps)});
      g.insert(g.end(), t.goal.begin(), t.goal.end());
      g.resize(g.size() + static_cast<std::size_t>(joints_) - t.goal.size(), 0.0);
    }
    v.vector("greedy.track", g);
    if (!v.loading()) return;
    for (CachedFeatures& c : cache_) c = CachedFeatures{};  // other centres now
    const std::size_t stride = 4 + static_cast<std::size_t>(joints_);
    if (g.size() % stride != 0) throw std::runtime_error("tensor 'greedy.track' has a bad size");
    greedy_.assign(g.size() / stride, GreedyTrack{});
    for (std::size_t i = 0; i < greedy_.size(); ++i) {
      const double* r = &g[i * stride];
      greedy_[i] = GreedyTrack{r[0] != 0.0, r[1] != 0.0, static_cast<int>(r[2]),
                               static_cast<long>(r[3]), std::vector<double>(r + 4, r + stride)};
    }
    if (module_ < 0 || module_ >= static_cast<int>(modules_.size()))
      throw std::runtime_error("tensor 'episode.module' names no module");
  }

  std::string name() const override { return "hierarchical"; }

 private:
  void check_layout() const {
    auto in_obs = [&](int i, const std::string& key) {
      if (i < -1 || i >= ctx_.obs_dim)
        throw ConfigError("learner." + key,
                          fmt::format("index {} is not an observation (0..{}, or -1 for none)", i,
                                      ctx_.obs_dim - 1));
    };
    in_obs(cfg_.pitch_obs, "pitch_obs");
    in_obs(cfg_.height_obs, "height_obs");
    if (static_cast<int>(cfg_.joint_obs.size()) != joints_)
      throw ConfigError("learner.joint_obs",
                        fmt::format("lists {} joints, but the env has {} input(s): one joint "
                                    "per input",
                                    cfg_.joint_obs.size(), joints_));
    for (int i : cfg_.joint_obs) {
      if (i < 0) throw ConfigError("learner.joint_obs", "indices must be >= 0");
      in_obs(i, "joint_obs");
    }
    for (int i : cfg_.rate_obs) {
      if (i < 0) throw ConfigError("learner.rate_obs", "indices must be >= 0");
      in_obs(i, "rate_obs");
    }
  }

  double joint(const float* o, int j) const {
    return static_cast<double>(o[cfg_.joint_obs[static_cast<std::size_t>(j)]]);
  }
  double height(const float* o) const {
    return cfg_.height_obs >= 0 ? static_cast<double>(o[cfg_.height_obs]) : 0.0;
  }

  void module_input(const float* o, const double* goal, double* x) const {
    std::size_t n = 0;
    if (cfg_.pitch_obs >= 0) x[n++] = wrap_pi(static_cast<double>(o[cfg_.pitch_obs]));
    if (cfg_.module_input == "full")
      for (int j = 0; j < joints_; ++j) x[n++] = joint(o, j);
    for (int i : cfg_.rate_obs) x[n++] = static_cast<double>(o[i]);
    for (int j = 0; j < joints_; ++j) x[n++] = goal[j] - joint(o, j);
  }

  // The upper-level cell of an observation: the pitch bin and each joint's lattice point.
  long cell_of(const float* o) const {
    joint_scratch_.resize(static_cast<std::size_t>(joints_));
    for (int j = 0; j < joints_; ++j) joint_scratch_[static_cast<std::size_t>(j)] = joint(o, j);
    return lattice_.cell_of(cfg_.pitch_obs >= 0 ? static_cast<double>(o[cfg_.pitch_obs]) : 0.0,
                            joint_scratch_.data());
  }
  bool move_valid(long cell, int a) const { return lattice_.move_valid(cell, a); }
  void subgoal_of(long cell, int a, double* goal) const { lattice_.subgoal_of(cell, a, goal); }
  double q_at(long cell, int a) const {
    return q_[static_cast<std::size_t>(cell) * static_cast<std::size_t>(n_moves_) +
              static_cast<std::size_t>(a)];
  }
  // The valid move with the largest Q (ties: the first, or a uniform draw when rng is given);
  // -1 when no move is valid.
  int best_move(long cell, Rng* rng) const {
    int best = -1, ties = 0;
    for (int a = 0; a < n_moves_; ++a) {
      if (!move_valid(cell, a)) continue;
      if (best < 0 || q_at(cell, a) > q_at(cell, best)) {
        best = a;
        ties = 1;
      } else if (q_at(cell, a) == q_at(cell, best) && rng && rng->uniform_index(++ties) == 0) {
        best = a;
      }
    }
    return best;
  }
  bool reached(const float* o, const double* goal) const {
    for (int j = 0; j < joints_; ++j)
      if (std::abs(joint(o, j) - goal[j]) >= step_ / 4.0) return false;
    for (int i : cfg_.rate_obs)
      if (std::abs(static_cast<double>(o[i])) >= cfg_.settle_rate) return false;
    return true;
  }
  double supplementary_reward(double h) {
    if (cfg_.height_obs < 0) return 0.0;
    if (cfg_.subgoal_reward_form == "height") return cfg_.subgoal_reward * h;
    const double gain = std::max(0.0, h - best_height_);
    best_height_ = std::max(best_height_, h);
    return cfg_.subgoal_reward * gain;
  }
  double epsilon() const {
    if (cfg_.epsilon_decay_episodes <= 0) return cfg_.epsilon_final;
    const double f = std::min(1.0, static_cast<double>(episodes_) / cfg_.epsilon_decay_episodes);
    return cfg_.epsilon + f * (cfg_.epsilon_final - cfg_.epsilon);
  }

  const CachedFeatures& features(int module, const std::vector<double>& x) {
    const Module& m = modules_[static_cast<std::size_t>(module)];
    for (const CachedFeatures& c : cache_)
      if (c.module == module && c.units == m.net.size() && c.x == x) return c;
    CachedFeatures& c = cache_[cache_next_];
    cache_next_ = 1 - cache_next_;
    c.module = module;
    c.units = m.net.size();
    c.x = x;
    c.a_max = m.net.features(x.data(), c.b);
    return c;
  }

  // The next sub-goal from observation o (training): epsilon-greedy over the valid moves.
  void decide(const float* o, Rng& rng) {
    active_ = true;
    sub_steps_ = 0;
    if (best_height_ < 0.0) best_height_ = height(o);
    goal_.assign(goal_posture_.begin(), goal_posture_.end());
    module_ = hold_module_;
    if (!cfg_.hierarchy) return;
    if (height(o) >= cfg_.goal_height) {
      hold_ = true;
      upper_open_ = false;
      return;
    }
    const long cell = cell_of(o);
    const int greedy = best_move(cell, &rng);
    if (greedy < 0) {  // a lattice with a single point: nothing to plan
      hold_ = true;
      return;
    }
    int a = greedy;
    if (rng.uniform01() < epsilon()) {
      std::vector<int> valid;
      for (int m = 0; m < n_moves_; ++m)
        if (move_valid(cell, m)) valid.push_back(m);
      a = valid[static_cast<std::size_t>(rng.uniform_index(valid.size()))];
      // Watkins: an exploratory choice cuts the traces.
      if (q_at(cell, a) < q_at(cell, greedy)) std::fill(q_trace_.begin(), q_trace_.end(), 0.0);
    }
    const std::size_t row = static_cast<std::size_t>(cell) * static_cast<std::size_t>(n_moves_);
    for (int m = 0; m < n_moves_; ++m) q_trace_[row + static_cast<std::size_t>(m)] = 0.0;
    q_trace_[row + static_cast<std::size_t>(a)] = 1.0;  // replacing trace
    subgoal_of(cell, a, goal_.data());
    module_ = a;
    upper_cell_ = cell;
    upper_action_ = a;
    upper_return_ = 0.0;
    upper_open_ = true;
  }

  HierarchicalConfig cfg_;
  LearnerContext ctx_;
  double dt_ = 0.0, step_ = 0.0, gamma_l_ = 0.0, gl_l_ = 0.0, rho_ = 0.0;
  int joints_ = 0, n_moves_ = 0, hold_module_ = 0;
  long n_cells_ = 1, timeout_steps_ = 1;
  std::vector<double> low_, high_, goal_posture_;
  SubgoalLattice lattice_{false, 1.0, {}, {}, {}};
  std::vector<double> q_, q_trace_;
  std::vector<Module> modules_;
  // The training episode.
  bool active_ = false, hold_ = false, upper_open_ = false, fresh_noise_ = true;
  int module_ = 0, upper_action_ = 0;
  std::int64_t upper_cell_ = 0, sub_steps_ = 0;
  double upper_return_ = 0.0, best_height_ = -1.0;
  std::vector<double> goal_, noise_, eps_;
  std::int64_t episodes_ = 0, n_updates_ = 0, upper_steps_ = 0, subgoals_reached_ = 0;
  double last_td_ = 0.0, last_value_ = 0.0, last_upper_td_ = 0.0;
  // The last observed transition, consumed by update().
  bool pending_ = false, terminated_ = false, truncated_ = false;
  Eigen::VectorXf obs_, next_obs_;
  double reward_ = 0.0;
  std::vector<GreedyTrack> greedy_;
  // Scratch.
  mutable std::vector<double> b_, pre_, x_, x_next_, joint_scratch_;
  CachedFeatures cache_[2];
  int cache_next_ = 0;
};

}  // namespace

std::unique_ptr<Learner> make_hierarchical_learner(const HierarchicalConfig& cfg,
                                                   const LearnerContext& ctx) {
  return std::make_unique<Hierarchical>(cfg, ctx);
}

}  // namespace rlx
