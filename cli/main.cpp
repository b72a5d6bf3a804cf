// rlx: train, compare and reproduce reinforcement-learning controllers from YAML scenarios.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/logging.hpp"
#include "cli/option_checks.hpp"
#include "cli/parse_errors.hpp"
#include "cli/run_guarded.hpp"

namespace {

// A subcommand and what runs it once parsed. Its option values live in a struct the runner
// shares with CLI11's bindings.
struct Command {
  CLI::App* app;
  std::function<int()> run;
};

using Overrides = std::vector<std::string>;
const char* const kSetHelp = "Override a scenario key, e.g. --set plant.dt=0.01 (repeatable)";
const char* const kEnvThreadsHelp =
    "Threads that step a trial's train.n_envs envs at once; the same results for any count. "
    "Pays where an env step is slow (the MuJoCo crane: about 0.13 ms), not for ODE plants";

Command add_list(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "list",
      "Show what the registries hold: plants, rewards, learners, integrators (with "
      "units, defaults and the seed equation)");
  struct Opts {
    std::string what, name;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("what", o->what, "plants | rewards | learners | integrators")
      ->required()
      ->check(rlx::cli::choice_of("category", {"plants", "rewards", "learners", "integrators"}));
  cmd->add_option("name", o->name, "Show one entry in full");
  return {cmd, [o] { return rlx::cli::run_list(o->what, o->name); }};
}

Command add_validate(CLI::App& app, Overrides& overrides) {
  auto* cmd =
      app.add_subcommand("validate", "Check scenario files without running them (exit 2 on error)");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("files", *files, "Scenario YAML files")->required();
  cmd->add_option("--set", overrides, kSetHelp);
  return {cmd, [files, &overrides] { return rlx::cli::run_validate(*files, overrides); }};
}

Command add_simulate(CLI::App& app, Overrides& overrides) {
  auto* cmd = app.add_subcommand(
      "simulate",
      "Roll a scenario's plant out under scripted controllers or trained policies, all from "
      "the same initial state; write the trajectories and their control metrics");
  struct Opts {
    std::string file;
    rlx::cli::SimulateArgs args;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("scenario", o->file, "Scenario YAML file")->required();
  cmd->add_option("--policy", o->args.policies,
                  "zero | random | lqr | pd | a checkpoint.safetensors (repeatable: "
                  "--policy lqr --policy runs/sac/seed0/checkpoint.safetensors)")
      ->capture_default_str();
  cmd->add_option("--label", o->args.labels,
                  "Names of the policies in the outputs, one per --policy (default: the "
                  "controller's name or the checkpoint's trial directory)");
  cmd->add_flag("--stochastic", o->args.stochastic,
                "Sample a checkpoint's exploration policy instead of its greedy action");
  cmd->add_option("--steps", o->args.steps, "Control steps, >= 1 (default: env.max_steps)")
      ->check(CLI::Range(1, 1000000000));
  cmd->add_option("--seed", o->args.seed, "Seed of the initial-state and goal sampling")
      ->capture_default_str()
      ->check(rlx::cli::seed_value());
  cmd->add_option("--out", o->args.out,
                  "FILE.csv: the trajectory of one policy; DIR: <label>.csv per policy, "
                  "metrics.csv and units.csv (default: summary only)");
  cmd->add_option("--set", overrides, kSetHelp);
  return {cmd, [o, &overrides] { return rlx::cli::run_simulate(o->file, overrides, o->args); }};
}

Command add_train(CLI::App& app, Overrides& overrides) {
  auto* cmd = app.add_subcommand(
      "train", "Train the scenario's learner, one trial per seed of train.seeds, in DIR/seed<k>/");
  struct Opts {
    std::string file, out, tensorboard;
    std::vector<unsigned long long> seeds;
    bool resume = false, force = false;
    int env_threads = 1;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("scenario", o->file, "Scenario YAML file")->required();
  cmd->add_option("--out", o->out,
                  "Output directory (default: runs/<scenario name>, or runs/<name>_2, _3, ... "
                  "when that holds a run; --resume and --force take the last of them)");
  cmd->add_option("--seed", o->seeds, "Train only these seeds (repeatable; default train.seeds)")
      ->check(rlx::cli::seed_value());
  cmd->add_flag("--resume", o->resume,
                "Continue the trials in --out from their checkpoints (same scenario required; a "
                "raised train.steps extends a finished run)");
  cmd->add_flag("--force", o->force,
                "Delete the trials' existing directories in --out and start over");
  cmd->add_option("--env-threads", o->env_threads, kEnvThreadsHelp)
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd->add_option("--tensorboard", o->tensorboard,
                  "Also write TensorBoard event files to DIR/seed<k>/: the learner's train/* "
                  "quantities of updates.csv (SB3's tags), eval/* and rollout/ep_rew_mean");
  cmd->add_option("--set", overrides, kSetHelp);
  return {cmd, [o, &overrides] {
            return rlx::cli::run_train(o->file, overrides, o->out, o->seeds, o->resume, o->force,
                                       o->env_threads, o->tensorboard);
          }};
}

Command add_sweep(CLI::App& app, Overrides& overrides) {
  auto* cmd = app.add_subcommand(
      "sweep",
      "Run every (setting, seed) of a grid file in parallel; write results.csv (one row per "
      "trial), table.csv and table.md (grouped by setting)");
  struct Opts {
    std::string file, out, shard, tensorboard;
    int jobs = 0, env_threads = 1;
    bool resume = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("grid", o->file,
                  "Grid YAML file (base:, grid:, seeds:, metrics:, table: {rows, baseline, "
                  "best: {by: METRIC, pick: max|min}}; docs/sweeps.md)")
      ->required();
  cmd->add_option("--jobs,-j", o->jobs,
                  "Trials run at once, each single-threaded "
                  "(default: the number of cores)")
      ->check(CLI::Range(0, 4096));
  cmd->add_option("--out", o->out, "Output directory (default: sweeps/<grid name>)");
  cmd->add_flag("--resume", o->resume, "Run only the trials missing in --out (same grid required)");
  cmd->add_option("--shard", o->shard,
                  "Run the K-th of N disjoint slices of the trials, K/N with 1 <= K <= N "
                  "(default: SLURM_ARRAY_TASK_ID/COUNT when set, else all)");
  cmd->add_option("--env-threads", o->env_threads,
                  std::string(kEnvThreadsHelp) + "; per trial, so --jobs x this threads in all")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd->add_option("--tensorboard", o->tensorboard,
                  "Also write every trial's TensorBoard events to DIR/trials/<setting>/seed<k>/ "
                  "(as rlx train --tensorboard; point TensorBoard at DIR)");
  cmd->add_option("--set", overrides,
                  "Override a key of the base scenario for every trial, "
                  "e.g. --set train.steps=2000 (repeatable)");
  return {cmd, [o, &overrides] {
            return rlx::cli::run_sweep(o->file, overrides, o->out, o->jobs, o->resume, o->shard,
                                       o->env_threads, o->tensorboard);
          }};
}

Command add_merge(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "merge", "Join the output directories of sweep shards into one results.csv and table");
  struct Opts {
    std::vector<std::string> dirs;
    std::string out;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("dirs", o->dirs, "Shard output directories")->required();
  cmd->add_option("--out", o->out, "Directory for the merged results")->required();
  return {cmd, [o] { return rlx::cli::run_merge(o->dirs, o->out); }};
}

Command add_eval(CLI::App& app, Overrides& overrides) {
  auto* cmd = app.add_subcommand(
      "eval", "Run the greedy policy of a checkpoint on its stored scenario; writes eval.csv");
  struct Opts {
    std::string checkpoint, out;
    int episodes = 10;
    unsigned long long seed = 0;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("checkpoint", o->checkpoint, "checkpoint.safetensors written by rlx train")
      ->required();
  cmd->add_option("--episodes", o->episodes, "Episodes to run")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000000));
  cmd->add_option("--seed", o->seed, "Seed of initial states, goals and sensor noise")
      ->capture_default_str()
      ->check(rlx::cli::seed_value());
  cmd->add_option("--out", o->out, "Directory for eval.csv (default: summary only)");
  cmd->add_option("--set", overrides,
                  "Override a key of the stored scenario, e.g. --set env.sensors=[...]");
  return {cmd, [o, &overrides] {
            return rlx::cli::run_eval(o->checkpoint, overrides, o->episodes, o->seed, o->out);
          }};
}

Command add_export(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export",
      "Write a checkpoint's greedy policy (normalisation, network, action head, input scaling) "
      "as dependency-free C99 sources or a NumPy .npz (docs/export.md)");
  struct Opts {
    std::string checkpoint, format = "c", out, name = "rlx_policy";
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("checkpoint", o->checkpoint, "checkpoint.safetensors written by rlx train")
      ->required();
  cmd->add_option("--format", o->format,
                  "c: DIR/<name>.h and DIR/<name>.c with void <name>(const float* obs, float* "
                  "action); npz: DIR/policy.npz with the same arrays")
      ->check(rlx::cli::choice_of("format", {"c", "npz"}))
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Output directory")->required();
  cmd->add_option("--name", o->name,
                  "C prefix: the function, the file names and every global symbol")
      ->capture_default_str();
  return {cmd, [o] { return rlx::cli::run_export(o->checkpoint, o->format, o->out, o->name); }};
}

Command add_diff(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "diff", "Compare two result CSVs; print each difference and exit 1 on any (0 when equal)");
  struct Opts {
    std::string a, b;
    double rtol = 1e-9, atol = 0.0;
    std::vector<std::string> keys, include;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("a", o->a, "First CSV")->required();
  cmd->add_option("b", o->b, "Second CSV")->required();
  cmd->add_option("--rtol", o->rtol, "Relative tolerance of numeric cells")->capture_default_str();
  cmd->add_option("--atol", o->atol, "Absolute tolerance of numeric cells")->capture_default_str();
  cmd->add_option("--key", o->keys,
                  "Columns that identify a row (comma-separated; default: row order)")
      ->delimiter(',');
  cmd->add_option("--include", o->include,
                  "Time columns (wall, time, *per_s) to compare anyway (comma-separated)")
      ->delimiter(',');
  return {cmd,
          [o] { return rlx::cli::run_diff(o->a, o->b, o->rtol, o->atol, o->keys, o->include); }};
}

Command add_plot(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plot", "Draw learning curves, fit curves, trajectories or a sweep table as SVG and/or PNG");
  cmd->require_subcommand(1);
  struct Opts {
    std::string dir, table, metric, scenario, out, title, loss = "val_loss";
    long fit = -1;
    std::vector<std::string> files, labels, vars, quantities;
  };
  auto o = std::make_shared<Opts>();
  const char* const out_help = "Image to write: .svg or .png, or a name without extension for both";
  auto* curves = cmd->add_subcommand(
      "curves",
      "Evaluation return against steps: the mean over seeds with its 95 % Student-t band, "
      "one line per sweep setting");
  curves->add_option("dir", o->dir, "A train run (DIR/seed<k>/) or a sweep (DIR/trials/)")
      ->required();
  curves->add_option("--out", o->out, out_help)->required();
  curves->add_option("--title", o->title, "Figure title (default: the directory name)");
  auto* fit = cmd->add_subcommand(
      "fit",
      "A recorded fit's loss against its epochs (fit_curves.csv, dqn_continuous with "
      "fit_curves_every): the mean over seeds with its 95 % Student-t band, one line per sweep "
      "setting");
  fit->add_option("dir", o->dir, "A train run (DIR/seed<k>/) or a sweep (DIR/trials/)")->required();
  fit->add_option("--loss", o->loss, "val_loss (held out, the default) or loss (training)")
      ->check(rlx::cli::choice_of("loss", {"val_loss", "loss"}));
  fit->add_option("--fit", o->fit,
                  "Training step of the fit to draw, as fit_curves.csv's train_step (default: "
                  "each seed's last recorded fit)")
      ->check(CLI::PositiveNumber);
  fit->add_option("--out", o->out, out_help)->required();
  fit->add_option("--title", o->title, "Figure title (default: the directory, loss and fit)");
  auto* updates = cmd->add_subcommand(
      "updates",
      "The learner's own quantities per update (updates.csv: losses, entropy, std, KL, clip "
      "fraction, gradient norm, ...) against steps: one panel per quantity, one line per seed");
  updates->add_option("dir", o->dir, "A train run (DIR/seed<k>/) or a sweep (DIR/trials/)")
      ->required();
  updates
      ->add_option("--quantity", o->quantities,
                   "Columns to draw, comma-separated (default: all but update and n_updates)")
      ->delimiter(',');
  updates->add_option("--out", o->out, out_help)->required();
  updates->add_option("--title", o->title, "Figure title (default: the directory name)");
  auto* trajectory = cmd->add_subcommand(
      "trajectory", "States and inputs of trajectory CSVs against time, one panel per variable");
  trajectory->add_option("files", o->files, "Trajectory CSVs (rlx simulate --out), overlaid")
      ->required();
  trajectory->add_option("--label", o->labels, "Legend entry per file (default: the file stem)");
  trajectory
      ->add_option("--vars", o->vars,
                   "Columns to draw, comma-separated (default: all but t, reward, obs:*)")
      ->delimiter(',');
  trajectory->add_option("--scenario", o->scenario,
                         "Scenario whose plant gives the units when there is no units.csv "
                         "beside the first CSV");
  trajectory->add_option("--out", o->out, out_help)->required();
  trajectory->add_option("--title", o->title, "Figure title");
  auto* table = cmd->add_subcommand(
      "table", "One metric of a sweep's table.csv: mean and 95 % interval per setting");
  table->add_option("table", o->table, "table.csv written by rlx sweep")->required();
  table->add_option("--metric", o->metric, "Metric, e.g. eval.mean_return")->required();
  table->add_option("--out", o->out, out_help)->required();
  table->add_option("--title", o->title, "Figure title (default: the metric)");
  return {cmd, [o, curves, fit, updates, trajectory] {
            if (curves->parsed()) return rlx::cli::run_plot_curves(o->dir, o->out, o->title);
            if (updates->parsed())
              return rlx::cli::run_plot_updates(o->dir, o->quantities, o->out, o->title);
            if (fit->parsed())
              return rlx::cli::run_plot_fit(o->dir, o->loss, o->fit, o->out, o->title);
            if (trajectory->parsed())
              return rlx::cli::run_plot_trajectory(o->files, o->labels, o->vars, o->scenario,
                                                   o->out, o->title);
            return rlx::cli::run_plot_table(o->table, o->metric, o->out, o->title);
          }};
}

Command add_report(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "report",
      "Write DIR/report.html: scenario, tables, learning curves, trajectories and per-seed "
      "details of a train run or a sweep, in one self-contained file");
  struct Opts {
    std::string dir, out;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("dir", o->dir, "A train run or sweep output directory")->required();
  cmd->add_option("--out", o->out, "HTML file to write (default: DIR/report.html)");
  return {cmd, [o] { return rlx::cli::run_report(o->dir, o->out); }};
}

}  // namespace

int main(int argc, char** argv) {
  // Named: CLI11 would otherwise show argv[0], the binary's full path, in --help.
  CLI::App app{"rlx " RLX_VERSION
               ": reproducible reinforcement-learning control experiments from YAML scenarios.\n"
               "Exit codes: 0 success, 1 a difference, failed check or failed trial, 2 bad input,\n"
               "130 interrupted by Ctrl-C, 143 by SIGTERM (train, sweep: checkpointed, continue\n"
               "with --resume).",
               "rlx"};
  app.require_subcommand(1);
  // Global options, accepted before or after the subcommand (rlx train x.yaml --quiet).
  app.fallthrough();
  std::string log_level = "info";
  bool quiet = false;
  app.add_option("--log-level", log_level, "trace | debug | info | warn | error | off")
      ->check(rlx::cli::choice_of("log level", {"trace", "debug", "info", "warn", "error", "off"}))
      ->capture_default_str();
  app.add_flag("--quiet,-q", quiet, "Warnings and errors only; no progress line");
  app.set_version_flag("--version", std::string("rlx ") + RLX_VERSION);

  // --set of whichever subcommand is given (only one is).
  Overrides overrides;
  // In this order in `rlx --help`.
  const std::vector<Command> commands = {add_list(app),
                                         add_validate(app, overrides),
                                         add_simulate(app, overrides),
                                         add_train(app, overrides),
                                         add_sweep(app, overrides),
                                         add_merge(app),
                                         add_eval(app, overrides),
                                         add_plot(app),
                                         add_report(app),
                                         add_export(app),
                                         add_diff(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    rlx::cli::setup_logging("info", false);
    spdlog::error("{}", rlx::cli::describe_parse_error(app, e, {argv + 1, argv + argc}));
    return 2;
  }
  rlx::cli::setup_logging(log_level, quiet);
  for (const auto& c : commands)
    if (c.app->parsed()) return rlx::cli::run_guarded(c.app->get_name(), c.run);
  return 2;
}
