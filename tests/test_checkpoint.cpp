// Checkpoints: the safetensors container, corruption detection, and a trainer that is
// stopped, saved, loaded and continued ends bit for bit where an uninterrupted one does.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io/safetensors.hpp"
#include "core/learn/trainer.hpp"
#include "scenarios/build_env.hpp"
#include "tests/cli_helpers.hpp"

using namespace rlx;

namespace {

// A small learner whose actions and updates consume randomness, so a resume that lost any
// state (weights, RNG, env mid-episode) would show.
class NoisyLinearLearner final : public Learner {
 public:
  NoisyLinearLearner(int obs_dim, int act_dim) : w_(Eigen::MatrixXf::Zero(act_dim, obs_dim)) {}
  void act(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& a) override {
    a = w_ * obs;
    for (int i = 0; i < a.size(); ++i)
      a.data()[i] = std::tanh(a.data()[i] + 0.3f * static_cast<float>(rng.normal()));
  }
  void act_greedy(const Eigen::MatrixXf& obs, Eigen::MatrixXf& a) override {
    a = (w_ * obs).array().tanh();
  }
  void observe(const TransitionBatch& b) override {
    last_ = (*b.rewards)(0);
    obs_ = *b.obs;
    act_ = *b.actions;
  }
  bool update(Rng& rng, LearnerMetrics& m) override {
    w_ += 1e-3f * last_ * act_ * obs_.transpose();
    w_(0, 0) += 1e-4f * static_cast<float>(rng.uniform(-1, 1));
    m.set("w00", w_(0, 0));
    return true;
  }
  void visit_state(StateVisitor& v) override {
    v.f32("policy.w", w_.data(), {w_.rows(), w_.cols()});
  }
  std::string name() const override { return "noisy_linear"; }

 private:
  Eigen::MatrixXf w_, obs_, act_;
  float last_ = 0;
};

Scenario balance(const std::vector<std::string>& sets = {}) {
  return load_scenario(std::string(RLX_SOURCE_DIR) + "/scenarios/cartpole/balance.yaml", sets);
}

std::vector<std::unique_ptr<Env>> envs_of(const Scenario& s, int n) {
  std::vector<std::unique_ptr<Env>> v;
  for (int i = 0; i < n; ++i) v.push_back(make_env(s));
  return v;
}

}  // namespace

TEST_CASE("safetensors round trip keeps dtypes, shapes, bytes and metadata", "[unit][checkpoint]") {
  TensorStore s;
  const float f[6] = {1, 2, 3, 4, 5, 6.5f};
  s.put_f32("actor.w", f, {2, 3});
  s.put_scalar("alpha", 0.25);
  s.put_int("step", 1234567890123);
  s.metadata()["rlx.scenario"] = "name: x\n";
  const std::string bytes = serialize_safetensors(s);
  // Layout: 8-byte header length, then JSON, data 8-byte aligned.
  std::uint64_t n = 0;
  std::memcpy(&n, bytes.data(), 8);
  CHECK((8 + n) % 8 == 0);
  CHECK(bytes[8] == '{');
  const TensorStore r = parse_safetensors(bytes, "mem");
  float g[6];
  r.get_f32("actor.w", g, 6);
  CHECK(std::memcmp(f, g, sizeof f) == 0);
  CHECK(r.at("actor.w").shape == std::vector<std::int64_t>{2, 3});
  CHECK(r.get_scalar("alpha") == 0.25);
  CHECK(r.get_int("step") == 1234567890123);
  CHECK(r.metadata().at("rlx.scenario") == "name: x\n");
  CHECK(serialize_safetensors(r) == bytes);  // deterministic
  CHECK_THROWS_WITH(r.get_vector_f64("actor.w"), Catch::Contains("dtype F32, expected F64"));
  CHECK_THROWS_WITH(r.get_scalar("beta"), Catch::Contains("no tensor 'beta'"));
}

TEST_CASE("truncated or corrupted checkpoints are refused with a clear error",
          "[unit][checkpoint]") {
  TensorStore s;
  std::vector<double> v(100, 1.5);
  s.put_vector("x", v);
  const std::string bytes = serialize_safetensors(s);
  CHECK_THROWS_WITH(parse_safetensors(bytes.substr(0, bytes.size() - 7), "c.safetensors"),
                    Catch::Contains("'c.safetensors' is not a valid rlx checkpoint"));
  CHECK_THROWS_WITH(parse_safetensors(bytes.substr(0, 5), "c"), Catch::Contains("truncated"));
  std::string flipped = bytes;
  flipped[flipped.size() - 3] ^= 0x10;
  CHECK_THROWS_WITH(parse_safetensors(flipped, "c"), Catch::Contains("checksum mismatch"));
  std::string bad_json = bytes;
  bad_json[9] = '#';
  CHECK_THROWS_AS(parse_safetensors(bad_json, "c"), CheckpointError);
  CHECK_THROWS_WITH(load_safetensors("/nonexistent/ck.safetensors"),
                    Catch::Contains("cannot open"));
}

TEST_CASE("env state round trip continues an episode bit for bit", "[unit][checkpoint]") {
  const Scenario s = balance();
  auto a = make_env(s), b = make_env(s);
  Rng ra(3), rb(0);
  std::vector<double> oa(6), ob(6);
  a->reset(ra, oa.data());
  const double u = 0.3;
  for (int k = 0; k < 17; ++k) a->step(&u, ra, oa.data());
  b->reset(rb, ob.data());
  b->load_state(a->save_state());
  rb = ra;
  for (int k = 0; k < 20; ++k) {
    const StepResult x = a->step(&u, ra, oa.data()), y = b->step(&u, rb, ob.data());
    CHECK(x.reward == y.reward);
    CHECK(oa == ob);
  }
  CHECK(a->state() == b->state());
}

namespace {

// The learner's and trainer's saved state at the end of training `s` (2 envs, trainer seed
// 11), straight through or stopped after 1234 steps (mid-episode), saved, loaded and continued.
std::string trained_state(const Scenario& s, bool interrupt) {
  const int obs_dim = make_env(s)->obs_dim();
  auto learner = std::make_unique<NoisyLinearLearner>(obs_dim, 1);
  auto trainer = std::make_unique<Trainer>(envs_of(s, 2), make_env(s), *learner, s.train, 11);
  if (interrupt) {
    trainer->run_for(1234);  // mid-episode
    TensorStore store;
    learner->save(store);
    trainer->save(store);
    const TensorStore loaded = parse_safetensors(serialize_safetensors(store), "mem");
    learner = std::make_unique<NoisyLinearLearner>(obs_dim, 1);
    trainer = std::make_unique<Trainer>(envs_of(s, 2), make_env(s), *learner, s.train, 11);
    learner->load(loaded);
    trainer->load(loaded);
  }
  while (!trainer->finished()) trainer->run_for(500);
  TensorStore out;
  learner->save(out);
  trainer->save(out);
  return serialize_safetensors(out);
}

}  // namespace

TEST_CASE("a trainer stopped, saved and resumed ends where an uninterrupted one does",
          "[unit][checkpoint]") {
  const Scenario s = balance(
      {"train.steps=3000", "train.eval.every=1000", "train.eval.episodes=2", "train.n_envs=2"});
  const std::string straight = trained_state(s, false), resumed = trained_state(s, true);
  CHECK(straight == resumed);
  // Evaluations at 1000, 2000 and 3000 steps.
  const TensorStore st = parse_safetensors(straight, "mem");
  CHECK(st.at("trainer.evals").shape[0] == 3);
  CHECK(st.get_int("trainer.step") == 3000);
}

TEST_CASE("run_for's time bound stops after one lockstep step and changes no result",
          "[unit][checkpoint]") {
  const Scenario s = balance(
      {"train.steps=3000", "train.eval.every=1000", "train.eval.episodes=2", "train.n_envs=2"});
  const int obs_dim = make_env(s)->obs_dim();
  NoisyLinearLearner timed_learner(obs_dim, 1), plain_learner(obs_dim, 1);
  Trainer timed(envs_of(s, 2), make_env(s), timed_learner, s.train, 11);
  Trainer plain(envs_of(s, 2), make_env(s), plain_learner, s.train, 11);
  timed.run_for(1000, 0.0);  // a zero time bound: exactly one lockstep step of the 2 envs
  CHECK(timed.step() == 2);
  while (!timed.finished()) timed.run_for(1000, 0.0);
  while (!plain.finished()) plain.run_for(1000);
  TensorStore a, b;
  timed_learner.save(a);
  timed.save(a);
  plain_learner.save(b);
  plain.save(b);
  CHECK(serialize_safetensors(a) == serialize_safetensors(b));
}

TEST_CASE("a resumed trainer continues drawn disturbances and held or frozen samples bit for bit",
          "[unit][checkpoint][disturbances]") {
  // Episodes of 100 steps, so the interruption at 1234 falls after the push (step 25) and
  // inside the freeze window (steps 30 .. 40) of an episode.
  const Scenario s = load_scenario(
      std::string(RLX_SOURCE_DIR) + "/scenarios/pendulum/push.yaml",
      {"train.steps=3000", "train.eval.every=1000", "train.eval.episodes=2", "train.n_envs=2",
       "env.max_steps=100", "env.terminate_if=[]",
       "env.sensors=[{type: drop, variable: theta, probability: 0.3}, {type: freeze, variable: "
       "omega, from: 0.6, until: 0.8}]",
       "env.disturbances=[{type: impulse, variable: omega, at: 0.5, value: \"uniform(-1, 1)\"}, "
       "{type: input, input: u, value: \"normal(0, 0.5)\"}]"});
  CHECK(trained_state(s, false) == trained_state(s, true));
}

namespace {

int sh(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("rlx train killed mid-run and resumed ends byte for byte like an uninterrupted run",
          "[unit][checkpoint][cli]") {
  namespace fs = std::filesystem;
  const test::TempDir root("resume_test");
  const std::string train = std::string(RLX_BINARY) + " train " + RLX_SOURCE_DIR +
                            "/scenarios/pendulum/gym_sac.yaml --seed 0 --set train.steps=6000"
                            " --set train.checkpoint_every=1000 --set train.eval.every=2000"
                            " --set train.eval.episodes=2 --set learner.batch_size=64";
  REQUIRE(sh(train + " --out " + (root / "straight").string() + " >/dev/null 2>&1") == 0);

  // Start a second run and kill it (SIGKILL, no chance to clean up) once a checkpoint exists.
  const fs::path ck = root / "killed" / "seed0" / "checkpoint.safetensors";
  REQUIRE(sh(train + " --out " + (root / "killed").string() +
             " >/dev/null 2>&1 & pid=$!; "
             "for i in $(seq 1 2000); do [ -f " +
             ck.string() +
             " ] && break; sleep 0.005; done; "
             "kill -9 $pid; wait $pid; exit 0") == 0);
  REQUIRE(fs::exists(ck));
  const TensorStore partial = load_safetensors(ck.string());
  const long stopped_at = std::stol(partial.metadata().at("rlx.step"));
  INFO("killed after the checkpoint at step " << stopped_at);
  CHECK(stopped_at < 6000);

  REQUIRE(sh(train + " --out " + (root / "killed").string() + " --resume >/dev/null 2>&1") == 0);
  for (const std::string f :
       {"episodes.csv", "evals.csv", "checkpoint.safetensors", "config.yaml"}) {
    INFO(f);
    CHECK(slurp((root / "straight" / "seed0" / f).string()) ==
          slurp((root / "killed" / "seed0" / f).string()));
  }
  // A different scenario is refused for resume.
  CHECK(sh(train + " --set learner.gamma=0.9 --out " + (root / "killed").string() +
           " --resume >/dev/null 2>&1") == 2);
  // A corrupt checkpoint is a clear error, exit 2.
  {
    std::string bytes = slurp(ck.string());
    bytes.resize(bytes.size() / 2);
    std::ofstream(ck, std::ios::binary) << bytes;
  }
  CHECK(sh(std::string(RLX_BINARY) + " eval " + ck.string() + " >/dev/null 2>&1") == 2);
  CHECK(sh(train + " --out " + (root / "killed").string() + " --resume >/dev/null 2>&1") == 2);
}
