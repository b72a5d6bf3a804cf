// rlx: train, compare and reproduce reinforcement-learning controllers from YAML scenarios.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"rlx " RLX_VERSION
               ": reproducible reinforcement-learning control experiments from YAML scenarios.\n"
               "Exit codes: 0 success, 1 a difference, failed check or failed trial, 2 bad input,\n"
               "130 interrupted (rlx train: checkpointed, continue with --resume)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("rlx ") + RLX_VERSION);

  std::vector<std::string> overrides;
  const char* set_help = "Override a scenario key, e.g. --set plant.dt=0.01 (repeatable)";

  auto* list = app.add_subcommand(
      "list",
      "Show what the registries hold: plants, rewards, learners, integrators (with "
      "units, defaults and the seed equation)");
  std::string list_what, list_name;
  list->add_option("what", list_what, "plants | rewards | learners | integrators")
      ->required()
      ->check(CLI::IsMember({"plants", "rewards", "integrators", "learners"}));
  list->add_option("name", list_name, "Show one entry in full");

  auto* validate =
      app.add_subcommand("validate", "Check scenario files without running them (exit 2 on error)");
  std::vector<std::string> validate_files;
  validate->add_option("files", validate_files, "Scenario YAML files")->required();
  validate->add_option("--set", overrides, set_help);

  auto* sim = app.add_subcommand(
      "simulate",
      "Roll a scenario's plant out under a scripted controller and write the trajectory");
  std::string sim_file, sim_policy = "zero", sim_out;
  long sim_steps = 0;
  unsigned long long sim_seed = 0;
  sim->add_option("scenario", sim_file, "Scenario YAML file")->required();
  sim->add_option("--policy", sim_policy, "zero | random | lqr | pd")
      ->check(CLI::IsMember({"zero", "random", "lqr", "pd"}))
      ->capture_default_str();
  sim->add_option("--steps", sim_steps, "Control steps (default: env.max_steps)");
  sim->add_option("--seed", sim_seed, "Seed of the initial-state and goal sampling")
      ->capture_default_str();
  sim->add_option("--out", sim_out, "Trajectory CSV to write (default: summary only)");
  sim->add_option("--set", overrides, set_help);

  auto* train = app.add_subcommand(
      "train", "Train the scenario's learner, one trial per seed of train.seeds, in DIR/seed<k>/");
  std::string train_file, train_out = "runs";
  std::vector<unsigned long long> train_seeds;
  bool train_resume = false;
  train->add_option("scenario", train_file, "Scenario YAML file")->required();
  train->add_option("--out", train_out, "Output directory")->capture_default_str();
  train->add_option("--seed", train_seeds,
                    "Train only these seeds (repeatable; default train.seeds)");
  train->add_flag("--resume", train_resume,
                  "Continue the trials in --out from their checkpoints (same scenario required)");
  train->add_option("--set", overrides, set_help);

  auto* sweep = app.add_subcommand(
      "sweep",
      "Run every (setting, seed) of a grid file in parallel; write results.csv (one row per "
      "trial), table.csv and table.md (grouped by setting)");
  std::string sweep_file, sweep_out, sweep_shard;
  int sweep_jobs = 0;
  bool sweep_resume = false;
  sweep->add_option("grid", sweep_file, "Grid YAML file (base:, grid:, seeds:, metrics:)")
      ->required();
  sweep
      ->add_option("--jobs,-j", sweep_jobs,
                   "Trials run at once, each single-threaded "
                   "(default: the number of cores)")
      ->check(CLI::NonNegativeNumber);
  sweep->add_option("--out", sweep_out, "Output directory (default: sweeps/<grid name>)");
  sweep->add_flag("--resume", sweep_resume,
                  "Run only the trials missing in --out (same grid required)");
  sweep->add_option("--shard", sweep_shard,
                    "Run the K-th of N disjoint slices of the trials, K/N with 1 <= K <= N "
                    "(default: SLURM_ARRAY_TASK_ID/COUNT when set, else all)");
  sweep->add_option("--set", overrides,
                    "Override a key of the base scenario for every trial, "
                    "e.g. --set train.steps=2000 (repeatable)");

  auto* merge = app.add_subcommand(
      "merge", "Join the output directories of sweep shards into one results.csv and table");
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  merge->add_option("dirs", merge_dirs, "Shard output directories")->required();
  merge->add_option("--out", merge_out, "Directory for the merged results")->required();

  auto* eval = app.add_subcommand(
      "eval", "Run the greedy policy of a checkpoint on its stored scenario; writes eval.csv");
  std::string eval_ckpt, eval_out;
  int eval_episodes = 10;
  unsigned long long eval_seed = 0;
  eval->add_option("checkpoint", eval_ckpt, "checkpoint.safetensors written by rlx train")
      ->required();
  eval->add_option("--episodes", eval_episodes, "Episodes to run")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  eval->add_option("--seed", eval_seed, "Seed of initial states, goals and sensor noise")
      ->capture_default_str();
  eval->add_option("--out", eval_out, "Directory for eval.csv (default: summary only)");
  eval->add_option("--set", overrides,
                   "Override a key of the stored scenario, e.g. --set env.sensors=[...]");

  auto* diff = app.add_subcommand(
      "diff", "Compare two result CSVs; print each difference and exit 1 on any (0 when equal)");
  std::string diff_a, diff_b;
  double diff_rtol = 1e-9, diff_atol = 0.0;
  std::vector<std::string> diff_keys, diff_include;
  diff->add_option("a", diff_a, "First CSV")->required();
  diff->add_option("b", diff_b, "Second CSV")->required();
  diff->add_option("--rtol", diff_rtol, "Relative tolerance of numeric cells")
      ->capture_default_str();
  diff->add_option("--atol", diff_atol, "Absolute tolerance of numeric cells")
      ->capture_default_str();
  diff->add_option("--key", diff_keys,
                   "Columns that identify a row (comma-separated; default: row order)")
      ->delimiter(',');
  diff->add_option("--include", diff_include,
                   "Time columns (wall, time, *per_s) to compare anyway (comma-separated)")
      ->delimiter(',');

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  if (list->parsed()) return rlx::cli::run_list(list_what, list_name);
  if (validate->parsed()) return rlx::cli::run_validate(validate_files, overrides);
  if (sim->parsed())
    return rlx::cli::run_simulate(sim_file, overrides, sim_policy, sim_steps, sim_seed, sim_out);
  if (diff->parsed())
    return rlx::cli::run_diff(diff_a, diff_b, diff_rtol, diff_atol, diff_keys, diff_include);
  if (sweep->parsed())
    return rlx::cli::run_sweep(sweep_file, overrides, sweep_out, sweep_jobs, sweep_resume,
                               sweep_shard);
  if (merge->parsed()) return rlx::cli::run_merge(merge_dirs, merge_out);
  if (train->parsed())
    return rlx::cli::run_train(train_file, overrides, train_out, train_seeds, train_resume);
  if (eval->parsed())
    return rlx::cli::run_eval(eval_ckpt, overrides, eval_episodes, eval_seed, eval_out);
  return 2;
}
