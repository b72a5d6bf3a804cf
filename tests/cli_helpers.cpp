#include "tests/cli_helpers.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rlx::test {

int run_shell(const std::string& cmd, std::string& output) {
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("popen failed: " + cmd);
  char buf[4096];
  output.clear();
  while (fgets(buf, sizeof buf, pipe)) output += buf;
  return pclose(pipe);
}

int run_rlx(const std::string& args, std::string& output) {
  const int status = run_shell(std::string(RLX_BINARY) + " " + args + " 2>&1", output);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

pid_t spawn_rlx(const std::vector<std::string>& args) {
  std::vector<std::string> argv_text = {RLX_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    if (FILE* null = std::freopen("/dev/null", "w", stderr)) (void)null;
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

int signal_and_wait(pid_t pid, int signal) {
  ::kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

TempDir::TempDir(const std::string& stem) : TempDir(stem, std::filesystem::temp_directory_path()) {}

TempDir::TempDir(const std::string& stem, const std::filesystem::path& parent) {
  std::string pattern = (parent / ("rlx_" + stem + "_XXXXXX")).string();
  if (!mkdtemp(pattern.data()))
    throw std::runtime_error("mkdtemp " + pattern + ": " + std::strerror(errno));
  path_ = pattern;
}

std::filesystem::path memory_temp_root() {
  std::error_code ec;
  if (std::filesystem::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0)
    return "/dev/shm";
  return std::filesystem::temp_directory_path();
}

TempDir::~TempDir() {
  std::error_code ec;  // a destructor must not throw; a leftover directory is harmless
  std::filesystem::remove_all(path_, ec);
}

}  // namespace rlx::test
