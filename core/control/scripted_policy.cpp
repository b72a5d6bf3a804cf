#include "core/control/scripted_policy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/config_error.hpp"
#include "core/control/lqr.hpp"

namespace rlx {
namespace {

class ZeroPolicy final : public ScriptedPolicy {
 public:
  void act(const Env& env, Rng&, double* u) override { std::fill(u, u + env.act_dim(), 0.0); }
};

class RandomPolicy final : public ScriptedPolicy {
 public:
  void act(const Env& env, Rng& rng, double* u) override {
    const auto& inputs = env.plant().info().inputs;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const double lo = std::isfinite(inputs[i].lo) ? inputs[i].lo : -1.0;
      const double hi = std::isfinite(inputs[i].hi) ? inputs[i].hi : 1.0;
      u[i] = rng.uniform(lo, hi);
    }
  }
};

class LqrPolicy final : public ScriptedPolicy {
 public:
  LqrPolicy(const Env& env, const LqrConfig& cfg) {
    const PlantInfo& info = env.plant().info();
    const int n = env.n_states(), m = env.act_dim();
    x_goal_ = Eigen::VectorXd::Zero(n);
    for (const auto& [name, value] : cfg.goal) {
      int idx = -1;
      for (int i = 0; i < n; ++i)
        if (info.states[static_cast<std::size_t>(i)].name == name) idx = i;
      if (idx < 0) throw ConfigError("control.lqr.goal." + name, "'" + name + "' is not a state");
      x_goal_(idx) = value;
    }
    auto diag = [](const std::vector<double>& v, int size, const std::string& key) {
      if (v.empty()) return Eigen::MatrixXd(Eigen::MatrixXd::Identity(size, size));
      if (static_cast<int>(v.size()) != size)
        throw ConfigError(
            key, "needs " + std::to_string(size) + " values, got " + std::to_string(v.size()));
      Eigen::VectorXd d(size);
      for (int i = 0; i < size; ++i) d(i) = v[static_cast<std::size_t>(i)];
      return Eigen::MatrixXd(d.asDiagonal());
    };
    const Eigen::MatrixXd Q = diag(cfg.q, n, "control.lqr.q");
    const Eigen::MatrixXd R = diag(cfg.r, m, "control.lqr.r");
    LinearModel lm = linearize(env.plant(), x_goal_, Eigen::VectorXd::Zero(m), env.dt());
    if (cfg.sampled) lm = discretize_zoh(lm, env.dt());
    try {
      K_ = lqr_gain(lm, Q, R);
    } catch (const std::runtime_error& e) {
      throw ConfigError("control.lqr", e.what());
    }
    dx_.resize(n);
  }
  void act(const Env& env, Rng&, double* u) override {
    for (int i = 0; i < dx_.size(); ++i)
      dx_(i) = env.state()[static_cast<std::size_t>(i)] - x_goal_(i);
    const Eigen::VectorXd uu = -K_ * dx_;
    for (int i = 0; i < uu.size(); ++i) u[i] = uu(i);
  }

 private:
  Eigen::VectorXd x_goal_, dx_;
  Eigen::MatrixXd K_;
};

class PdPolicy final : public ScriptedPolicy {
 public:
  PdPolicy(Env& env, const std::vector<PdConfig>& cfg) {
    if (cfg.empty()) throw ConfigError("control.pd", "the pd policy needs control.pd gains");
    const auto& inputs = env.plant().info().inputs;
    for (std::size_t k = 0; k < cfg.size(); ++k) {
      const std::string key = "control.pd[" + std::to_string(k) + "]";
      Loop loop;
      loop.input = 0;
      if (!cfg[k].input.empty()) {
        loop.input = -1;
        for (std::size_t i = 0; i < inputs.size(); ++i)
          if (inputs[i].name == cfg[k].input) loop.input = static_cast<int>(i);
        if (loop.input < 0)
          throw ConfigError(key + ".input", "'" + cfg[k].input + "' is not an input");
      }
      try {
        loop.error = std::make_unique<Expression>(cfg[k].error, env.vars());
        if (!cfg[k].rate.empty()) loop.rate = std::make_unique<Expression>(cfg[k].rate, env.vars());
      } catch (const ExpressionError& e) {
        throw ConfigError(key, e.what());
      }
      loop.kp = cfg[k].kp;
      loop.kd = cfg[k].kd;
      loops_.push_back(std::move(loop));
    }
  }
  void act(const Env& env, Rng&, double* u) override {
    std::fill(u, u + env.act_dim(), 0.0);
    for (const auto& l : loops_)
      u[l.input] -= l.kp * l.error->eval() + (l.rate ? l.kd * l.rate->eval() : 0.0);
  }

 private:
  struct Loop {
    int input = 0;
    std::unique_ptr<Expression> error, rate;
    double kp = 0, kd = 0;
  };
  std::vector<Loop> loops_;
};

}  // namespace

std::unique_ptr<ScriptedPolicy> make_generic_scripted_policy(const std::string& name, Env& env,
                                                             const ControlConfig& cfg) {
  if (name == "zero") return std::make_unique<ZeroPolicy>();
  if (name == "random") return std::make_unique<RandomPolicy>();
  if (name == "lqr") return std::make_unique<LqrPolicy>(env, cfg.lqr);
  if (name == "pd") return std::make_unique<PdPolicy>(env, cfg.pd);
  return nullptr;
}

}  // namespace rlx
