// One conformance test for every entry of learner_registry(), run through `rlx train`'s own
// trial runner (results/train/train_run: scenario text -> loader -> make_env / make_learner ->
// Trainer -> episodes.csv, evals.csv, checkpoint.safetensors), so a new learner is covered as
// soon as it is registered:
//  (a) act() and act_greedy() give act_dim x n actions: continuous entries in [-1, 1],
//      discrete ones integer indices in [0, n_actions);
//  (b) two trials of one seed write byte-identical episodes.csv, evals.csv and checkpoints;
//  (c) a trial interrupted part way (the CLI's Ctrl-C path, at TrainOptions::stop_after_step) and
//      continued with --resume ends with the same bytes as an uninterrupted one;
//  (d) a checkpoint loaded into a freshly built learner (other initial weights) acts, greedy
//      and exploratory, exactly as the learner that saved it, and saves the same bytes;
//  (e) updates.csv holds the learner's own quantities for at least one update (and (b), (c)
//      hold it to the same bytes across runs and across --resume).
// Every learner gets the same small setup, chosen only from what its spec declares: option
// names found in spec.params get small values (kSmallOptions), the plant follows
// spec.continuous_actions and n_envs spec.on_policy. A learner this setup cannot train (a new
// required option, a failing trial) makes its section FAIL, never skip.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/safetensors.hpp"
#include "learners/registry.hpp"
#include "results/train/train_run.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/scenario.hpp"
#include "tests/cli_helpers.hpp"
#include "tests/learner_harness.hpp"
#include "tests/tiny_scenarios.hpp"

using namespace rlx;
namespace fs = std::filesystem;

namespace {

// A small plant per action kind, with 100-step episodes, and its observation box: the range
// a tabular or RBF learner discretises and the observations (a) and (d) act on.
struct ConformancePlant {
  const char* yaml;  // plant, env and reward sections
  std::vector<const char*> low, high;
};

// Pendulum-v1's twin: |omega| <= 8.
const ConformancePlant kPendulum{test::kTinyPendulumYaml, {"-1", "-1", "-8"}, {"1", "1", "8"}};

// CartPole-v1's twin: the box is Barto et al.'s (x and angle limits).
const ConformancePlant kCartPole{
    test::kTinyCartPoleYaml, {"-2.4", "-3", "-0.21", "-3"}, {"2.4", "3", "0.21", "3"}};

// The budget: 600 env steps, evaluated (2 greedy episodes) at 200, 400 and 600, checkpoints at
// 250 and 500. The small options below make every learner update well before the
// interruption at kStopAt (learning_starts 64, rollouts of 32) and wrap its ring buffers
// (256 transitions) before it, so the resume crosses live buffers and optimiser state.
constexpr long kSteps = 600;
constexpr long kStopAt = 300;
constexpr int kEvals = 3;
constexpr std::uint64_t kSeed = 3;

// Option name -> small value, applied to every learner that declares the option. Sizes keep
// the trial fast; the rest make each learner's periodic work (updates, fits, solves, target
// copies) happen several times within the budget.
const std::vector<std::pair<const char*, const char*>> kSmallOptions = {
    {"hidden", "[16, 16]"},
    {"actor_hidden", "[16, 16]"},
    {"critic_hidden", "[16, 16]"},
    {"buffer_size", "256"},
    {"learning_starts", "64"},
    {"batch_size", "16"},
    {"n_steps", "32"},
    {"n_epochs", "2"},
    {"epochs", "2"},
    {"train_samples", "64"},
    {"memory_window", "128"},
    {"target_update_interval", "10"},
    {"samples_per_iteration", "100"},
    {"max_iterations", "3"},
    // hierarchical: the pendulum's (cos, sin, omega) read as (pitch, one joint, one rate).
    {"joint_obs", "[1]"},
    {"rate_obs", "[2]"},
    {"height_obs", "-1"},
    {"joint_low", "[-1]"},
    {"joint_high", "[1]"},
    {"goal_posture", "[0]"},
};

std::string list_of(const std::vector<const char*>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::string(v[i]);
  return s + "]";
}

std::string repeated(std::size_t n, const char* x) { return list_of(std::vector(n, x)); }

bool declares(const LearnerSpec& spec, const std::string& option) {
  for (const auto& p : spec.params)
    if (p.name == option) return true;
  return false;
}

// The `learner:` section: the small options the spec declares, and the discretisation a
// tabular (bins/low/high) or RBF (rbf_centres/rbf_low/rbf_high) learner needs, over the box.
std::string learner_yaml(const LearnerSpec& spec, const ConformancePlant& p) {
  std::string y = "learner:\n  type: " + spec.name + "\n";
  auto set = [&](const std::string& name, const std::string& value) {
    if (declares(spec, name)) y += "  " + name + ": " + value + "\n";
  };
  for (const auto& [name, value] : kSmallOptions) set(name, value);
  const std::size_t dims = p.low.size();
  set("bins", repeated(dims, "3"));
  set("low", list_of(p.low));
  set("high", list_of(p.high));
  set("rbf_centres", repeated(dims, "3"));
  set("rbf_low", list_of(p.low));
  set("rbf_high", list_of(p.high));
  return y;
}

const ConformancePlant& plant_for(const LearnerSpec& spec) {
  return spec.continuous_actions ? kPendulum : kCartPole;
}
int n_envs_for(const LearnerSpec& spec) { return spec.on_policy ? 2 : 1; }

Scenario conformance_scenario(const LearnerSpec& spec) {
  const ConformancePlant& p = plant_for(spec);
  const std::string text = "name: conformance-" + spec.name + "\n" + p.yaml +
                           learner_yaml(spec, p) + "train:\n  steps: " + std::to_string(kSteps) +
                           "\n  n_envs: " + std::to_string(n_envs_for(spec)) +
                           "\n  eval: {every: 200, episodes: 2}\n  checkpoint_every: 250\n";
  INFO("the conformance scenario:\n" << text);  // reported if the loader refuses it
  return load_scenario_text(text, "conformance-" + spec.name + ".yaml");
}

const std::vector<std::string> kDeterministicFiles = {"episodes.csv", "evals.csv", "updates.csv",
                                                      "checkpoint.safetensors", "config.yaml"};

// "" when equal; else where they first differ: the line of a text file, the tensor (or
// metadata) of a checkpoint, so a failure names what diverged instead of dumping bytes.
std::string file_difference(const std::string& name, const std::string& a, const std::string& b) {
  if (a == b) return "";
  if (name == "checkpoint.safetensors") {
    const TensorStore sa = parse_safetensors(a, "a"), sb = parse_safetensors(b, "b");
    const std::string d = test::store_difference(sa, sb);
    return d.empty() ? "metadata" : "tensor " + d;
  }
  std::size_t at = 0;
  while (at < a.size() && at < b.size() && a[at] == b[at]) ++at;
  const std::size_t begin = a.rfind('\n', at) == std::string::npos ? 0 : a.rfind('\n', at) + 1;
  auto line = [&](const std::string& t) { return t.substr(begin, t.find('\n', begin) - begin); };
  return "line \"" + line(a) + "\" vs \"" + line(b) + "\"";
}

void check_same_files(const std::string& dir_a, const std::string& dir_b) {
  for (const auto& f : kDeterministicFiles) {
    INFO(f << " of " << dir_a << " and " << dir_b);
    const std::string a = test::read_file(dir_a + "/" + f);
    CHECK_FALSE(a.empty());
    CHECK(file_difference(f, a, test::read_file(dir_b + "/" + f)) == "");
  }
}

long data_rows(const std::string& csv_path) {
  const std::string text = test::read_file(csv_path);
  long lines = 0;
  for (char c : text) lines += c == '\n' ? 1 : 0;
  return lines - 1;  // the header
}

// One trial of kSeed into `out`, interrupted as by Ctrl-C once it reaches `stop_at` steps
// (0: runs to the end); its log lines go to `log` (when given).
TrialOutcome trial(const Scenario& s, const fs::path& out, bool resume, long stop_at = 0,
                   std::ostream* log = nullptr) {
  TrainOptions opt;
  opt.out_dir = out.string();
  opt.resume = resume;
  opt.log = log;
  opt.stop_after_step = stop_at;
  return train_trial(s, kSeed, opt);
}

// Observations spread over the plant's box widened by half its size on each side, so a
// learner also acts on values its discretisation or normalisation clips.
Eigen::MatrixXf observation_batch(const ConformancePlant& p, int n) {
  Rng rng(99);
  const auto dims = static_cast<Eigen::Index>(p.low.size());
  Eigen::MatrixXf obs(dims, n);
  for (Eigen::Index i = 0; i < dims; ++i) {
    const double lo = std::atof(p.low[static_cast<std::size_t>(i)]);
    const double hi = std::atof(p.high[static_cast<std::size_t>(i)]);
    const double pad = (hi - lo) / 2;
    for (int j = 0; j < n; ++j) obs(i, j) = static_cast<float>(rng.uniform(lo - pad, hi + pad));
  }
  return obs;
}

// (a): one column per observation; entries in [-1, 1], or integer indices in [0, n_actions).
void check_action_shape(const Eigen::MatrixXf& a, const Eigen::MatrixXf& obs, const Env& env) {
  const int n_actions = env.n_discrete_actions();
  REQUIRE(a.rows() == (n_actions > 0 ? 1 : env.act_dim()));
  REQUIRE(a.cols() == obs.cols());
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      const float x = a(i, j);
      const bool ok = n_actions > 0
                          ? x == std::floor(x) && x >= 0 && x < static_cast<float>(n_actions)
                          : x >= -1.0f && x <= 1.0f;
      if (!ok) {  // the first offending entry only, with the observation it answered
        FAIL_CHECK("action (" << i << ", " << j << ") = " << x << " for the observation ["
                              << obs.col(j).transpose() << "]");
        return;
      }
    }
  SUCCEED();
}

// (a) on exploratory actions (one column per env, as the trainer calls act) and on greedy
// ones (one column, as evaluations call it, and a batch).
void check_actions(Learner& l, const Eigen::MatrixXf& batch, int n_envs, const Env& env) {
  Rng rng(5);
  Eigen::MatrixXf a;
  const Eigen::MatrixXf per_env = batch.leftCols(n_envs);
  l.act(per_env, rng, a);
  check_action_shape(a, per_env, env);
  const Eigen::MatrixXf one = batch.leftCols(1);
  l.act_greedy(one, a);
  check_action_shape(a, one, env);
  l.act_greedy(batch, a);
  check_action_shape(a, batch, env);
}

// (a) on a fresh and on the trained learner, and (d): the trained learner's state saved and
// loaded into a learner built from other initial weights acts and saves identically.
void check_checkpoint_round_trip(const Scenario& s, const LearnerSpec& spec,
                                 const std::string& checkpoint) {
  const ConformancePlant& p = plant_for(spec);
  const int n_envs = n_envs_for(spec);
  const auto env = make_env(s);
  const Eigen::MatrixXf batch = observation_batch(p, 16);
  Rng init_a(1), init_b(2);
  auto trained = make_learner(s, *env, n_envs, init_a);
  auto fresh = make_learner(s, *env, n_envs, init_b);
  REQUIRE(trained->name() == spec.name);
  {
    INFO("a freshly built learner");
    check_actions(*fresh, batch, n_envs, *env);
  }
  trained->load(load_safetensors(checkpoint));
  {
    INFO("the learner of the trial's final checkpoint");
    check_actions(*trained, batch, n_envs, *env);
  }
  TensorStore saved, resaved;
  trained->save(saved);
  fresh->load(saved);
  fresh->save(resaved);
  CHECK(test::store_difference(saved, resaved) == "");
  Eigen::MatrixXf a, b;
  trained->act_greedy(batch, a);
  fresh->act_greedy(batch, b);
  CHECK(a == b);
  // Exploration state (noise processes, schedules) travels too: same rng, same actions.
  Rng ra(8), rb(8);
  trained->act(batch.leftCols(n_envs), ra, a);
  fresh->act(batch.leftCols(n_envs), rb, b);
  CHECK(a == b);
}

// Returns the step at which (c) interrupted the trial.
long check_learner(const LearnerSpec& spec, const fs::path& root) {
  const Scenario s = conformance_scenario(spec);
  const std::string seed_dir = "seed" + std::to_string(kSeed);

  // (b) determinism: two uninterrupted trials of one seed.
  const TrialOutcome a = trial(s, root / "a", false);
  REQUIRE(a.status == "ok");
  REQUIRE(a.steps == kSteps);
  const TrialOutcome b = trial(s, root / "b", false);
  REQUIRE(b.status == "ok");
  check_same_files(a.dir, b.dir);
  CHECK(data_rows(a.dir + "/evals.csv") == kEvals);
  CHECK(data_rows(a.dir + "/episodes.csv") >= 1);
  // (e) the learner's insides as a series: steps, update, then at least one quantity.
  CHECK(data_rows(a.dir + "/updates.csv") >= 1);
  const std::string updates = test::read_file(a.dir + "/updates.csv");
  const std::string header = updates.substr(0, updates.find('\n'));
  CHECK_THAT(header, Catch::StartsWith("steps,update,"));

  // (c) interrupted past kStopAt (mid-episode, mid-rollout), resumed, same bytes.
  const TrialOutcome c = trial(s, root / "c", false, kStopAt);
  REQUIRE(c.status == "interrupted");
  const long stopped_at =
      std::stol(load_safetensors(c.dir + "/checkpoint.safetensors").metadata().at("rlx.step"));
  INFO("interrupted at step " << stopped_at);
  REQUIRE(stopped_at >= kStopAt);
  REQUIRE(stopped_at < kSteps);
  std::ostringstream resume_log;
  const TrialOutcome resumed = trial(s, root / "c", true, 0, &resume_log);
  REQUIRE(resumed.status == "ok");
  REQUIRE_FALSE(resumed.skipped);
  // It continued from the checkpoint (a trial that restarted from step 0 would match too).
  CHECK_THAT(resume_log.str(), Catch::Contains("resuming at step " + std::to_string(stopped_at)));
  check_same_files(a.dir, resumed.dir);

  // (a) and (d) on the final checkpoint.
  check_checkpoint_round_trip(s, spec, a.dir + "/checkpoint.safetensors");
  return stopped_at;
}

}  // namespace

TEST_CASE("Every registered learner conforms: action bounds, determinism, resume, checkpoints",
          "[unit][learners][conformance]") {
  const fs::path root =
      fs::temp_directory_path() / ("rlx_conformance_" + std::to_string(::getpid()));
  REQUIRE_FALSE(learner_registry().empty());
  for (const LearnerSpec& spec : learner_registry()) {
    DYNAMIC_SECTION("learner " << spec.name) {
      fs::remove_all(root / spec.name);
      long stopped_at = 0;
      const double seconds =
          test::seconds_of([&] { stopped_at = check_learner(spec, root / spec.name); });
      std::printf("conformance %s: %.2f s (resumed at step %ld)\n", spec.name.c_str(), seconds,
                  stopped_at);
      fs::remove_all(root / spec.name);
    }
  }
  fs::remove_all(root);
}
