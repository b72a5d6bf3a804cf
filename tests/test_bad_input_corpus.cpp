// Issue 16's bad-input corpus, generated here (nothing large is committed): malformed YAML,
// alias bombs, deep nesting, out-of-range and non-finite numbers, binary garbage, a 50 MB
// file, a 10k-character formula, ragged CSVs and damaged checkpoints. Each input must give
// exit 2 with a message naming the file (and the line where there is one), write nothing
// into --out, and stay within 1 GiB of address space (RLIMIT_AS through `ulimit -v`) and a
// generous time limit (a hang guard, not a performance assertion).
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;
using rlx::test::read_file;

namespace {

const std::string kSrc = RLX_SOURCE_DIR;
const std::string kQ = kSrc + "/scenarios/cartpole/gym_q_learning.yaml";

struct Result {
  int code = -1;
  std::string output;
};

// `rlx ARGS` under a 1 GiB address-space limit (not under ASan) and a 20 s timeout.
Result run_bounded(const std::string& args) {
  const std::string limit = rlx::test::ulimit_prefix(1048576);
  const std::string cmd = "sh -c '" + limit + "exec timeout 20 \"$0\" \"$@\"' " +
                          std::string(RLX_BINARY) + " " + args + " 2>&1";
  Result r;
  const int status = rlx::test::run_shell(cmd, r.output);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// The gym_q_learning scenario with `from` replaced by `to` (which must be there).
std::string edited(const std::string& from, const std::string& to) {
  std::string text = read_file(kQ);
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

struct Case {
  std::string name;   // file name in the corpus directory
  std::string bytes;  // its content
  int line = 0;       // the line the message must name (0: none)
};

std::vector<Case> scenario_cases() {
  std::vector<Case> c;
  c.push_back({"malformed.yaml", "name: x\nplant: {type: cartpole_gym\nenv: [1, 2\n", 3});
  c.push_back({"tabs.yaml", "name: x\n\tplant: 1\n", 2});
  std::string bomb = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char k = 'b'; k <= 'k'; ++k) {
    const char p = static_cast<char>(k - 1);
    bomb += std::string(1, k) + ": &" + k + " [";
    for (int i = 0; i < 10; ++i) bomb += std::string(i ? ", " : "") + "*" + p;
    bomb += "]\n";
  }
  c.push_back({"alias_bomb.yaml", bomb});
  // The anchors under a key of its own (unknown: refused), used by env.observe.
  std::string indented;
  for (std::size_t i = 0; i < bomb.size(); ++i)
    indented += (i == 0 || bomb[i - 1] == '\n' ? "  " : "") + std::string(1, bomb[i]);
  c.push_back(
      {"alias_bomb_in_key.yaml",
       "anchors:\n" + indented + edited("observe: [x, x_dot, theta, theta_dot]", "observe: *k")});
  c.push_back({"deep_seq.yaml", "a: " + std::string(10000, '[') + std::string(10000, ']') + "\n"});
  std::string deep_map = "a: ";
  for (int i = 0; i < 10000; ++i) deep_map += "{a: ";
  deep_map += "1" + std::string(10000, '}') + "\n";
  c.push_back({"deep_map.yaml", deep_map});
  c.push_back({"dt_1e400.yaml", edited("dt: 0.02", "dt: 1e400"), 10});
  c.push_back({"dt_nan.yaml", edited("dt: 0.02", "dt: .nan"), 10});
  c.push_back({"dt_inf.yaml", edited("dt: 0.02", "dt: .inf"), 10});
  c.push_back({"dt_zero.yaml", edited("dt: 0.02", "dt: 0"), 10});
  c.push_back({"dt_negative.yaml", edited("dt: 0.02", "dt: -0.01"), 10});
  c.push_back({"max_steps_huge.yaml", edited("max_steps: 500", "max_steps: 1e12"), 12});
  c.push_back({"steps_huge.yaml", edited("steps: 50000", "steps: 1e400"), 40});
  c.push_back({"init_nan.yaml", edited("x: uniform(-0.05, 0.05)", "x: nan"), 14});
  c.push_back({"param_inf.yaml", edited("learning_rate: 0.5", "learning_rate: inf"), 31});
  std::mt19937 rng(16);
  std::string garbage(4096, '\0');
  for (char& ch : garbage) ch = static_cast<char>(rng() & 0xff);
  c.push_back({"garbage.yaml", garbage});
  std::string formula = "1";
  while (formula.size() < 10000) formula += " + 1";
  c.push_back({"long_formula.yaml", edited("formula: \"1\"", "formula: \"" + formula + "\"")});
  c.push_back({"empty.yaml", ""});
  c.push_back({"a_list.yaml", "- 1\n- 2\n"});
  return c;
}

// The set of files under `dir` (what a command wrote).
std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.push_back(e.path().string());
  return out;
}

void check_refused(const Result& r, const std::string& file, int line) {
  INFO(r.output);
  CHECK(r.code == 2);
  CHECK_THAT(r.output, Catch::Contains(file));
  if (line > 0) CHECK_THAT(r.output, Catch::Contains(file + ":" + std::to_string(line) + ":"));
  CHECK_THAT(r.output, !Catch::Contains("terminate called"));
}

}  // namespace

namespace {

// Writes the corpus (plus a 50 MB file) into `dir` and runs `commands` on each case.
void run_scenario_corpus(const std::string& dir, bool every_command) {
  const std::string out = dir + "/out";
  std::vector<Case> cases = scenario_cases();
  {  // 50 MB of valid-looking YAML, generated here
    std::string big = "name: big\n";
    const std::string line = "# " + std::string(98, 'y') + "\n";
    big.reserve(50u << 20);
    while (big.size() < (50u << 20)) big += line;
    cases.push_back({"50mb.yaml", big});
  }
  for (const Case& c : cases) {
    const std::string path = dir + "/" + c.name;
    write_bytes(path, c.bytes);
    INFO(c.name);
    check_refused(run_bounded("validate " + path), path, c.line);
    check_refused(run_bounded("train " + path + " --out " + out), path, c.line);
    // As a grid's base.
    const std::string grid = dir + "/grid_" + c.name;
    write_bytes(grid,
                "name: g\nbase: " + path +
                    "\ngrid: {learner.gamma: [0.9]}\nseeds: 1\nmetrics: [eval.mean_return]\n");
    check_refused(run_bounded("sweep " + grid + " --out " + out), path, 0);
    if (every_command) {
      check_refused(run_bounded("simulate " + path + " --steps 5 --out " + out + "/t.csv"), path,
                    c.line);
      check_refused(run_bounded("sweep " + path + " --out " + out), path, 0);  // no grid keys
      check_refused(run_bounded("eval " + path), path, 0);
    }
    CHECK(listing(out).empty());
  }
}

}  // namespace

TEST_CASE("bad scenario files: exit 2 naming the file, nothing written, bounded memory",
          "[unit][reliability][corpus]") {
  const rlx::test::TempDir tmp("test_corpus", rlx::test::memory_temp_root());
  run_scenario_corpus(tmp.str(), false);
}

TEST_CASE("bad scenario files given to simulate, sweep and eval as well",
          "[slow][reliability][corpus]") {
  const rlx::test::TempDir tmp("test_corpus_all", rlx::test::memory_temp_root());
  run_scenario_corpus(tmp.str(), true);
}

TEST_CASE("ragged CSVs for diff and plot: exit 2 naming the file and line",
          "[unit][reliability][corpus]") {
  const rlx::test::TempDir tmp("test_corpus_csv", rlx::test::memory_temp_root());
  const std::string good = tmp.str() + "/good.csv";
  write_bytes(good, "a,b\n1,2\n3,4\n");
  const std::vector<Case> cases = {{"long_row.csv", "a,b\n1,2\n3,4,5\n", 3},
                                   {"short_row.csv", "a,b\n1\n", 2},
                                   {"unterminated_quote.csv", "a,b\n\"1,2\n", 0},
                                   {"binary.csv", std::string("a,b\n\0\1\2,\3\n", 11), 0},
                                   {"empty.csv", "", 0}};
  for (const Case& c : cases) {
    const std::string path = tmp.str() + "/" + c.name;
    write_bytes(path, c.bytes);
    INFO(c.name);
    check_refused(run_bounded("diff " + path + " " + good), path, c.line);
    check_refused(run_bounded("diff " + good + " " + path), path, c.line);
    check_refused(run_bounded("plot table " + path + " --metric b --out " + tmp.str() + "/p.svg"),
                  path, c.line);
    CHECK_FALSE(fs::exists(tmp.str() + "/p.svg"));
  }
}

TEST_CASE("damaged checkpoints: exit 2 naming the file, for eval, simulate and --resume",
          "[unit][reliability][corpus][checkpoint]") {
  const rlx::test::TempDir tmp("test_corpus_ckpt", rlx::test::memory_temp_root());
  const std::string& d = tmp.str();
  const std::string set =
      " --set train.steps=600 --set 'train.seeds=[0]' --set 'train.eval={every: 300, episodes: "
      "2}' -q";
  std::string out;
  REQUIRE(rlx::test::run_rlx("train " + kQ + set + " --out " + d + "/run", out) == 0);
  const std::string good = read_file(d + "/run/seed0/checkpoint.safetensors");
  std::uint64_t header = 0;
  for (int i = 0; i < 8; ++i)
    header |= static_cast<std::uint64_t>(static_cast<unsigned char>(good[i])) << (8 * i);
  std::vector<Case> cases;
  for (std::size_t n : {std::size_t{0}, std::size_t{5}, std::size_t{8}, std::size_t{100},
                        static_cast<std::size_t>(header), good.size() - 1})
    cases.push_back({"truncated_" + std::to_string(n) + ".safetensors", good.substr(0, n)});
  std::mt19937 rng(17);
  for (int k = 0; k < 8; ++k) {  // one flipped bit, in the header or in the data
    std::string b = good;
    const std::size_t at =
        k < 4 ? 8 + rng() % header : 8 + header + rng() % (good.size() - 8 - header);
    b[at] = static_cast<char>(b[at] ^ (1 << (rng() % 8)));
    cases.push_back({"flipped_" + std::to_string(k) + ".safetensors", b});
  }
  // Wrong shape and wrong dtype with valid checksums: rewrite the header the way rlx does.
  std::string json = good.substr(8, header);
  auto with_json = [&](std::string j) {
    // Checksums stay as they were, so either the header checksum or the loader refuses it.
    while (j.size() < header) j += ' ';
    return good.substr(0, 8) + j.substr(0, header) + good.substr(8 + header);
  };
  {
    std::string j = json;
    const auto at = j.find("\"F64\"");
    REQUIRE(at != std::string::npos);
    j.replace(at, 5, "\"I64\"");
    cases.push_back({"wrong_dtype.safetensors", with_json(j)});
  }
  {
    std::string j = json;
    const auto at = j.find("\"shape\":[");
    REQUIRE(at != std::string::npos);
    j.replace(at, 9, "\"shape\":[7,");
    cases.push_back({"wrong_shape.safetensors", with_json(j)});
  }
  cases.push_back({"a_csv.safetensors", read_file(d + "/run/seed0/episodes.csv")});
  cases.push_back({"a_yaml.safetensors", read_file(kQ)});
  for (const Case& c : cases) {
    const std::string path = d + "/" + c.name;
    write_bytes(path, c.bytes);
    INFO(c.name);
    check_refused(run_bounded("eval " + path + " --episodes 1 --out " + d + "/eval_out"), path, 0);
    check_refused(run_bounded("simulate " + kQ + " --steps 5 --policy " + path), path, 0);
    CHECK_FALSE(fs::exists(d + "/eval_out"));
    // As the checkpoint of a run that --resume continues.
    fs::remove_all(d + "/resume");
    fs::create_directories(d + "/resume/seed0");
    write_bytes(d + "/resume/seed0/checkpoint.safetensors", c.bytes);
    check_refused(run_bounded("train " + kQ + set + " --out " + d + "/resume --resume"),
                  d + "/resume/seed0/checkpoint.safetensors", 0);
  }
}
