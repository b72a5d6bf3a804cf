// The options of the hierarchical learner: every hyperparameter with its unit, range and source
// (the paper, the brief's suggestion [S], or ours), its registry entry, and the learner built
// from a scenario's `learner:` section. The learner itself is learners/hierarchical.cpp.
#include "core/config_error.hpp"
#include "learners/hierarchical.hpp"
#include "learners/specs.hpp"

namespace rlx {
namespace {

std::unique_ptr<Learner> make_hierarchical(const LearnerConfig& cfg, const LearnerContext& ctx,
                                           Rng& /*rng*/) {
  HierarchicalConfig c = hierarchical_schema().read(cfg.values, "learner");
  if (!(c.q_lambda >= 0.0 && c.q_lambda <= 1.0))
    throw ConfigError("learner.q_lambda", "must lie in [0, 1]");
  return make_hierarchical_learner(c, ctx);
}

}  // namespace

const Schema<HierarchicalConfig>& hierarchical_schema() {
  static const Schema<HierarchicalConfig> s = [] {
    using C = HierarchicalConfig;
    Schema<C> t("learner hierarchical");
    t.boolean("hierarchy", &C::hierarchy,
              "true: the two levels (paper); false: the flat baseline, one actor-critic "
              "towards the goal posture from the first step (brief section 7, E6)");
    t.integer("pitch_obs", &C::pitch_obs,
              "observation index of the pitch theta0 (rad), in the upper state and the modules' "
              "input; -1 = none (ours: the layout of scenarios/robot_leg)",
              -1, 1e6);
    t.int_list("joint_obs", &C::joint_obs,
               "observation indices of the joint angles (rad), one per env input in the inputs' "
               "order: the sub-goal coordinates (paper: theta1, theta2)",
               0, 1e6);
    t.int_list("rate_obs", &C::rate_obs,
               "observation indices of the velocities (rad/s) in the modules' input and the "
               "sub-goal test (paper: the lower level sees angles and velocities)",
               0, 1e6);
    t.integer("height_obs", &C::height_obs,
              "observation index of Y / L, the head height over the robot's length: the "
              "supplementary reward and the hold mode; -1 = none (lecture: Y, L)",
              -1, 1e6);
    t.text("joint_low", &C::joint_low,
           "lower joint limits of the sub-goals [rad], one per joint (brief [S]: hip -150 deg, "
           "knee 0)");
    t.text("joint_high", &C::joint_high,
           "upper joint limits of the sub-goals [rad] (brief [S]: hip +30 deg, knee +150 deg)");
    t.text("goal_posture", &C::goal_posture,
           "the upright joint angles [rad], the lattice's origin and the hold module's target "
           "(brief [S]: straight body, 0, 0)");
    t.number("search_step", &C::search_step, "deg",
             "Delta: the upper level's joint displacement and lattice spacing (paper: studied; "
             "brief [S]: 30, swept 15-60)",
             1e-3, 360);
    t.number("subgoal_time", &C::subgoal_time, "s",
             "T_sub: an upper step times out after it (brief [S]: 2 s)", 1e-6, 1e6);
    t.number("settle_rate", &C::settle_rate, "rad/s",
             "a sub-goal counts as reached with every joint within Delta / 4 and every velocity "
             "below this (brief [S]: 1 rad/s)",
             0, 1e6);
    t.number("goal_height", &C::goal_height, "",
             "Y / L from which the hold module takes over towards the goal posture (ours)", 0, 1e6);
    t.number("hold_exit", &C::hold_exit, "",
             "Y / L below which holding has failed and the upper level plans again (ours)", -1e6,
             1e6);
    t.number("subgoal_reward", &C::subgoal_reward, "",
             "scale of the supplementary reward at a reached sub-goal, 0 = none (lecture: below "
             "0.5, from Y / L; brief [S]: 0.5 Y / L)",
             0, 1e6);
    t.choice("subgoal_reward_form", &C::subgoal_reward_form, {"progress", "height"},
             "height: subgoal_reward * Y / L at every reached sub-goal (the brief's form); "
             "progress: subgoal_reward * (Y - best Y so far) / L, which cannot be farmed (ours)");
    t.number("q_learning_rate", &C::q_learning_rate, "", "alpha of Q(lambda) (brief [S]: 0.3)", 0,
             1);
    t.number("q_gamma", &C::q_gamma, "", "discount per upper step (brief [S]: 0.9)", 0, 1);
    t.number("q_lambda", &C::q_lambda, "", "trace decay of Watkins's Q(lambda) (brief [S]: 0.7)", 0,
             1);
    t.number("epsilon", &C::epsilon, "", "initial exploration rate (brief [S]: 0.1)", 0, 1);
    t.number("epsilon_final", &C::epsilon_final, "", "final exploration rate (brief [S]: 0.01)", 0,
             1);
    t.integer("epsilon_decay_episodes", &C::epsilon_decay_episodes,
              "episodes over which epsilon falls linearly to epsilon_final (ours)", 0, 1e9);
    t.number("tau", &C::tau, "s",
             "modules' discount time constant, gamma = 1 - dt / tau (Doya 2000; brief [S]: 1)",
             1e-9, 1e9);
    t.number("kappa", &C::kappa, "s",
             "modules' trace time constant, gamma lambda = 1 - dt / kappa (Doya 2000; brief [S]: "
             "0.1)",
             1e-9, 1e9);
    t.number("critic_lr", &C::critic_lr, "", "eta_C (brief [S]: 0.5)", 0, 1e6);
    t.number("actor_lr", &C::actor_lr, "", "eta_A (brief [S]: 1.0)", 0, 1e6);
    t.number("noise_sigma", &C::noise_sigma, "",
             "sigma_0 of the exploration noise before the sigmoid (brief [S]: 0.5)", 0, 1e6);
    t.number("noise_tau", &C::noise_tau, "s",
             "time constant of the low-pass filtered noise, 0 = white (brief [S]: 0.1)", 0, 1e6);
    t.choice("module_input", &C::module_input, {"relative", "full"},
             "the modules' input: relative = (pitch, velocities, sub-goal - joints), so a module "
             "(one displacement) generalises along the lattice; full adds the joint angles "
             "(brief [S]: angles and velocities with the sub-goal error appended)");
    t.number("angle_width", &C::angle_width, "rad",
             "NGnet width along the angles and sub-goal errors (ours; the brief suggests 1/3 of "
             "each range)",
             1e-9, 1e6);
    t.number("rate_width", &C::rate_width, "rad/s", "NGnet width along the velocities (ours)", 1e-9,
             1e6);
    t.number("a_min", &C::a_min, "",
             "a new unit is allocated where no unit is active above this (brief [S]: 0.4)", 0, 1);
    t.integer("max_units", &C::max_units, "units per module (ours)", 1, 1e6);
    t.number("reach_reward", &C::reach_reward, "",
             "module's terminal reward at its sub-goal (brief [S]: +1)", -1e6, 1e6);
    t.number("timeout_reward", &C::timeout_reward, "",
             "module's terminal reward when the upper step times out (brief [S]: -0.5)", -1e6, 1e6);
    t.number("fail_reward", &C::fail_reward, "",
             "hold module's terminal reward when holding fails (brief [S]: -1)", -1e6, 1e6);
    t.number("shaping", &C::shaping, "1/(rad^2 s)",
             "modules' reward rate -shaping |q_sub - q|^2 (brief [S], optional: 0.1)", 0, 1e6);
    return t;
  }();
  return s;
}

LearnerSpec hierarchical_spec() {
  LearnerSpec s;
  s.name = "hierarchical";
  s.summary =
      "Morimoto-Doya two-level learner: Q(lambda) over sub-goal postures, Doya actor-critic "
      "modules on on-demand NGnets below";
  s.source = "Morimoto & Doya 2001, RAS 36 (seed 000 slides 8-13); Doya 2000";
  s.continuous_actions = true;
  s.on_policy = false;    // one env: the sub-goal state machine follows one trajectory
  s.updates_every = 100;  // an update at every env step
  s.params = hierarchical_schema().describe();
  s.make = &make_hierarchical;
  return s;
}

}  // namespace rlx
