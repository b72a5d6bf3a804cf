#pragma once
// A tiny train run for the report tests: 2 seeds of tabular Q-learning on the CartPole-v1
// twin (a fraction of a second), with the simulate fixtures copied to DIR/sim/.
#include <string>

namespace rlx::test {

// Trains into `dir` and copies tests/fixtures/sim there; throws when rlx train fails.
void make_tiny_train_run(const std::string& dir);

}  // namespace rlx::test
