#pragma once
// DDPG (Lillicrap et al. 2016, "Continuous control with deep reinforcement learning") as
// Stable-Baselines3 has it: TD3 with one critic, policy_delay 1 and no target policy
// smoothing (learners/td3.hpp holds the shared learner). ddpg_spec() is declared in
// learners/specs.hpp. Beyond SB3 it exposes what paper 003 (continuum robot) sets: separate
// actor / critic learning rates and hidden sizes, the critic loss (003 used MAE) and
// Ornstein-Uhlenbeck exploration noise (003 Table 4: mu 0, theta 0.15, sigma 0.2).
#include "learners/td3.hpp"
