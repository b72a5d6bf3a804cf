#pragma once
// The spec (docs + factory) of every reward term, one function per term; registry.cpp lists
// them. Each is defined next to its term's code.
#include "rewards/registry.hpp"

namespace rlx::reward_detail {

// shape_terms.cpp: the generic shapes of 001 Figure 3.5.
RewardSpec exponential_spec();
RewardSpec linear_decay_spec();
RewardSpec sparse_spec();
// expr_term.cpp
RewardSpec expr_spec();
// cartpole_terms.cpp: 001 eqs. (3.2)-(3.5).
RewardSpec cartpole_rx_spec();
RewardSpec cartpole_rtheta_spec();
RewardSpec cartpole_combined_spec();
// meur_terms.cpp: 002 eqs. (3.20), (3.21).
RewardSpec meur_longitudinal_spec();
RewardSpec meur_lateral_spec();
// continuum_terms.cpp: 003 eqs. (6)-(9).
RewardSpec continuum_r1_spec();
RewardSpec continuum_r2_spec();
RewardSpec continuum_r3_spec();
RewardSpec continuum_r4_spec();
// crane_terms.cpp: 001 eqs. (4.7)-(4.11).
RewardSpec crane_rc_spec();
RewardSpec crane_rd_spec();
RewardSpec crane_ro_spec();
RewardSpec crane_rt_spec();
RewardSpec crane_rl_spec();
// gym_pendulum_term.cpp: Gymnasium Pendulum-v1.
RewardSpec gym_pendulum_spec();
// combinators.cpp
RewardSpec sum_spec();
RewardSpec product_spec();

}  // namespace rlx::reward_detail
