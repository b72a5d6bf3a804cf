#pragma once
// What every MuJoCo plant (plants/crane/crane.cpp, plants/mujoco/mujoco_plant.cpp) shares of the
// library's process-wide state, set up once here so that the two cannot disagree.
#include <mutex>

#include "core/sim/plant.hpp"

struct mjModel_;
struct mjData_;

namespace rlx {

// A MuJoCo plant's scratch memory: its own copy of the model and the mjData stepped in it
// (plants/mujoco/mujoco_plant.cpp, plants/crane, plants/robot_leg), freed with the workspace.
struct MujocoWorkspace : PlantWorkspace {
  mjModel_* m = nullptr;
  mjData_* d = nullptr;
  ~MujocoWorkspace() override;
};

// MuJoCo reports errors through a global callback that by default prints and exits, and
// warnings by printing and appending to MUJOCO_LOG.TXT in the working directory. This
// installs, once per process, a handler that throws std::runtime_error("MuJoCo: ...") and
// one that routes warnings to spdlog (debug). The callbacks are MuJoCo's only global state;
// bad accelerations are detected per step from mjData.warning by the plants.
void install_mujoco_handlers();

// MuJoCo's XML parser and model compiler are not documented as thread-safe, and rlx builds
// one plant per env, possibly on several threads (--env-threads, --jobs): every mj_loadXML
// holds this lock.
std::mutex& mujoco_load_mutex();

}  // namespace rlx
