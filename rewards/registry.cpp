// The explicit, sorted list of reward terms and the tree builder.
#include "rewards/registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/config/registry.hpp"
#include "core/config_error.hpp"
#include "rewards/terms.hpp"

namespace rlx {
namespace {

std::vector<RewardSpec> make_registry() {
  using namespace reward_detail;
  std::vector<RewardSpec> r = {
      cartpole_combined_spec(), cartpole_rtheta_spec(), cartpole_rx_spec(),  continuum_r1_spec(),
      continuum_r2_spec(),      continuum_r3_spec(),    continuum_r4_spec(), expr_spec(),
      exponential_spec(),       gym_pendulum_spec(),    linear_decay_spec(), meur_lateral_spec(),
      meur_longitudinal_spec(), product_spec(),         sparse_spec(),       sum_spec(),
      crane_rc_spec(),          crane_rd_spec(),        crane_ro_spec(),     crane_rt_spec(),
      crane_rl_spec(),
  };
  // Kept sorted by name whatever the order above, for `rlx list rewards`.
  std::sort(r.begin(), r.end(),
            [](const RewardSpec& a, const RewardSpec& b) { return a.name < b.name; });
  return r;
}

// A `reward:` left empty: the env gets zero every step.
class ZeroTerm final : public RewardTerm {
 public:
  double evaluate() const override { return 0.0; }
};

}  // namespace

const std::vector<RewardSpec>& reward_registry() {
  static const std::vector<RewardSpec> registry = make_registry();
  return registry;
}

const RewardSpec& find_reward(const std::string& name) {
  return find_registered(reward_registry(), name, "reward term",
                         [](const RewardSpec& s) { return s.name; });
}

std::string reward_owner(const std::string& term) { return "reward '" + term + "'"; }

std::unique_ptr<RewardTerm> build_reward(const RewardConfig& cfg, VarTable& vars,
                                         const std::string& key) {
  if (cfg.term.empty()) {
    if (!cfg.values.empty() || !cfg.terms.empty() || !cfg.weights.empty())
      throw ConfigError(key + ".term", "reward has parameters or terms but no 'term' name");
    return std::make_unique<ZeroTerm>();
  }
  const RewardSpec* spec = nullptr;
  try {
    spec = &find_reward(cfg.term);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(key + ".term", e.what());
  }
  // Children and weights belong to the combinators; each of them checks its own.
  if (!spec->combinator && !cfg.terms.empty())
    throw ConfigError(key + ".terms", "reward term '" + spec->name +
                                          "' takes no child terms (only sum and product do)");
  if (!spec->combinator && !cfg.weights.empty())
    throw ConfigError(key + ".weights",
                      "reward term '" + spec->name + "' takes no weights (only sum does)");
  return spec->make(cfg, *spec, vars, key);
}

}  // namespace rlx
