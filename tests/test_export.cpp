// `rlx export`: the exported policy acts as rlx does.
//  - Tiny policies are trained with `rlx train` (a few hundred steps), exported to C, compiled
//    with the system C compiler (cc -std=c99 -Wall -Wextra -Werror -pedantic) together with a
//    driver, and run on 1,000 pseudo-random observations; the plant inputs they give are
//    compared with rlx's own: the checkpoint loaded into a learner built as `rlx eval` builds
//    it, act_greedy one observation at a time, then Env::action_to_input and the input clip
//    (or env.actions[k] for a discrete set).
//  - The .npz is read back by a zip/npy parser written here and compared with the
//    checkpoint's tensors.
//  - Learner::policy_graph of every registered learner, run by run_policy_graph, reproduces its
//    act_greedy; the learners without a network say so and the export refuses them.
#include <zlib.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/safetensors.hpp"
#include "core/learn/policy_graph.hpp"
#include "learners/registry.hpp"
#include "results/checkpoint/checkpoint_format.hpp"
#include "results/export/policy_export.hpp"
#include "results/train/train_run.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/scenario.hpp"
#include "tests/cli_helpers.hpp"
#include "tests/learner_harness.hpp"
#include "tests/tiny_scenarios.hpp"

using namespace rlx;
namespace fs = std::filesystem;

namespace {

using test::kTinyCartPoleYaml;
using test::kTinyPendulumYaml;

int sh(const std::string& cmd) { return std::system(cmd.c_str()); }

// Trains `learner_yaml` (the learner: section) on `plant_yaml` for `steps` env steps with
// `rlx train` into dir/train and returns the checkpoint's path.
std::string train_tiny(const fs::path& dir, const std::string& name, const char* plant_yaml,
                       const std::string& learner_yaml, long steps, int n_envs = 1) {
  const fs::path scenario = dir / (name + ".yaml");
  std::ofstream(scenario) << "name: export-" << name << "\n"
                          << plant_yaml << learner_yaml << "train:\n  steps: " << steps
                          << "\n  n_envs: " << n_envs << "\n  seeds: [0]\n"
                          << "  eval: {every: " << steps << ", episodes: 1}\n";
  std::string out;
  const int rc =
      test::run_rlx("train " + scenario.string() + " -q --out " + (dir / "train").string(), out);
  INFO(out);
  REQUIRE(rc == 0);
  return (dir / "train" / "seed0" / "checkpoint.safetensors").string();
}

// Deterministic observations within plausible ranges: pendulum [cos, sin, omega] from a
// uniform angle and |omega| <= 8; cart-pole (x, x_dot, theta, theta_dot) in Barto's box.
std::vector<std::vector<float>> observations(bool cartpole, int n) {
  Rng rng(20261216);
  std::vector<std::vector<float>> out;
  for (int k = 0; k < n; ++k) {
    if (cartpole) {
      out.push_back(
          {static_cast<float>(rng.uniform(-2.4, 2.4)), static_cast<float>(rng.uniform(-3, 3)),
           static_cast<float>(rng.uniform(-0.21, 0.21)), static_cast<float>(rng.uniform(-3, 3))});
    } else {
      const double th = rng.uniform(-std::numbers::pi, std::numbers::pi);
      out.push_back({static_cast<float>(std::cos(th)), static_cast<float>(std::sin(th)),
                     static_cast<float>(rng.uniform(-8, 8))});
    }
  }
  return out;
}

// rlx's own plant inputs for each observation, independent of the export code.
std::vector<std::vector<double>> rlx_inputs(const std::string& checkpoint,
                                            const std::vector<std::vector<float>>& obs) {
  const TensorStore store = load_safetensors(checkpoint);
  const Scenario s = stored_scenario(store, checkpoint);
  auto env = make_env(s);
  Rng init(0);
  auto learner = make_learner(s, *env, s.train.n_envs, init);
  learner->load(store);
  const auto& inputs = env->plant().info().inputs;
  const bool discrete = env->n_discrete_actions() > 0;
  std::vector<std::vector<double>> out;
  Eigen::MatrixXf o(env->obs_dim(), 1), a;
  for (const auto& x : obs) {
    for (int i = 0; i < env->obs_dim(); ++i) o(i, 0) = x[static_cast<std::size_t>(i)];
    learner->act_greedy(o, a);  // one column, as run_greedy_episodes acts
    std::vector<double> u(inputs.size());
    if (discrete) {
      u = env->config().actions.at(static_cast<std::size_t>(a(0, 0)));
    } else {
      std::vector<double> act(inputs.size());
      for (std::size_t j = 0; j < act.size(); ++j) act[j] = a(static_cast<Eigen::Index>(j), 0);
      env->action_to_input(act.data(), u.data());
    }
    for (std::size_t j = 0; j < u.size(); ++j) u[j] = std::clamp(u[j], inputs[j].lo, inputs[j].hi);
    out.push_back(u);
  }
  return out;
}

// Exports `checkpoint` to C under `prefix`, compiles it with a driver that reads
// observations (hex floats) and prints rlx_policy's action, and returns its actions.
std::vector<std::vector<float>> c_actions(const fs::path& dir, const std::string& checkpoint,
                                          const std::string& prefix,
                                          const std::vector<std::vector<float>>& obs) {
  const fs::path out = dir / "c";
  std::string log;
  const int rc = test::run_rlx(
      "export " + checkpoint + " --format c --out " + out.string() + " --name " + prefix, log);
  INFO(log);
  REQUIRE(rc == 0);
  const std::string P = [&] {
    std::string s = prefix;
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
  }();
  std::ofstream(out / "driver.c") << "#include <stdio.h>\n#include \"" << prefix << ".h\"\n"
                                  << "int main(int argc, char** argv) {\n"
                                  << "  float obs[" << P << "_OBS_DIM], act[" << P
                                  << "_ACTION_DIM];\n"
                                  << "  int n, k, i;\n"
                                  << "  FILE* in = argc > 2 ? fopen(argv[1], \"r\") : NULL;\n"
                                  << "  FILE* out = argc > 2 ? fopen(argv[2], \"w\") : NULL;\n"
                                  << "  if (!in || !out || fscanf(in, \"%d\", &n) != 1) return 3;\n"
                                  << "  for (k = 0; k < n; ++k) {\n"
                                  << "    for (i = 0; i < " << P << "_OBS_DIM; ++i)\n"
                                  << "      if (fscanf(in, \"%a\", &obs[i]) != 1) return 4;\n"
                                  << "    " << prefix << "(obs, act);\n"
                                  << "    for (i = 0; i < " << P
                                  << "_ACTION_DIM; ++i) fprintf(out, \"%a \", act[i]);\n"
                                  << "    fprintf(out, \"\\n\");\n  }\n"
                                  << "  fclose(in);\n  return fclose(out) == 0 ? 0 : 5;\n}\n";
  const std::string exe = (out / "driver").string();
  const std::string compile = "cc -std=c99 -Wall -Wextra -Werror -pedantic -O2 " +
                              (out / (prefix + ".c")).string() + " " + (out / "driver.c").string() +
                              " -lm -o " + exe + " 2>" + (out / "cc.log").string();
  INFO(compile << "\n" << test::read_file((out / "cc.log").string()));
  REQUIRE(sh(compile) == 0);
  {
    std::ofstream f(out / "obs.txt");
    f << obs.size() << "\n";
    char buf[64];
    for (const auto& x : obs) {
      for (float v : x) {
        std::snprintf(buf, sizeof buf, "%a ", static_cast<double>(v));
        f << buf;
      }
      f << "\n";
    }
  }
  REQUIRE(sh(exe + " " + (out / "obs.txt").string() + " " + (out / "act.txt").string()) == 0);
  std::vector<std::vector<float>> acts;
  std::istringstream lines(test::read_file((out / "act.txt").string()));
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::vector<float> a;
    std::string w;
    while (words >> w) a.push_back(std::strtof(w.c_str(), nullptr));
    acts.push_back(a);
  }
  return acts;
}

// The C actions against rlx's inputs: |c - rlx| <= 1e-6 (1 + |rlx|) per entry; returns the
// largest absolute difference (printed: docs/export.md quotes it).
double check_c_matches_rlx(const std::string& label, const fs::path& dir,
                           const std::string& checkpoint, bool cartpole,
                           const std::string& prefix = "rlx_policy") {
  const auto obs = observations(cartpole, 1000);
  const auto want = rlx_inputs(checkpoint, obs);
  const auto got = c_actions(dir, checkpoint, prefix, obs);
  REQUIRE(got.size() == want.size());
  double max_diff = 0;
  int bad = 0;
  for (std::size_t k = 0; k < want.size(); ++k) {
    REQUIRE(got[k].size() == want[k].size());
    for (std::size_t j = 0; j < want[k].size(); ++j) {
      const double d = std::abs(static_cast<double>(got[k][j]) - want[k][j]);
      max_diff = std::max(max_diff, d);
      if (d > 1e-6 * (1.0 + std::abs(want[k][j]))) {
        if (bad++ < 5)
          UNSCOPED_INFO("obs " << k << " input " << j << ": C " << got[k][j] << ", rlx "
                               << want[k][j]);
      }
    }
  }
  CHECK(bad == 0);
  std::printf("export %s: max |C - rlx| over 1000 observations = %.3g\n", label.c_str(), max_diff);
  return max_diff;
}

}  // namespace

TEST_CASE("rlx export --format c: PPO with observation normalisation, clipped mean", "[export]") {
  test::TempDir dir("export_ppo");
  const std::string ckpt = train_tiny(dir, "ppo", kTinyPendulumYaml,
                                      "learner:\n  type: ppo\n  hidden: [16, 16]\n"
                                      "  n_steps: 64\n  batch_size: 32\n  n_epochs: 2\n"
                                      "  normalize_obs: true\n  learning_rate: 3e-3\n",
                                      512, 2);
  // The statistics moved away from their start (mean 0, var 1): the normalisation is live.
  const TensorStore st = load_safetensors(ckpt);
  CHECK(st.get_vector_f64("obs_rms.var")[2] > 2.0);
  check_c_matches_rlx("ppo normalize_obs", dir, ckpt, false);
}

TEST_CASE("rlx export --format c: DQN's argmax over Q picks env.actions", "[export]") {
  test::TempDir dir("export_dqn");
  const std::string ckpt = train_tiny(dir, "dqn", kTinyCartPoleYaml,
                                      "learner:\n  type: dqn\n  hidden: [16, 16]\n"
                                      "  learning_starts: 100\n  batch_size: 32\n"
                                      "  train_freq: 4\n  target_update_interval: 50\n"
                                      "  learning_rate: 3e-3\n",
                                      600);
  const auto obs = observations(true, 1000);
  const auto want = rlx_inputs(ckpt, obs);
  const auto got = c_actions(dir, ckpt, "rlx_policy", obs);
  REQUIRE(got.size() == want.size());
  int same = 0, left = 0;
  for (std::size_t k = 0; k < want.size(); ++k) {
    same += static_cast<double>(got[k].at(0)) == want[k].at(0) ? 1 : 0;  // exactly -10 or 10
    left += want[k][0] < 0 ? 1 : 0;
  }
  CHECK(same == 1000);
  CHECK(left > 0);  // both actions occur, so the argmax is exercised
  CHECK(left < 1000);
}

// The network policies on the pendulum: SAC's tanh(mean) scaled to the torque bound, TD3's tanh
// actor (under another --prefix), dqn_continuous's golden-section search, DDPG, a2c_meur's
// tanh(mean) and REINFORCE's tanh squash.
TEST_CASE("rlx export --format c: every continuous network policy acts as in rlx", "[export]") {
  test::TempDir dir("export_continuous");
  struct Case {
    const char* name;
    std::string learner;
    long steps;
    std::string prefix = "rlx_policy";
  };
  const std::vector<Case> cases = {
      {"sac",
       "learner:\n  type: sac\n  hidden: [16, 16]\n  learning_starts: 100\n  batch_size: 32\n",
       300},
      {"td3",
       "learner:\n  type: td3\n  hidden: [16, 16]\n  learning_starts: 100\n  batch_size: 32\n"
       "  policy_delay: 1\n",
       300, "td3_pendulum"},
      {"dqn_continuous",
       "learner:\n  type: dqn_continuous\n  hidden: [16, 16]\n  learning_starts: 64\n"
       "  batch_size: 32\n  epochs: 2\n  memory_window: 128\n",
       300},
      {"ddpg",
       "learner:\n  type: ddpg\n  hidden: [16, 16]\n  learning_starts: 100\n  batch_size: 32\n",
       300},
      {"a2c_meur",
       "learner:\n  type: a2c_meur\n  hidden: [16, 16]\n  train_samples: 64\n"
       "  batch_size: 32\n  n_epochs: 2\n",
       300},
      {"reinforce", "learner:\n  type: reinforce\n  hidden: [16, 16]\n  squash: tanh\n", 300},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const fs::path sub = dir / c.name;
    fs::create_directories(sub);
    check_c_matches_rlx(c.name, sub, train_tiny(sub, c.name, kTinyPendulumYaml, c.learner, c.steps),
                        false, c.prefix);
  }
}

TEST_CASE("rlx export writes the same bytes for the same checkpoint", "[export]") {
  test::TempDir dir("export_bytes");
  const std::string ckpt = train_tiny(dir, "a2c", kTinyPendulumYaml,
                                      "learner:\n  type: a2c\n  hidden: [8]\n"
                                      "  normalize_obs: true\n",
                                      100);
  std::string log;
  for (const char* sub : {"a", "b"}) {
    REQUIRE(test::run_rlx("export " + ckpt + " --out " + (dir / sub).string(), log) == 0);
    REQUIRE(test::run_rlx("export " + ckpt + " --format npz --out " + (dir / sub).string(), log) ==
            0);
  }
  for (const char* f : {"rlx_policy.h", "rlx_policy.c", "policy.npz"}) {
    INFO(f);
    const std::string a = test::read_file((dir / "a" / f).string());
    CHECK_FALSE(a.empty());
    CHECK(a == test::read_file((dir / "b" / f).string()));
  }
  // The C literals read back to the checkpoint's floats bit for bit (shortest round-trip text).
  const std::string src = test::read_file((dir / "a" / "rlx_policy.c").string());
  const TensorStore st = load_safetensors(ckpt);
  for (const char* layer : {"0", "1"}) {
    const std::string decl = std::string("rlx_policy_w") + layer + "[";
    const std::size_t begin = src.find('{', src.find(decl)), end = src.find('}', begin);
    std::vector<float> literals;
    std::istringstream in(src.substr(begin + 1, end - begin - 1));
    for (std::string w; std::getline(in, w, ',');)
      literals.push_back(std::strtof(w.c_str(), nullptr));
    const std::vector<float> want = st.get_vector_f32(std::string("actor.") + layer + ".weight");
    REQUIRE(literals.size() == want.size());
    CHECK(std::memcmp(literals.data(), want.data(), want.size() * sizeof(float)) == 0);
  }
}

namespace {

// A stored zip member, checked against its CRC-32.
std::map<std::string, std::string> read_zip(const std::string& z) {
  auto u16 = [&](std::size_t at) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(z.at(at))) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(z.at(at + 1))) << 8;
  };
  auto u32 = [&](std::size_t at) { return u16(at) | u16(at + 2) << 16; };
  std::map<std::string, std::string> out;
  std::size_t at = 0;
  while (u32(at) == 0x04034b50) {
    REQUIRE(u16(at + 8) == 0);  // stored
    const std::uint32_t crc = u32(at + 14), size = u32(at + 18);
    const std::uint32_t name_len = u16(at + 26), extra = u16(at + 28);
    const std::string name = z.substr(at + 30, name_len);
    const std::string data = z.substr(at + 30 + name_len + extra, size);
    CHECK(crc32(0L, reinterpret_cast<const Bytef*>(data.data()), static_cast<uInt>(data.size())) ==
          crc);
    out[name] = data;
    at += 30 + name_len + extra + size;
  }
  CHECK(u32(at) == 0x02014b50);  // the central directory follows the members
  return out;
}

struct Npy {
  std::string descr, shape, data;
};

Npy read_npy(const std::string& b) {
  REQUIRE(b.substr(0, 8) == std::string("\x93NUMPY\x01\x00", 8));
  const std::size_t len = static_cast<unsigned char>(b[8]) | static_cast<unsigned char>(b[9]) << 8;
  const std::string header = b.substr(10, len);
  CHECK((10 + len) % 64 == 0);
  CHECK(header.back() == '\n');
  auto field = [&](const std::string& key, char open, char close) {
    const std::size_t k = header.find("'" + key + "': ");
    REQUIRE(k != std::string::npos);
    const std::size_t s = header.find(open, k + key.size() + 3);
    return header.substr(s + 1, header.find(close, s + 1) - s - 1);
  };
  CHECK(field("fortran_order", ' ', ',') == "False");
  return {field("descr", '\'', '\''), field("shape", '(', ')'), b.substr(10 + len)};
}

std::string tensor_bytes(const Tensor& t) { return std::string(t.bytes.begin(), t.bytes.end()); }

std::string utf32_text(const std::string& data) {
  std::string s;
  for (std::size_t i = 0; i + 4 <= data.size(); i += 4)
    if (data[i] != 0) s += data[i];
  return s;
}

}  // namespace

TEST_CASE("rlx export --format npz holds the checkpoint's actor and statistics", "[export]") {
  test::TempDir dir("export_npz");
  const std::string ckpt = train_tiny(dir, "ppo", kTinyPendulumYaml,
                                      "learner:\n  type: ppo\n  hidden: [8, 8]\n  n_steps: 32\n"
                                      "  batch_size: 32\n  n_epochs: 1\n  normalize_obs: true\n",
                                      128, 2);
  std::string log;
  REQUIRE(test::run_rlx("export " + ckpt + " --format npz --out " + (dir / "npz").string(), log) ==
          0);
  const auto members = read_zip(test::read_file((dir / "npz" / "policy.npz").string()));
  const TensorStore st = load_safetensors(ckpt);
  for (const char* name : {"actor.0.weight", "actor.0.bias", "actor.1.weight", "actor.1.bias",
                           "actor.2.weight", "actor.2.bias", "obs_rms.mean", "obs_rms.var"}) {
    INFO(name);
    REQUIRE(members.count(std::string(name) + ".npy"));
    const Npy a = read_npy(members.at(std::string(name) + ".npy"));
    const Tensor& t = st.at(name);
    CHECK(a.descr == (t.dtype == Tensor::DType::F32 ? "<f4" : "<f8"));
    std::string shape;
    for (std::size_t i = 0; i < t.shape.size(); ++i)
      shape += std::to_string(t.shape[i]) + (t.shape.size() == 1      ? ","
                                             : i + 1 < t.shape.size() ? ", "
                                                                      : "");
    CHECK(a.shape == shape);
    CHECK(a.data == tensor_bytes(t));  // the same [out, in] row-major floats, bit for bit
  }
  CHECK(utf32_text(read_npy(members.at("head.npy")).data) == "clip");
  CHECK(utf32_text(read_npy(members.at("activations.npy")).data) == "tanhtanhlinear");
  const Npy lo = read_npy(members.at("input_lo.npy")), hi = read_npy(members.at("input_hi.npy"));
  double l = 0, h = 0;
  std::memcpy(&l, lo.data.data(), 8);
  std::memcpy(&h, hi.data.data(), 8);
  CHECK(l == -2.0);  // pendulum_gym's torque bound
  CHECK(h == 2.0);
  double clip = 0;
  std::memcpy(&clip, read_npy(members.at("clip_obs.npy")).data.data(), 8);
  CHECK(clip == 10.0);
}

TEST_CASE("every network learner's policy_graph reproduces its act_greedy", "[export]") {
  std::vector<std::string> with_graph;
  for (const LearnerSpec& spec : learner_registry()) {
    INFO(spec.name);
    LearnerContext ctx;
    const bool discrete = !spec.continuous_actions;
    ctx.obs_dim = discrete ? 4 : 3;
    ctx.act_dim = 1;
    ctx.n_actions = discrete ? 2 : 0;
    ctx.total_steps = 1000;
    ctx.dt = 0.05f;
    auto declares = [&](const std::string& n) {
      for (const auto& p : spec.params)
        if (p.name == n) return true;
      return false;
    };
    test::Values v;
    const std::string box_lo = discrete ? "[-2.4, -3, -0.21, -3]" : "[-1, -1, -8]";
    const std::string box_hi = discrete ? "[2.4, 3, 0.21, 3]" : "[1, 1, 8]";
    const std::string bins = discrete ? "[3, 3, 3, 3]" : "[3, 3, 3]";
    for (const auto& [k, val] :
         std::vector<std::pair<std::string, std::string>>{{"hidden", "[8, 8]"},
                                                          {"bins", bins},
                                                          {"low", box_lo},
                                                          {"high", box_hi},
                                                          {"rbf_centres", bins},
                                                          {"rbf_low", box_lo},
                                                          {"rbf_high", box_hi},
                                                          // hierarchical's layout
                                                          {"joint_obs", "[1]"},
                                                          {"rate_obs", "[2]"},
                                                          {"height_obs", "-1"},
                                                          {"joint_low", "[-1]"},
                                                          {"joint_high", "[1]"},
                                                          {"goal_posture", "[0]"}})
      if (declares(k)) v.emplace_back(k, val);
    if (declares("normalize_obs")) v.emplace_back("normalize_obs", "true");
    auto learner = test::build_learner(spec.name, v, ctx, 5);
    if (declares("normalize_obs")) {
      // Statistics away from their start (mean 0, var 1), so the normalisation and its clip
      // at 10 both act on observations in [-3, 3].
      TensorStore st;
      learner->save(st);
      const std::vector<double> mean{0.5, -0.25, 2.0, 1.0}, var{0.01, 4.0, 0.3, 2.5};
      st.put_f64("obs_rms.mean", mean.data(), {ctx.obs_dim});
      st.put_f64("obs_rms.var", var.data(), {ctx.obs_dim});
      learner->load(st);
    }
    const auto g = learner->policy_graph();
    if (!g) continue;
    with_graph.push_back(spec.name);
    CHECK(g->obs_dim() == ctx.obs_dim);
    Rng rng(9);
    Eigen::MatrixXf o(ctx.obs_dim, 1), a;
    double max_diff = 0;
    for (int k = 0; k < 200; ++k) {
      for (int i = 0; i < ctx.obs_dim; ++i) o(i, 0) = static_cast<float>(rng.uniform(-3, 3));
      learner->act_greedy(o, a);
      float mine[4] = {};
      run_policy_graph(*g, o.data(), mine);
      for (int j = 0; j < g->action_dim(); ++j)
        max_diff = std::max(max_diff, static_cast<double>(std::abs(mine[j] - a(j, 0))));
    }
    CHECK(max_diff <= 1e-6);
  }
  // The list the export's error message gives is the learners that have a graph.
  std::string names;
  for (const auto& n : with_graph) names += (names.empty() ? "" : ", ") + n;
  CHECK(names == exportable_learners());
}

TEST_CASE("rlx export refuses a learner without a network and a bad checkpoint, writing nothing",
          "[export]") {
  test::TempDir dir("export_errors");
  const std::string ckpt = train_tiny(dir, "q", kTinyCartPoleYaml,
                                      "learner:\n  type: q_learning\n  bins: [3, 3, 3, 3]\n"
                                      "  low: [-2.4, -3, -0.21, -3]\n  high: [2.4, 3, 0.21, 3]\n",
                                      100);
  std::string log;
  CHECK(test::run_rlx("export " + ckpt + " --out " + (dir / "q").string(), log) == 2);
  CHECK(log.find("learner 'q_learning'") != std::string::npos);
  CHECK(log.find("has no network policy to export; exportable: a2c") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "q"));

  CHECK(test::run_rlx(
            "export " + (dir / "missing.safetensors").string() + " --out " + (dir / "m").string(),
            log) == 2);
  CHECK(log.find("missing.safetensors") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "m"));

  std::ofstream(dir / "corrupt.safetensors") << "not a checkpoint";
  CHECK(test::run_rlx("export " + (dir / "corrupt.safetensors").string() + " --format npz --out " +
                          (dir / "x").string(),
                      log) == 2);
  CHECK_FALSE(fs::exists(dir / "x"));

  CHECK(test::run_rlx("export " + ckpt + " --name 9lives --out " + (dir / "n").string(), log) == 2);
  CHECK(log.find("not a C identifier") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "n"));
}
