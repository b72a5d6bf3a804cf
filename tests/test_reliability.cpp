// Issue 17: what a damaged sweep directory or checkpoint, an oversized scenario or a
// surprising option does to rlx. Each case failed (crashed, aborted, or was silently
// accepted) before its fix; now each is a clean refusal with exit 2 naming what is wrong,
// with nothing written.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/io/safetensors.hpp"
#include "results/checkpoint/checkpoint_format.hpp"
#include "results/train/resume_hint.hpp"
#include "tests/cli_helpers.hpp"

using namespace rlx;
using rlx::test::read_file;
using rlx::test::run_rlx;
using rlx::test::write_text;
namespace fs = std::filesystem;

namespace {

const std::string kSrc = RLX_SOURCE_DIR;
const std::string kGolden = kSrc + "/scenarios/ci/golden_grid.yaml";
const std::string kQLearning = kSrc + "/scenarios/cartpole/gym_q_learning.yaml";
// A short q_learning trial: one seed, two evaluations.
const std::string kShortTrain =
    " --set train.steps=2000 --set 'train.seeds=[0]' --set 'train.eval={every: 1000, "
    "episodes: 2}'";

// The bytes of a safetensors file with its JSON header replaced by `header`.
std::string with_header(const nlohmann::json& header, const std::string& file_bytes) {
  std::uint64_t old_n = 0;
  for (int i = 0; i < 8; ++i)
    old_n |= static_cast<std::uint64_t>(static_cast<unsigned char>(file_bytes[i])) << (8 * i);
  std::string json = header.dump();
  while ((8 + json.size()) % 8 != 0) json += ' ';
  std::string out(8, '\0');
  for (int i = 0; i < 8; ++i) out[i] = static_cast<char>((json.size() >> (8 * i)) & 0xff);
  return out + json + file_bytes.substr(8 + old_n);
}

nlohmann::json header_of(const std::string& file_bytes) {
  std::uint64_t n = 0;
  for (int i = 0; i < 8; ++i)
    n |= static_cast<std::uint64_t>(static_cast<unsigned char>(file_bytes[i])) << (8 * i);
  return nlohmann::json::parse(file_bytes.substr(8, n));
}

}  // namespace

TEST_CASE("merge refuses a shard whose sweep.json lists more settings than its grid",
          "[unit][reliability][sweep][cli]") {
  const test::TempDir tmp("test_rel_merge");
  const std::string& dir = tmp.str();
  std::string out;
  REQUIRE(run_rlx("sweep " + kGolden + " --shard 1/2 --out " + dir + "/s1 -q", out) == 0);
  REQUIRE(run_rlx("sweep " + kGolden + " --shard 2/2 --out " + dir + "/s2 -q", out) == 0);
  // Shard 2 claims the same grid (hash) but lists 200 more settings, and its results.csv
  // names a trial far past the grid's 6.
  nlohmann::json m = nlohmann::json::parse(read_file(dir + "/s2/sweep.json"));
  const std::size_t settings = m["settings"].size();
  for (int i = 0; i < 200; ++i) m["settings"].push_back(m["settings"].back());
  write_text(dir + "/s2/sweep.json", m.dump(2) + "\n");
  for (const char* f : {"results.csv", "timing.csv"}) {
    std::string text = read_file(dir + "/s2/" + f);
    const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
    text += "500" + last.substr(last.find(','));
    write_text(dir + "/s2/" + f, text);
  }
  REQUIRE(settings * m["seeds"].size() < 500);
  CHECK(run_rlx("merge " + dir + "/s1 " + dir + "/s2 --out " + dir + "/merged", out) == 2);
  CHECK_THAT(out, Catch::Contains(dir + "/s2/sweep.json") && Catch::Contains("settings"));
  CHECK_FALSE(fs::exists(dir + "/merged"));
  // The shard first: its trial 500 is not one of the first input's trials either way.
  CHECK(run_rlx("merge " + dir + "/s2 " + dir + "/s1 --out " + dir + "/merged", out) == 2);
  CHECK_FALSE(fs::exists(dir + "/merged"));

  // A sweep.json whose shard index is outside 1..count is no sweep manifest.
  nlohmann::json m1 = nlohmann::json::parse(read_file(dir + "/s1/sweep.json"));
  m1["shard"]["index"] = 0;
  write_text(dir + "/s1/sweep.json", m1.dump(2) + "\n");
  CHECK(run_rlx("sweep " + kGolden + " --shard 1/2 --out " + dir + "/s1 --resume -q", out) == 2);
  CHECK_THAT(out, Catch::Contains("shard 0/2"));
}

TEST_CASE("a changed byte of the checkpoint's JSON header is refused, naming the file",
          "[unit][reliability][checkpoint][cli]") {
  const test::TempDir tmp("test_rel_header");
  const std::string& dir = tmp.str();
  std::string out;
  REQUIRE(run_rlx("train " + kQLearning + kShortTrain + " --out " + dir + "/run -q", out) == 0);
  const std::string ckpt = dir + "/run/seed0/checkpoint.safetensors";
  REQUIRE(run_rlx("eval " + ckpt + " --episodes 2", out) == 0);
  std::string bytes = read_file(ckpt);
  const auto at = bytes.find("max_steps: 500");
  REQUIRE(at != std::string::npos);
  REQUIRE(at < 8 + header_of(bytes).dump().size());  // inside the header, the stored scenario
  bytes[at + 11] = '4';                              // max_steps: 400
  write_text(ckpt, bytes);
  CHECK(run_rlx("eval " + ckpt + " --episodes 2", out) == 2);
  CHECK_THAT(out, Catch::Contains(ckpt) && Catch::Contains("header checksum mismatch"));
  CHECK(run_rlx("simulate " + kQLearning + " --policy " + ckpt + " --steps 5", out) == 2);
  CHECK(run_rlx("train " + kQLearning + kShortTrain + " --out " + dir + "/run --resume -q", out) ==
        2);
  CHECK_THAT(out, Catch::Contains("header checksum mismatch"));
}

TEST_CASE("format 2 checkpoints (no header checksum) still load; format 3 ones must have it",
          "[unit][reliability][checkpoint]") {
  TensorStore store;
  store.put_scalar("w", 1.5);
  store.metadata()["rlx.scenario"] = "name: x\n";
  stamp_checkpoint_format(store);
  REQUIRE(kCheckpointFormat == 3);
  const std::string bytes = serialize_safetensors(store);
  nlohmann::json h = header_of(bytes);
  REQUIRE(h["__metadata__"].contains("rlx.header_crc32"));
  const TensorStore back = parse_safetensors(bytes, "c.safetensors");
  CHECK(back.metadata() == store.metadata());  // neither checksum key is in the store
  CHECK(back.get_scalar("w") == 1.5);

  h["__metadata__"].erase("rlx.header_crc32");
  CHECK_THROWS_WITH(parse_safetensors(with_header(h, bytes), "c.safetensors"),
                    Catch::Contains("c.safetensors") && Catch::Contains("rlx.header_crc32"));
  h["__metadata__"]["rlx.format"] = "2";  // what rlx wrote before format 3
  const TensorStore v2 = parse_safetensors(with_header(h, bytes), "c.safetensors");
  CHECK(checkpoint_format(v2, "c.safetensors") == 2);
  CHECK(v2.metadata().at("rlx.scenario") == "name: x\n");

  // A tensor whose shape wraps round the element count is refused, not read.
  nlohmann::json big = header_of(bytes);
  big["w"]["shape"] = {-1, -1};
  big["__metadata__"].erase("rlx.header_crc32");
  big["__metadata__"]["rlx.format"] = "2";
  CHECK_THROWS_WITH(parse_safetensors(with_header(big, bytes), "c.safetensors"),
                    Catch::Contains("tensor 'w' has dimension -1"));
}

TEST_CASE("a checkpoint tensor of the wrong shape is a checkpoint error naming it (exit 2)",
          "[unit][reliability][checkpoint][cli]") {
  const test::TempDir tmp("test_rel_tensor");
  const std::string& dir = tmp.str();
  std::string out;
  REQUIRE(run_rlx("train " + kQLearning + kShortTrain + " --out " + dir + "/run -q", out) == 0);
  const std::string ckpt = dir + "/run/seed0/checkpoint.safetensors";
  TensorStore store = load_safetensors(ckpt);
  std::string name;
  for (const auto& [n, t] : store.tensors())
    if (n.rfind("trainer.", 0) != 0 && t.dtype == Tensor::DType::F64 && t.shape.size() == 2)
      name = n;
  REQUIRE_FALSE(name.empty());
  store.tensors()[name].shape = {1};
  store.tensors()[name].bytes.resize(8);
  save_safetensors(ckpt, store);  // valid checksums, wrong content
  CHECK(run_rlx("train " + kQLearning + kShortTrain + " --out " + dir + "/run --resume -q", out) ==
        2);
  CHECK_THAT(out, Catch::Contains(ckpt) && Catch::Contains(name));
  CHECK(run_rlx("eval " + ckpt, out) == 2);
  CHECK_THAT(out, Catch::Contains(ckpt) && Catch::Contains(name));
}

TEST_CASE("sizes too large to build are refused with the key and the limit (exit 2)",
          "[unit][reliability][cli]") {
  std::string out;
  // A network of 4e10 weights (bad_alloc before).
  CHECK(run_rlx("validate " + kSrc +
                    "/scenarios/pendulum/gym_sac.yaml --set "
                    "'learner.hidden=[200000, 200000]'",
                out) == 2);
  CHECK_THAT(out, Catch::Contains("learner.hidden") && Catch::Contains("2.5e+07"));
  // 1e12 cells: an uncaught std::invalid_argument aborted rlx train before.
  const std::string never = (fs::temp_directory_path() / "rlx_rel_never_written").string();
  for (const std::string& cmd :
       std::vector<std::string>{"validate ", "train --out " + never + " "}) {
    CHECK(run_rlx(cmd + kQLearning + " --set 'learner.bins=[1000, 1000, 1000, 1000]'", out) == 2);
    CHECK_THAT(out, Catch::Contains("learner.bins") && Catch::Contains("1e8"));
  }
  CHECK_FALSE(fs::exists(fs::temp_directory_path() / "rlx_rel_never_written"));
  // A directory as the scenario file.
  const test::TempDir tmp("test_rel_dir");
  CHECK(run_rlx("validate " + tmp.str(), out) == 2);
  CHECK_THAT(out, Catch::Contains(tmp.str()) && Catch::Contains("is a directory"));
  // A --set index of 2^64 (std::out_of_range from stoul before).
  CHECK(run_rlx("validate " + kQLearning + " --set 'env.observe[18446744073709551616]=x'", out) ==
        2);
  CHECK_THAT(out, Catch::Contains("env.observe[18446744073709551616]") &&
                      Catch::Contains("below 1000000"));
}

TEST_CASE("an infinite observation is named, with its step, not reported as divergence",
          "[unit][reliability][cli]") {
  const test::TempDir tmp("test_rel_obs");
  std::string text = read_file(kSrc + "/scenarios/cartpole/gym_dqn.yaml");
  const std::string observe = "observe: [x, x_dot, theta, theta_dot]";
  const auto at = text.find(observe);
  REQUIRE(at != std::string::npos);
  text.replace(at, observe.size(), "observe: [x, x_dot, theta, theta_dot, \"1/(x-x)\"]");
  const std::string scenario = tmp.str() + "/inf.yaml";
  write_text(scenario, text);
  std::string out;
  CHECK(run_rlx("train " + scenario + " --set train.steps=300 --out " + tmp.str() + "/run -q",
                out) != 0);
  CHECK_THAT(out, Catch::Contains("observation 1/(x-x) became non-finite (inf) at step 0"));
  CHECK_THAT(out, !Catch::Contains("diverged"));
}

TEST_CASE("simulate refuses a negative --steps", "[unit][reliability][cli]") {
  std::string out;
  CHECK(run_rlx("simulate " + kQLearning + " --steps -5", out) == 2);
  CHECK_THAT(out, Catch::Contains("--steps"));
}

TEST_CASE("the resume hint quotes every word for the shell", "[unit][reliability]") {
  CHECK(shell_quote("train.steps=2000") == "train.steps=2000");
  CHECK(shell_quote("train.eval={every: 10}") == "'train.eval={every: 10}'");
  CHECK(shell_quote("it's") == "'it'\\''s'");
  CHECK(shell_quote("") == "''");
  CHECK(resume_command("train", "a b.yaml", "runs", {"x=1", "y=[1, 2]"}, {"--seed", "3"}) ==
        "rlx train 'a b.yaml' --out runs --seed 3 --set x=1 --set 'y=[1, 2]' --resume");
}

TEST_CASE("the Ctrl-C hint of rlx train, pasted as it is, continues the run",
          "[unit][reliability][cli]") {
  const test::TempDir tmp("test_rel_hint");
  const std::string dir = tmp.str();
  const std::string err = dir + "/stderr.txt";
  // A run of a few seconds (it checkpoints every 60 steps), with --set values a shell must
  // see quoted.
  const std::vector<std::string> args = {"train", kSrc + "/scenarios/cartpole/gym_dqn.yaml",
                                         "--out", dir + "/run",
                                         "--set", "train.steps=6000",
                                         "--set", "train.eval={every: 6000, episodes: 1}",
                                         "--set", "train.seeds=[0]"};
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    std::vector<char*> argv{const_cast<char*>(RLX_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(RLX_BINARY, argv.data());
    ::_exit(127);
  }
  // The trial has started (its config.yaml is written after the handler is installed).
  while (!fs::exists(dir + "/run/seed0/run.log"))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 130);
  const std::string text = read_file(err);
  const std::string marker = "continue with rlx ";
  const auto at = text.find(marker);
  REQUIRE(at != std::string::npos);
  const std::size_t begin = at + marker.size() - 4;  // at "rlx "
  const std::string hint = text.substr(begin, text.find('\n', at) - begin);
  CHECK_THAT(hint, Catch::Contains("--set 'train.eval={every: 6000, episodes: 1}'"));
  CHECK_THAT(hint, Catch::EndsWith("--resume"));
  // Pasted literally (with this build's binary for "rlx"), it continues and finishes the run.
  std::string out;
  CHECK(run_rlx(hint.substr(4) + " -q", out) == 0);
  CHECK_THAT(out, Catch::Contains("seed 0: ok"));
}
