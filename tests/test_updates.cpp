// The learner's insides as a series (issue 29, part 1): UpdateLog, updates.csv across
// --resume, the warning of a run that never updated, TensorBoard event files decoded here by
// an independent reader (a bitwise CRC-32C and a protobuf walk written for this test, not
// the writer's Boost.CRC), `rlx plot updates` and the report's section.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/learn/update_log.hpp"
#include "results/plot/update_plot.hpp"
#include "results/report/report_html.hpp"
#include "results/table/csv.hpp"
#include "results/train/tensorboard.hpp"
#include "results/train/train_run.hpp"
#include "scenarios/scenario.hpp"
#include "tests/cli_helpers.hpp"
#include "tests/tiny_scenarios.hpp"

using namespace rlx;
namespace fs = std::filesystem;

namespace {

// PPO on the tiny pendulum: a rollout of 32 steps, so `steps` 256 makes 8 updates.
Scenario tiny_ppo(long steps, const std::string& extra_train = "") {
  const std::string text = std::string("name: tiny-ppo\n") + test::kTinyPendulumYaml +
                           "learner:\n  type: ppo\n  hidden: [8, 8]\n  n_steps: 32\n"
                           "  batch_size: 16\n  n_epochs: 2\n"
                           "train:\n  steps: " +
                           std::to_string(steps) + "\n  eval: {every: 128, episodes: 1}\n" +
                           extra_train;
  return load_scenario_text(text, "tiny-ppo.yaml");
}

TrialOutcome run(const Scenario& s, const std::string& out, std::uint64_t seed = 0,
                 std::ostream* log = nullptr, const std::string& tensorboard = "", long stop_at = 0,
                 bool resume = false) {
  TrainOptions opt;
  opt.out_dir = out;
  opt.log = log;
  opt.tensorboard_dir = tensorboard;
  opt.stop_after_step = stop_at;
  opt.resume = resume;
  return train_trial(s, seed, opt);
}

// --- An independent TFRecord / Event reader.

std::uint32_t crc32c_bitwise(const std::string& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (unsigned char b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0x82f63b78u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::uint32_t masked(std::uint32_t c) { return ((c >> 15) | (c << 17)) + 0xa282ead8u; }

std::uint64_t le(const std::string& s, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(s.at(at + i))) << (8 * i);
  return v;
}

std::uint64_t varint(const std::string& s, std::size_t& at) {
  std::uint64_t v = 0;
  for (int shift = 0;; shift += 7) {
    const auto b = static_cast<unsigned char>(s.at(at++));
    v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
    if (!(b & 0x80)) return v;
  }
}

// Fields of one message: number -> raw bytes (length-delimited) or integer bits.
struct Field {
  int number;
  int wire;
  std::uint64_t bits;
  std::string bytes;
};
std::vector<Field> fields(const std::string& msg) {
  std::vector<Field> out;
  std::size_t at = 0;
  while (at < msg.size()) {
    const std::uint64_t key = varint(msg, at);
    Field f{static_cast<int>(key >> 3), static_cast<int>(key & 7), 0, ""};
    if (f.wire == 0) f.bits = varint(msg, at);
    if (f.wire == 1) f.bits = le(msg, at, 8), at += 8;
    if (f.wire == 5) f.bits = le(msg, at, 4), at += 4;
    if (f.wire == 2) {
      const auto n = static_cast<std::size_t>(varint(msg, at));
      f.bytes = msg.substr(at, n);
      at += n;
    }
    REQUIRE((f.wire == 0 || f.wire == 1 || f.wire == 2 || f.wire == 5));
    out.push_back(f);
  }
  return out;
}

struct Scalar {
  std::string tag;
  long step;
  float value;
};

// Every record's two CRCs checked; returns the file_version and the scalars in file order.
std::vector<Scalar> read_events(const std::string& path, std::string& file_version) {
  const std::string data = test::read_file(path);
  std::vector<Scalar> out;
  std::size_t at = 0;
  while (at < data.size()) {
    REQUIRE(at + 12 <= data.size());
    const std::string len_bytes = data.substr(at, 8);
    const auto len = static_cast<std::size_t>(le(data, at, 8));
    REQUIRE(le(data, at + 8, 4) == masked(crc32c_bitwise(len_bytes)));
    const std::string payload = data.substr(at + 12, len);
    REQUIRE(le(data, at + 12 + len, 4) == masked(crc32c_bitwise(payload)));
    at += 12 + len + 4;
    long step = 0;
    for (const Field& f : fields(payload)) {
      if (f.number == 2) step = static_cast<long>(f.bits);
      if (f.number == 3) file_version = f.bytes;
      if (f.number == 5)
        for (const Field& v : fields(f.bytes)) {
          REQUIRE(v.number == 1);
          Scalar s{"", step, 0.0f};
          for (const Field& g : fields(v.bytes)) {
            if (g.number == 1) s.tag = g.bytes;
            if (g.number == 2) {
              const auto bits = static_cast<std::uint32_t>(g.bits);
              std::memcpy(&s.value, &bits, sizeof bits);
            }
          }
          out.push_back(s);
        }
    }
  }
  return out;
}

std::string only_file_in(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path());
  REQUIRE(files.size() == 1);
  return files.front().string();
}

}  // namespace

TEST_CASE("UpdateLog: a metric first reported later adds a column; checkpoint round trip",
          "[unit][updates]") {
  UpdateLog log;
  LearnerMetrics a, b;
  a.set("critic_loss", 1.5);
  b.set("critic_loss", 0.25);
  b.set("actor_loss", -3.0);  // TD3: the first delayed actor step
  log.add(10, 1, a);
  log.add(20, 2, b);
  REQUIRE(log.columns() == std::vector<std::string>{"critic_loss", "actor_loss"});
  CHECK(std::isnan(log.value(log.rows()[0], 1)));
  CHECK(log.value(log.rows()[1], 1) == -3.0);
  TensorStore store;
  log.save(store, "trainer.updates");
  UpdateLog back;
  back.load(store, "trainer.updates");
  REQUIRE(back.columns() == log.columns());
  REQUIRE(back.rows().size() == 2);
  CHECK(back.rows()[1].step == 20);
  CHECK(back.rows()[1].update == 2);
  CHECK(std::isnan(back.value(back.rows()[0], 1)));
  CHECK(back.value(back.rows()[1], 0) == 0.25);
  UpdateLog none;
  none.load(TensorStore(), "trainer.updates");  // a checkpoint from before the log
  CHECK(none.rows().empty());
}

TEST_CASE("updates.csv: PPO's quantities per update, every N-th with train.updates_every",
          "[unit][updates]") {
  test::TempDir tmp("updates");
  REQUIRE(run(tiny_ppo(256), tmp.str() + "/all").status == "ok");
  const CsvTable t = read_csv_file(tmp.str() + "/all/seed0/updates.csv");
  for (const char* c :
       {"steps", "update", "policy_loss", "value_loss", "entropy", "approx_kl", "clip_fraction",
        "explained_variance", "std", "grad_norm", "learning_rate", "clip_range", "n_updates"}) {
    INFO(c);
    CHECK(std::find(t.header.begin(), t.header.end(), c) != t.header.end());
  }
  REQUIRE(t.rows.size() == 8);  // 256 steps / rollouts of 32
  CHECK(t.rows[0][0] == "32");
  CHECK(t.rows[7][0] == "256");
  CHECK(t.rows[7][1] == "8");
  REQUIRE(run(tiny_ppo(256, "  updates_every: 3\n"), tmp.str() + "/third").status == "ok");
  const CsvTable third = read_csv_file(tmp.str() + "/third/seed0/updates.csv");
  REQUIRE(third.rows.size() == 3);  // updates 1, 4, 7
  CHECK(third.rows[1][1] == "4");
  CHECK(third.rows[1] == t.rows[3]);  // the same values, thinned
}

TEST_CASE("updates.csv: interrupted mid-run and resumed, the same bytes", "[unit][updates]") {
  test::TempDir tmp("updates_resume");
  const Scenario s = tiny_ppo(256, "  checkpoint_every: 100\n");
  REQUIRE(run(s, tmp.str() + "/ref").status == "ok");
  REQUIRE(run(s, tmp.str() + "/cut", 0, nullptr, "", 120).status == "interrupted");
  REQUIRE(run(s, tmp.str() + "/cut", 0, nullptr, "", 0, true).status == "ok");
  const std::string ref = test::read_file(tmp.str() + "/ref/seed0/updates.csv");
  CHECK(ref.size() > 100);
  CHECK(test::read_file(tmp.str() + "/cut/seed0/updates.csv") == ref);
}

TEST_CASE("a run that ends without any update says so", "[unit][updates]") {
  test::TempDir tmp("updates_none");
  std::ostringstream log;
  REQUIRE(run(tiny_ppo(20), tmp.str(), 0, &log).status == "ok");  // one rollout is 32 steps
  CHECK_THAT(log.str(), Catch::Contains("made no update in 20 steps"));
  CHECK_THAT(test::read_file(tmp.str() + "/seed0/run.log"), Catch::Contains("made no update"));
  CHECK(read_csv_file(tmp.str() + "/seed0/updates.csv").rows.empty());
  CHECK_THAT(build_report_html(tmp.str()), Catch::Contains("No update was made"));
}

TEST_CASE("tensorboard: CRC-32C of the check string, and the event file decodes",
          "[unit][updates][tensorboard]") {
  CHECK(tensorboard::crc32c("123456789") == 0xe3069283u);  // the CRC-32C check value
  CHECK(crc32c_bitwise("123456789") == 0xe3069283u);

  test::TempDir tmp("tensorboard");
  REQUIRE(run(tiny_ppo(256), tmp.str() + "/run", 0, nullptr, tmp.str() + "/tb").status == "ok");
  const std::string path = only_file_in(tmp / "tb" / "seed0");
  CHECK_THAT(path, Catch::Contains("events.out.tfevents."));
  std::string version;
  const std::vector<Scalar> scalars = read_events(path, version);
  CHECK(version == "brain.Event:2");
  // Every recorded update's quantities under SB3's tags, as float, at its step.
  const CsvTable t = read_csv_file(tmp.str() + "/run/seed0/updates.csv");
  std::map<std::pair<std::string, long>, float> seen;
  for (const auto& s : scalars) seen[{s.tag, s.step}] = s.value;
  long checked = 0;
  for (const auto& row : t.rows)
    for (std::size_t c = 2; c < t.header.size(); ++c) {
      const std::string tag =
          t.header[c] == "policy_loss" ? "train/policy_gradient_loss" : "train/" + t.header[c];
      const auto it = seen.find({tag, std::stol(row[0])});
      INFO(tag << " at step " << row[0]);
      REQUIRE(it != seen.end());
      CHECK(it->second == static_cast<float>(std::stod(row[c])));
      ++checked;
    }
  CHECK(checked == 8 * 11);
  // The evaluations (at 128 and 256) and the training return.
  CHECK(seen.count({"eval/mean_reward", 128}) == 1);
  CHECK(seen.count({"eval/mean_reward", 256}) == 1);
  const CsvTable ev = read_csv_file(tmp.str() + "/run/seed0/evals.csv");
  CHECK(seen.at({"eval/mean_reward", 256}) == static_cast<float>(std::stod(ev.rows[1][1])));
  CHECK(seen.count({"rollout/ep_rew_mean", 256}) == 1);  // episodes of 100 steps ended by then

  // An unwritable --tensorboard is bad input: exit 2, and no trial directory is left.
  const std::string yaml = std::string("name: tiny-ppo\n") + test::kTinyPendulumYaml +
                           "learner: {type: ppo, n_steps: 32}\ntrain: {steps: 64}\n";
  test::write_text(tmp.str() + "/tiny.yaml", yaml);
  std::string out;
  CHECK(test::run_rlx("train " + tmp.str() + "/tiny.yaml --out " + tmp.str() +
                          "/bad --tensorboard /proc/rlx_no_such_dir",
                      out) == 2);
  CHECK_THAT(out, Catch::Contains("/proc/rlx_no_such_dir"));
  CHECK_FALSE(fs::exists(tmp / "bad" / "seed0"));
}

TEST_CASE("rlx sweep --tensorboard: every trial's events under DIR/trials/<setting>/seed<k>",
          "[updates][tensorboard][sweep]") {
  test::TempDir tmp("tensorboard_sweep");
  std::string out;
  REQUIRE(test::run_rlx("sweep " + std::string(RLX_SOURCE_DIR) +
                            "/scenarios/ci/golden_grid.yaml --quiet --jobs 2 --out " + tmp.str() +
                            "/sweep --tensorboard " + tmp.str() + "/tb",
                        out) == 0);
  long files = 0;
  for (const auto& setting : fs::directory_iterator(tmp / "sweep" / "trials"))
    for (const auto& seed : fs::directory_iterator(setting.path())) {
      const fs::path events =
          tmp / "tb" / "trials" / setting.path().filename() / seed.path().filename();
      INFO(events);
      std::string version;
      const std::vector<Scalar> scalars = read_events(only_file_in(events), version);
      CHECK(version == "brain.Event:2");
      CHECK_FALSE(scalars.empty());
      ++files;
    }
  CHECK(files == 6);  // 2 settings x 3 seeds

  // An unwritable --tensorboard is bad input: exit 2, and the sweep writes nothing.
  CHECK(test::run_rlx("sweep " + std::string(RLX_SOURCE_DIR) +
                          "/scenarios/ci/golden_grid.yaml --quiet --out " + tmp.str() +
                          "/bad --tensorboard /proc/rlx_no_such_dir",
                      out) == 2);
  CHECK_THAT(out, Catch::Contains("/proc/rlx_no_such_dir"));
  CHECK_FALSE(fs::exists(tmp / "bad"));
}

TEST_CASE("rlx plot updates: one panel per quantity, one line per seed", "[unit][updates][plot]") {
  test::TempDir tmp("updates_plot");
  const Scenario s = tiny_ppo(128);
  REQUIRE(run(s, tmp.str(), 0).status == "ok");
  REQUIRE(run(s, tmp.str(), 1).status == "ok");
  const std::vector<std::string> q = update_quantities(tmp.str());
  CHECK(std::find(q.begin(), q.end(), "approx_kl") != q.end());
  CHECK(std::find(q.begin(), q.end(), "n_updates") == q.end());  // a counter, not drawn
  const Figure f = update_figure(tmp.str(), {}, "t");
  REQUIRE(f.panels.size() == q.size());
  for (const auto& p : f.panels) {
    REQUIRE(p.series.size() == 2);
    CHECK(p.series[0].label == "seed0");
    CHECK(p.series[1].label == "seed1");
    CHECK(p.series[0].x == std::vector<double>{32, 64, 96, 128});
  }
  const Figure kl = update_figure(tmp.str(), {"approx_kl", "std"}, "t");
  REQUIRE(kl.panels.size() == 2);
  CHECK(kl.panels[1].title == "std");
  CHECK_THROWS_WITH(update_figure(tmp.str(), {"kl"}, "t"),
                    Catch::Contains("no such column") && Catch::Contains("approx_kl"));
  CHECK_THAT(build_report_html(tmp.str()), Catch::Contains("id=\"plot-updates\""));

  std::string out;
  CHECK(test::run_rlx(
            "plot updates " + tmp.str() + " --quantity std,entropy --out " + tmp.str() + "/u.svg",
            out) == 0);
  CHECK(fs::file_size(tmp / "u.svg") > 1000);
  CHECK(test::run_rlx(
            "plot updates " + tmp.str() + " --quantity nope --out " + tmp.str() + "/v.svg", out) ==
        2);
  CHECK_THAT(out, Catch::Contains("no such column"));
  CHECK_FALSE(fs::exists(tmp / "v.svg"));
}
