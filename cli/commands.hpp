#pragma once
// One function per subcommand; each returns the process exit code
// (0 success, 1 a difference or failed check, 2 bad input).
#include <string>
#include <vector>

namespace rlx::cli {

int run_list(const std::string& what, const std::string& name);
int run_validate(const std::vector<std::string>& files, const std::vector<std::string>& overrides);
struct SimulateArgs {
  std::vector<std::string> policies{"zero"};  // scripted names or checkpoint paths
  std::vector<std::string> labels;            // one per policy, or empty for defaults
  bool stochastic = false;
  long steps = 0;
  unsigned long long seed = 0;
  std::string out;  // FILE.csv (one policy) or a directory
};
int run_simulate(const std::string& file, const std::vector<std::string>& overrides,
                 const SimulateArgs& args);

int run_train(const std::string& file, const std::vector<std::string>& overrides,
              const std::string& out, const std::vector<unsigned long long>& seeds, bool resume,
              bool force, int env_threads, const std::string& tensorboard_dir);
int run_eval(const std::string& checkpoint, const std::vector<std::string>& overrides, int episodes,
             unsigned long long seed, const std::string& out);

// `rlx export`: the greedy policy of a checkpoint as C99 sources or a NumPy .npz.
int run_export(const std::string& checkpoint, const std::string& format, const std::string& out,
               const std::string& name);

int run_sweep(const std::string& file, const std::vector<std::string>& overrides,
              const std::string& out, int jobs, bool resume, const std::string& shard,
              int env_threads, const std::string& tensorboard_dir);
int run_merge(const std::vector<std::string>& dirs, const std::string& out);

int run_diff(const std::string& a, const std::string& b, double rtol, double atol,
             const std::vector<std::string>& keys, const std::vector<std::string>& include);

// rlx plot curves | trajectory | table: write an SVG and/or PNG (by --out's extension).
int run_plot_updates(const std::string& dir, const std::vector<std::string>& quantities,
                     const std::string& out, const std::string& title);
int run_plot_curves(const std::string& dir, const std::string& out, const std::string& title);
// fit_curves.csv's loss against epoch for one recorded fit (fit < 0: each seed's last).
int run_plot_fit(const std::string& dir, const std::string& loss, long fit, const std::string& out,
                 const std::string& title);
int run_plot_trajectory(const std::vector<std::string>& files,
                        const std::vector<std::string>& labels,
                        const std::vector<std::string>& vars, const std::string& scenario,
                        const std::string& out, const std::string& title);
int run_plot_table(const std::string& file, const std::string& metric, const std::string& out,
                   const std::string& title);
// rlx report: one self-contained HTML page for a train run or a sweep.
int run_report(const std::string& dir, const std::string& out);

}  // namespace rlx::cli
