#pragma once
// hierarchical: Morimoto and Doya's two-level learner for the robot leg's stand-up (seed 000
// slides 8-13; J. Morimoto, K. Doya, Robotics and Autonomous Systems 36, 2001; brief
// robot_leg_000.md sections 4-6). The upper level learns, by Watkins's Q(lambda) over a
// lattice of (pitch, joint angles), which joint displacement to take next: each action defines
// a sub-goal posture. The lower level is one Doya continuous-time actor-critic per upper
// action (plus one that holds the upright posture) on an NGnet whose units are allocated on
// demand; it learns the torques that reach the chosen sub-goal. hierarchical_spec() is
// declared in learners/specs.hpp; docs/learners-hierarchical.md describes it.
#include <memory>
#include <string>
#include <vector>

#include "core/config/schema.hpp"
#include "core/learn/learner.hpp"

namespace rlx {

// The options of `learner: {type: hierarchical}`; hierarchical_schema() documents each one
// with its source (the paper, the brief's suggestion [S], or ours).
struct HierarchicalConfig {
  bool hierarchy = true;  // false: the flat baseline (one actor-critic towards the goal)
  // Where the learner finds what it needs in the observation vector (indices).
  int pitch_obs = 0;                      // theta0; -1 = none
  std::vector<int> joint_obs = {1, 2};    // theta1, theta2: one per action dimension
  std::vector<int> rate_obs = {3, 4, 5};  // the lower level's velocities
  int height_obs = 6;  // Y / L (the supplementary reward, the hold mode); -1 = none
  // The upper level's lattice and sub-goals.
  std::string joint_low = "[-5*pi/6, 0]";  // rad, per joint
  std::string joint_high = "[pi/6, 5*pi/6]";
  std::string goal_posture = "[0, 0]";           // rad, the upright joint angles
  double search_step = 30.0;                     // deg: the displacement and the lattice spacing
  double subgoal_time = 2.0;                     // s: T_sub, an upper step times out after it
  double settle_rate = 1.0;                      // rad/s: a sub-goal is reached only below it
  double goal_height = 0.9;                      // Y / L from which the hold module takes over
  double hold_exit = 0.5;                        // Y / L below which holding has failed
  double subgoal_reward = 0.5;                   // r_sub scale (0 = no supplementary reward)
  std::string subgoal_reward_form = "progress";  // progress | height
  // Upper level: Watkins's Q(lambda), replacing traces, epsilon-greedy.
  double q_learning_rate = 0.3;
  double q_gamma = 0.9;
  double q_lambda = 0.7;
  double epsilon = 0.1;
  double epsilon_final = 0.01;
  int epsilon_decay_episodes = 1000;
  // Lower level: Doya's (2000) continuous actor-critic on an on-demand NGnet.
  double tau = 1.0;    // s: discount time constant, gamma = 1 - dt / tau
  double kappa = 0.1;  // s: trace time constant, gamma lambda = 1 - dt / kappa
  double critic_lr = 0.5;
  double actor_lr = 1.0;
  double noise_sigma = 0.5;
  double noise_tau = 0.1;                 // s
  std::string module_input = "relative";  // relative: (pitch, rates, errors); full: + joints
  double angle_width = 0.6;               // rad: NGnet width along angles and sub-goal errors
  double rate_width = 3.0;                // rad/s: along the velocities
  double a_min = 0.4;                     // allocation threshold
  int max_units = 2000;                   // per module
  double reach_reward = 1.0;              // lower level: terminal reward at the sub-goal
  double timeout_reward = -0.5;           // ... when the upper step times out
  double fail_reward = -1.0;              // ... when holding the upright posture fails
  double shaping = 0.1;                   // rate -shaping |q_sub - q|^2 [1/(rad^2 s)]
};
const Schema<HierarchicalConfig>& hierarchical_schema();

std::unique_ptr<Learner> make_hierarchical_learner(const HierarchicalConfig& cfg,
                                                   const LearnerContext& ctx);

}  // namespace rlx
