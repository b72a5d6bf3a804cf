#include "tests/report_fixture.hpp"

#include <filesystem>
#include <stdexcept>

#include "tests/cli_helpers.hpp"

namespace rlx::test {

void make_tiny_train_run(const std::string& dir) {
  std::string out;
  const int rc = run_rlx("train " + std::string(RLX_SOURCE_DIR) +
                             "/scenarios/cartpole/gym_q_learning.yaml --quiet --out " + dir +
                             " --set train.steps=2000 --set 'train.eval={every: 500, episodes: "
                             "2}' --set 'train.seeds=[0, 1]'",
                         out);
  if (rc != 0) throw std::runtime_error("rlx train failed: " + out);
  std::filesystem::copy(std::string(RLX_SOURCE_DIR) + "/tests/fixtures/sim",
                        std::filesystem::path(dir) / "sim");
}

}  // namespace rlx::test
