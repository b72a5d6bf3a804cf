#include "results/train/update_outputs.hpp"

#include <algorithm>
#include <cmath>

#include "results/table/csv.hpp"

namespace rlx {

std::string updates_csv(const UpdateLog& log) {
  std::vector<std::string> header = {"steps", "update"};
  header.insert(header.end(), log.columns().begin(), log.columns().end());
  CsvWriter csv(header);
  for (const auto& row : log.rows()) {
    csv.add(row.step).add(row.update);
    for (std::size_t c = 0; c < log.columns().size(); ++c) {
      const double v = log.value(row, c);
      std::isnan(v) ? csv.add(std::string()) : csv.add(v);
    }
    csv.end_row();
  }
  return csv.text();
}

std::string tensorboard_tag(const std::string& metric) {
  if (metric == "policy_loss") return "train/policy_gradient_loss";
  return "train/" + metric;
}

TensorBoardFeed::TensorBoardFeed(const std::string& dir, const Trainer& trainer)
    : writer_(dir),
      updates_written_(trainer.update_log().rows().size()),
      evals_written_(trainer.evals().size()) {}

void TensorBoardFeed::write_new(const Trainer& trainer) {
  const UpdateLog& log = trainer.update_log();
  const auto& episodes = trainer.episodes();
  for (; updates_written_ < log.rows().size(); ++updates_written_) {
    const UpdateLog::Row& row = log.rows()[updates_written_];
    for (std::size_t c = 0; c < log.columns().size(); ++c)
      if (const double v = log.value(row, c); !std::isnan(v))
        writer_.scalar(tensorboard_tag(log.columns()[c]), row.step, v);
    // The training episodes that had ended by this update (episodes are in step order).
    const auto end = std::upper_bound(episodes.begin(), episodes.end(), row.step,
                                      [](long s, const EpisodeRecord& e) { return s < e.steps; });
    const auto n = std::min<std::ptrdiff_t>(100, end - episodes.begin());
    if (n > 0) {
      double ret = 0.0, len = 0.0;
      for (auto it = end - n; it != end; ++it) {
        ret += it->ret;
        len += static_cast<double>(it->length);
      }
      writer_.scalar("rollout/ep_rew_mean", row.step, ret / static_cast<double>(n));
      writer_.scalar("rollout/ep_len_mean", row.step, len / static_cast<double>(n));
    }
  }
  for (; evals_written_ < trainer.evals().size(); ++evals_written_) {
    const EvalRecord& e = trainer.evals()[evals_written_];
    writer_.scalar("eval/mean_reward", e.steps, e.mean_return);
    writer_.scalar("eval/mean_ep_length", e.steps, e.mean_length);
    if (e.success_rate >= 0) writer_.scalar("eval/success_rate", e.steps, e.success_rate);
  }
  writer_.flush();
}

}  // namespace rlx
