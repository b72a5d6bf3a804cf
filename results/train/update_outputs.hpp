#pragma once
// What a trial writes about its learner's updates: updates.csv (deterministic: the same
// seed gives the same bytes) and, with `rlx train --tensorboard DIR`, the same series plus
// the evaluations and the training-episode return as TensorBoard scalars.
#include <memory>
#include <string>

#include "core/learn/trainer.hpp"
#include "results/train/tensorboard.hpp"

namespace rlx {

// steps, update, then the learner's columns; a value the update did not report is empty.
std::string updates_csv(const UpdateLog& log);

// The TensorBoard tag of a learner metric: "train/<name>", with Stable-Baselines3's names
// where ours differ (policy_loss -> policy_gradient_loss), so SB3 users find their tags.
std::string tensorboard_tag(const std::string& metric);

// Streams a trial's new records to a TensorBoard directory after each chunk of training:
// train/* for every recorded update, eval/mean_reward, eval/mean_ep_length and
// eval/success_rate per evaluation, rollout/ep_rew_mean and rollout/ep_len_mean (the last
// 100 training episodes, SB3's window) at each recorded update.
class TensorBoardFeed {
 public:
  // Records the trainer already holds (a resumed trial) were written by the earlier session.
  TensorBoardFeed(const std::string& dir, const Trainer& trainer);
  void write_new(const Trainer& trainer);
  const std::string& path() const { return writer_.path(); }

 private:
  TensorBoardWriter writer_;
  std::size_t updates_written_ = 0, evals_written_ = 0;
};

}  // namespace rlx
