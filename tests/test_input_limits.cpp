// Issue 37, item 2: every reader is capped. /dev/zero (or an endless or huge input) as a
// checkpoint, a CSV or a run's JSON file is refused with a message naming the limit, exit 2,
// under a 1 GiB address-space limit; before, rlx eval, export and diff of /dev/zero grew past
// 500 MB and ended in std::bad_alloc. The limits: docs/reliability.md, input limits.
#include <sys/wait.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;
using rlx::test::write_text;

namespace {

const std::string kSrc = RLX_SOURCE_DIR;
const std::string kQ = kSrc + "/scenarios/cartpole/gym_q_learning.yaml";

// `rlx ARGS` under a 1 GiB address-space limit (not under ASan); exit code, output in `out`.
int run_limited(const std::string& args, std::string& out) {
  const std::string cmd = "sh -c '" + rlx::test::ulimit_prefix(1048576) + "exec \"$0\" \"$@\"' " +
                          std::string(RLX_BINARY) + " " + args + " 2>&1";
  const int status = rlx::test::run_shell(cmd, out);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A safetensors file: the 8-byte little-endian length, then `header`, then `data`.
std::string safetensors(const std::string& header, const std::string& data = "") {
  std::string out(8, '\0');
  for (int i = 0; i < 8; ++i) out[i] = static_cast<char>((header.size() >> (8 * i)) & 0xff);
  return out + header + data;
}

}  // namespace

TEST_CASE("/dev/zero as a checkpoint or CSV is refused in bounded memory", "[unit][reliability]") {
  const rlx::test::TempDir tmp("test_input_limits", rlx::test::memory_temp_root());
  std::string out;
  CHECK(run_limited("eval /dev/zero", out) == 2);
  CHECK_THAT(out, Catch::StartsWith("error: '/dev/zero' is not a safetensors file"));
  CHECK(run_limited("export /dev/zero --out " + tmp.str() + "/o", out) == 2);
  CHECK_THAT(out, Catch::Contains("'/dev/zero' is not a safetensors file"));
  CHECK_FALSE(fs::exists(tmp.str() + "/o"));
  CHECK(run_limited("simulate " + kQ + " --policy /dev/zero --steps 2", out) == 2);
  CHECK_THAT(out, Catch::Contains("'/dev/zero' is not a safetensors file"));
  CHECK(run_limited("diff /dev/zero /dev/zero", out) == 2);
  CHECK_THAT(out, Catch::Contains("/dev/zero:1: a line longer than 1 MiB (the CSV line limit)"));
  CHECK(run_limited("plot trajectory /dev/zero --out " + tmp.str() + "/t.svg", out) == 2);
  CHECK_THAT(out, Catch::Contains("the CSV line limit"));
  CHECK(std::count(out.begin(), out.end(), '\n') == 1);
}

TEST_CASE("a CSV past the row limit is refused, naming it", "[unit][reliability]") {
  const rlx::test::TempDir tmp("test_csv_rows", rlx::test::memory_temp_root());
  const std::string many = tmp.str() + "/many.csv";
  {
    std::ofstream f(many);
    f << "x\n";
    const std::string chunk = [] {
      std::string c;
      for (int i = 0; i < 1000; ++i) c += "1\n";
      return c;
    }();
    for (int i = 0; i <= 5000; ++i) f << chunk;  // 5,001,000 rows
  }
  std::string out;
  CHECK(run_limited("diff " + many + " " + many, out) == 2);
  CHECK_THAT(out, Catch::Contains(many + ": more than 5000000 rows (the CSV row limit)"));
}

TEST_CASE("a checkpoint is read by its header's declared sizes", "[unit][reliability]") {
  const rlx::test::TempDir tmp("test_ckpt_limits", rlx::test::memory_temp_root());
  const std::string& d = tmp.str();
  std::string out;
  // A header length over the format's 100,000,000-byte limit: refused before reading it.
  std::string huge = safetensors("{}");
  huge[4] = 1;  // 2^32 + 2
  write_text(d + "/long_header.safetensors", huge);
  CHECK(run_limited("eval " + d + "/long_header.safetensors", out) == 2);
  CHECK_THAT(out, Catch::Contains("over the 100000000-byte header limit"));
  // Tensors declared past the 16 GiB checkpoint limit: refused before reading them.
  write_text(d + "/big_tensor.safetensors",
             safetensors(R"({"w": {"dtype": "F32", "shape": [4294967297], "data_offsets": )"
                         R"([0, 17179869188]}})"));
  CHECK(run_limited("eval " + d + "/big_tensor.safetensors", out) == 2);
  CHECK_THAT(out, Catch::Contains("declares 17179869188 bytes of tensors, over the 16 GiB "
                                  "checkpoint limit"));
  // An endless stream after a plausible header is read up to its declared size only.
  const std::string header = R"({"w": {"data_offsets": [0, 8]}})";  // 31 bytes, then a space
  const int status =
      rlx::test::run_shell("(printf '\\040\\0\\0\\0\\0\\0\\0\\0" + header +
                               " '; cat /dev/zero) | sh -c '" + rlx::test::ulimit_prefix(1048576) +
                               "exec \"$0\" \"$@\"' " + RLX_BINARY + " eval /dev/stdin 2>&1",
                           out);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  CHECK_THAT(out, Catch::Contains("'/dev/stdin' is not a valid rlx checkpoint"));
}

TEST_CASE("a run's JSON file is read up to the run-file limit", "[unit][reliability]") {
  const rlx::test::TempDir tmp("test_json_limits", rlx::test::memory_temp_root());
  const std::string run = tmp.str() + "/run";
  std::string out;
  REQUIRE(rlx::test::run_rlx("train " + kQ +
                                 " --set train.steps=300 --set 'train.seeds=[0]'"
                                 " --set 'train.eval={every: 300, episodes: 1}' -q --out " +
                                 run,
                             out) == 0);
  fs::remove(run + "/seed0/summary.json");
  fs::create_symlink("/dev/zero", run + "/seed0/summary.json");
  CHECK(run_limited("report " + run, out) == 2);
  CHECK_THAT(out, Catch::Contains("summary.json' is larger than 16 MiB, the run-file limit"));
  fs::remove(run + "/seed0/complete.json");
  fs::create_symlink("/dev/zero", run + "/seed0/complete.json");
  CHECK(run_limited("train " + kQ +
                        " --set train.steps=300 --set 'train.seeds=[0]'"
                        " --set 'train.eval={every: 300, episodes: 1}' -q --resume --out " +
                        run,
                    out) == 2);
  CHECK_THAT(out, Catch::Contains("complete.json' is not a trial completion marker") &&
                      Catch::Contains("the run-file limit"));
}
