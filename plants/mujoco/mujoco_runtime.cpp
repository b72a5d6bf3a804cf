#include "plants/mujoco/mujoco_runtime.hpp"

#include <mujoco/mujoco.h>
#include <spdlog/spdlog.h>

#include <stdexcept>
#include <string>

namespace rlx {

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = [](const char* msg) {
      throw std::runtime_error(std::string("MuJoCo: ") + msg);
    };
    mju_user_warning = [](const char* msg) { spdlog::debug("MuJoCo warning: {}", msg); };
  });
}

MujocoWorkspace::~MujocoWorkspace() {
  if (d) mj_deleteData(d);
  if (m) mj_deleteModel(m);
}

std::mutex& mujoco_load_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace rlx
