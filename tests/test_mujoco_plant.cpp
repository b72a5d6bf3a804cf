// plant.type: mujoco (plants/mujoco/mujoco_plant.*): the MJCF cart-pole of scenarios/own_plant
// against the ode cart-pole, its outputs, determinism, checkpoint / resume, --env-threads, the
// resolved config from another directory, and the errors of a bad model file.
#include <sys/wait.h>

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "core/control/lqr.hpp"
#include "core/random/rng.hpp"
#include "core/sim/integrator.hpp"
#include "plants/mujoco/mujoco_plant.hpp"
#include "results/train/train_run.hpp"
#include "scenarios/build_env.hpp"
#include "scenarios/scenario.hpp"
#include "tests/cli_helpers.hpp"

namespace {

std::string own_plant(const std::string& file) {
  return std::string(RLX_SOURCE_DIR) + "/scenarios/own_plant/" + file;
}

std::string load_error(const std::string& text) {
  try {
    rlx::load_scenario_text(text, "bad.yaml");
  } catch (const rlx::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string mujoco_scenario(const std::string& model, const std::string& bodies = "[]") {
  return "name: mj\nplant:\n  type: mujoco\n  model: " + model + "\n  bodies: " + bodies +
         "\nenv: {max_steps: 10, observe: [slider]}\n";
}

// The ode cart-pole's state (x, v, theta, omega) from the MJCF one's (slider, hinge, dslider,
// dhinge, warm starts).
constexpr int kOdeOf[4] = {0, 2, 1, 3};

struct Comparison {
  double x = 0, v = 0, theta = 0, omega = 0;  // max |difference| over the run
};

// Both cart-poles from x0 = (0.2 m, 0, 0.1 rad, 0) for 100 control periods of 20 ms (2 s) with
// the same inputs: closed loop, u = -K x_ode + 3 sin(0.37 k) (K: LQR of the ode plant, so the
// pendulum stays up and the comparison is well conditioned; both plants get the input computed
// from the ode state, so they see the same sequence), or open loop u = 12 sin(0.11 k) (clipped
// at 10 a third of the time; the pendulum falls and swings through the bottom). The ode plant
// runs RK4 with 200 substeps, the MJCF model's own step (RK4, 1e-4 s).
Comparison compare(bool closed_loop) {
  const rlx::Scenario ode_s = rlx::load_scenario(own_plant("cartpole_ode.yaml"));
  const rlx::Scenario mj_s = rlx::load_scenario(own_plant("cartpole_mujoco.yaml"));
  const auto ode = rlx::make_plant(ode_s.plant);
  const auto mj = rlx::make_plant(mj_s.plant);
  rlx::IntegratorConfig ic;
  ic.method = "rk4";
  ic.substeps = 200;
  auto iode = rlx::make_integrator(ic, ode->info());
  auto imj = rlx::make_integrator(rlx::resolved_integrator(mj_s.plant), mj->info());
  std::vector<double> xo = {0.2, 0.0, 0.1, 0.0}, xm(static_cast<std::size_t>(mj->n_states()), 0.0);
  for (int i = 0; i < 4; ++i) xm[static_cast<std::size_t>(kOdeOf[i])] = xo[i];
  mj->complete_state(xm.data());
  const auto lm = rlx::discretize_zoh(
      rlx::linearize(*ode, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(1)), 0.02);
  const Eigen::Vector4d q(10, 1, 10, 1);
  const Eigen::RowVectorXd K =
      rlx::lqr_gain(lm, q.asDiagonal().toDenseMatrix(), Eigen::MatrixXd::Constant(1, 1, 0.1));
  Comparison c;
  for (int k = 0; k < 100; ++k) {
    const double u = closed_loop ? -(K * Eigen::Map<const Eigen::VectorXd>(xo.data(), 4))(0) +
                                       3.0 * std::sin(0.37 * k)
                                 : 12.0 * std::sin(0.11 * k);
    iode->advance(*ode, 0.02 * k, 0.02, &u, xo.data());
    imj->advance(*mj, 0.02 * k, 0.02, &u, xm.data());
    double* worst[4] = {&c.x, &c.v, &c.theta, &c.omega};
    for (int i = 0; i < 4; ++i)
      *worst[i] = std::max(*worst[i], std::abs(xo[static_cast<std::size_t>(i)] -
                                               xm[static_cast<std::size_t>(kOdeOf[i])]));
  }
  return c;
}

}  // namespace

TEST_CASE("the MJCF cart-pole has the MuJoCo states, inputs and outputs it documents",
          "[mujoco_plant][unit]") {
  const rlx::Scenario s = rlx::load_scenario(own_plant("cartpole_mujoco.yaml"));
  const auto plant = rlx::make_plant(s.plant);
  const rlx::PlantInfo& info = plant->info();
  std::vector<std::string> states, outputs;
  for (const auto& q : info.states) states.push_back(q.name);
  for (const auto& q : info.outputs) outputs.push_back(q.name);
  CHECK(states == std::vector<std::string>{"slider", "hinge", "dslider", "dhinge", "warm_dslider",
                                           "warm_dhinge"});
  REQUIRE(info.inputs.size() == 1);
  CHECK(info.inputs[0].name == "u");
  CHECK(info.inputs[0].lo == -10.0);
  CHECK(info.inputs[0].hi == 10.0);
  CHECK(outputs ==
        std::vector<std::string>{"tip_0", "tip_1", "tip_2", "pole_x", "pole_y", "pole_z"});
  CHECK(info.discrete);
  CHECK(dynamic_cast<const rlx::MujocoPlant&>(*plant).physics_dt() == 1e-4);
  // The tip sensor and the pole body's frame at slider 0.3, hinge 0.5 (axis -y: the tip leans
  // to -x for hinge > 0).
  std::vector<double> x = {0.3, 0.5, 0, 0, 0, 0}, y(6);
  auto ws = plant->make_workspace();
  plant->outputs(ws.get(), x.data(), y.data());
  CHECK(y[0] == Approx(0.3 - 0.84 * std::sin(0.5)).margin(1e-12));
  CHECK(y[1] == Approx(0.0).margin(1e-12));
  CHECK(y[2] == Approx(0.84 * std::cos(0.5)).margin(1e-12));
  CHECK(y[3] == Approx(0.3).margin(1e-12));
  CHECK(y[5] == Approx(0.0).margin(1e-12));
  // The model's path is stored absolute, whatever the scenario wrote.
  CHECK(std::filesystem::path(s.plant.mujoco->model).is_absolute());
}

TEST_CASE("the MJCF cart-pole matches the ode cart-pole over 2 s", "[mujoco_plant][physics]") {
  // Measured (MuJoCo 2.2.2, x86-64): closed loop max |dx| 3.9e-14 m, |dv| 7.6e-14 m/s,
  // |dtheta| 1.1e-11 rad, |domega| 4.3e-11 rad/s; open loop 3.8e-13, 1.1e-12, 4.0e-13,
  // 1.3e-12. The difference is the massive cart's residual (its acceleration is u plus the
  // pendulum's reaction over 1e12 kg, cartpole.xml): it scales as 1 / M, and the closed loop
  // amplifies it more because the input follows the ode state, not the MJCF one, while the
  // pendulum stays near upright, where it is unstable.
  const Comparison closed = compare(true);
  INFO("closed loop: x " << closed.x << " v " << closed.v << " theta " << closed.theta << " omega "
                         << closed.omega);
  CHECK(closed.x < 1e-9);
  CHECK(closed.v < 1e-9);
  CHECK(closed.theta < 1e-9);
  CHECK(closed.omega < 1e-9);
  const Comparison open = compare(false);
  INFO("open loop: x " << open.x << " v " << open.v << " theta " << open.theta << " omega "
                       << open.omega);
  CHECK(open.x < 1e-9);
  CHECK(open.v < 1e-9);
  CHECK(open.theta < 1e-9);
  CHECK(open.omega < 1e-9);
}

TEST_CASE("mujoco plant: same seed, same bytes; a checkpoint mid-episode resumes exactly",
          "[mujoco_plant][unit]") {
  const rlx::Scenario s = rlx::load_scenario(own_plant("cartpole_mujoco.yaml"));
  auto action = [](int step) { return std::sin(0.05 * step + 1.0); };  // normalised action
  auto run = [&](int steps, std::vector<double>* saved, int save_at) {
    auto env = rlx::make_env(s);
    rlx::Rng rng(3);
    std::vector<double> obs(static_cast<std::size_t>(env->obs_dim())), traj;
    env->reset(rng, obs.data());
    for (int k = 0; k < steps; ++k) {
      if (k == save_at && saved) *saved = env->save_state();
      const double a = action(k);
      env->step(&a, rng, obs.data());
      traj.insert(traj.end(), obs.begin(), obs.end());
      traj.insert(traj.end(), env->state().begin(), env->state().end());
    }
    return traj;
  };
  const auto a = run(40, nullptr, -1);
  const auto b = run(40, nullptr, -1);
  REQUIRE(a.size() == b.size());
  CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);

  // Save at step 20; resume in a fresh env whose workspace has stepped another episode first.
  std::vector<double> saved;
  run(21, &saved, 20);
  auto env = rlx::make_env(s);
  rlx::Rng rng(99);
  std::vector<double> obs(static_cast<std::size_t>(env->obs_dim())), tail;
  env->reset(rng, obs.data());
  for (int k = 0; k < 5; ++k) {
    const double u = 0.7;
    env->step(&u, rng, obs.data());
  }
  env->load_state(saved);
  for (int k = 20; k < 40; ++k) {
    const double u = action(k);
    env->step(&u, rng, obs.data());
    tail.insert(tail.end(), obs.begin(), obs.end());
    tail.insert(tail.end(), env->state().begin(), env->state().end());
  }
  const std::size_t per = tail.size() / 20;
  REQUIRE(a.size() == 40 * per);
  // The observation includes xd, a goal: restored by load_state with the variables.
  CHECK(std::memcmp(a.data() + 20 * per, tail.data(), tail.size() * sizeof(double)) == 0);
}

TEST_CASE("mujoco plant: a trial's envs on several threads give the serial trial's bytes",
          "[mujoco_plant][threads]") {
  const std::vector<std::string> sets = {
      "learner={type: ppo, hidden: [8, 8], n_steps: 16, batch_size: 16}",
      "train.steps=96",
      "train.n_envs=3",
      "train.eval.every=0",
      "train.eval.episodes=1",
      "env.max_steps=20"};
  auto files = [&](int threads) {
    const rlx::test::TempDir dir("mujoco_threads");
    rlx::TrainOptions opt;
    opt.out_dir = dir.str();
    opt.env_threads = threads;
    const rlx::TrialOutcome t =
        rlx::train_trial(rlx::load_scenario(own_plant("cartpole_mujoco.yaml"), sets), 0, opt);
    REQUIRE(t.status == "ok");
    return std::vector<std::string>{rlx::test::read_file(t.dir + "/checkpoint.safetensors"),
                                    rlx::test::read_file(t.dir + "/episodes.csv")};
  };
  const auto serial = files(1);
  CHECK(!serial[0].empty());
  CHECK(files(3) == serial);
}

TEST_CASE("mujoco plant: the resolved config reloads the same plant from another directory",
          "[mujoco_plant][cli]") {
  rlx::test::TempDir dir("mujoco_train");
  std::string out;
  REQUIRE(rlx::test::run_rlx("train " + own_plant("cartpole_mujoco.yaml") +
                                 " --set 'learner={type: sac, hidden: [8, 8]}'"
                                 " --set train.steps=200 --out " +
                                 dir.str(),
                             out) == 0);
  const rlx::Scenario written = rlx::load_scenario(dir.str() + "/seed0/config.yaml");
  const rlx::Scenario asked = rlx::load_scenario(own_plant("cartpole_mujoco.yaml"));
  CHECK(written.plant == asked.plant);
  CHECK(written.plant.mujoco->model == own_plant("cartpole.xml"));
  // eval from the temporary directory: the checkpoint's scenario names the model absolutely.
  const int status =
      rlx::test::run_shell("cd " + dir.str() + " && " + RLX_BINARY +
                               " eval seed0/checkpoint.safetensors --episodes 1 2>&1",
                           out);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK_THAT(out, Catch::Contains("cartpole-mujoco-balance (sac after 200 steps)"));
  CHECK(rlx::test::run_rlx("list plants " + own_plant("cartpole_mujoco.yaml"), out) == 0);
  CHECK_THAT(out, Catch::Contains("dhinge") && Catch::Contains("pole_z") &&
                      Catch::Contains("[-10, 10] control of actuator u on joint slider"));
  CHECK(rlx::test::run_rlx("list plants", out) == 0);
  CHECK_THAT(out, Catch::Contains("mujoco ") && Catch::Contains("MJCF"));
}

TEST_CASE("a bad MuJoCo model is reported with MuJoCo's message and the file, exit 2",
          "[mujoco_plant][unit]") {
  rlx::test::TempDir dir("mujoco_bad");
  SECTION("a missing file") {
    const std::string e = load_error(mujoco_scenario(dir.str() + "/none.xml"));
    INFO(e);
    // MuJoCo 2.2's words for a missing file (tinyxml2's).
    CHECK(e == "bad.yaml:4:10: plant.model: MuJoCo could not load '" + dir.str() +
                   "/none.xml': XML parse error 3:\nError=XML_ERROR_FILE_NOT_FOUND ErrorID=3 "
                   "(0x3) Line number=0: filename=" +
                   dir.str() + "/none.xml");
  }
  SECTION("a malformed XML file") {
    rlx::test::write_text(
        dir.str() + "/broken.xml",
        "<mujoco>\n  <worldbody>\n    <body name='a'>\n  </worldbody>\n</mujoco>\n");
    const std::string e = load_error(mujoco_scenario(dir.str() + "/broken.xml"));
    INFO(e);
    CHECK_THAT(e, Catch::Contains("plant.model: MuJoCo could not load '" + dir.str() +
                                  "/broken.xml': XML parse error"));
  }
  SECTION("an MJCF error MuJoCo's compiler finds") {
    rlx::test::write_text(dir.str() + "/nojoint.xml",
                          "<mujoco><actuator><motor joint='nowhere'/></actuator></mujoco>\n");
    const std::string e = load_error(mujoco_scenario(dir.str() + "/nojoint.xml"));
    INFO(e);
    CHECK_THAT(e, Catch::Contains("nojoint.xml") && Catch::Contains("nowhere"));
  }
  SECTION("an unknown body") {
    const std::string e = load_error(mujoco_scenario(own_plant("cartpole.xml"), "[cart, pol]"));
    CHECK(e == "bad.yaml:5:18: plant.bodies[1]: '" + own_plant("cartpole.xml") +
                   "' has no body 'pol' (did you mean 'pole'?); bodies: world, cart, pole");
  }
  SECTION("a parameter: a mujoco plant has none") {
    const std::string e = load_error(
        "name: mj\nplant: {type: mujoco, model: x.xml, params: {m: 1}}\nenv: {observe: [x]}\n");
    CHECK_THAT(e, Catch::Contains("plant.params") && Catch::Contains("unknown key"));
  }
  SECTION("rlx train exits 2 and writes nothing") {
    const std::string scenario = dir.str() + "/s.yaml";
    rlx::test::write_text(scenario, mujoco_scenario("none.xml"));
    std::string out;
    CHECK(rlx::test::run_rlx("train " + scenario + " --out " + dir.str() + "/out", out) == 2);
    CHECK_THAT(out, Catch::Contains("s.yaml:4:10: plant.model: MuJoCo could not load '" +
                                    dir.str() + "/none.xml'"));
    CHECK(!std::filesystem::exists(dir.str() + "/out"));
  }
}

namespace {

// The last row of a trial's evals.csv: steps, mean_return, std_return, success_rate,
// mean_length.
std::vector<double> last_eval(const std::string& trial_dir) {
  const std::string text = rlx::test::read_file(trial_dir + "/evals.csv");
  const auto end = text.find_last_not_of('\n');
  const std::string line = text.substr(text.rfind('\n', end) + 1, end - text.rfind('\n', end));
  std::vector<double> v;
  std::size_t pos = 0;
  while (pos <= line.size()) {
    const auto comma = std::min(line.find(',', pos), line.size());
    v.push_back(std::stod(line.substr(pos, comma - pos)));
    pos = comma + 1;
  }
  return v;
}

}  // namespace

TEST_CASE("SAC trained on the MJCF cart-pole balances every evaluation episode",
          "[mujoco_plant][slow]") {
  // docs/extending.md: seeds 0, 1, 2 reach 442, 464 and 460 of 500 at 60k steps (47-50 s each on
  // the 2-core EPYC), every
  // evaluation episode running the full 500 steps.
  const rlx::test::TempDir dir("mujoco_sac");
  rlx::TrainOptions opt;
  opt.out_dir = dir.str();
  const rlx::TrialOutcome t = rlx::train_trial(
      rlx::load_scenario(own_plant("cartpole_mujoco.yaml"),
                         {"learner={type: sac, hidden: [64, 64]}", "train.steps=60000",
                          "train.eval={every: 10000, episodes: 10}"}),
      0, opt);
  REQUIRE(t.status == "ok");
  const auto e = last_eval(t.dir);
  REQUIRE(e.size() == 5);
  CHECK(e[0] == 60000);
  CHECK(e[4] == 500);  // mean episode length: no episode fell or left the track
  CHECK(e[1] >= 400);  // the 001 target for this task
}

TEST_CASE("the Furuta ode pendulum conserves its energy without friction and input",
          "[mujoco_plant][furuta]") {
  // A check of the hand-derived equations of scenarios/own_plant/furuta_ode.yaml: their
  // `energy` output (T + V of the same Lagrangian) stays constant along a large swing.
  const rlx::Scenario s =
      rlx::load_scenario(own_plant("furuta_ode.yaml"), {"plant.params.Dr=0", "plant.params.Dp=0"});
  const auto plant = rlx::make_plant(s.plant);
  rlx::IntegratorConfig ic;
  ic.method = "dp45";
  ic.rtol = 1e-11;
  ic.atol = 1e-12;
  auto integ = rlx::make_integrator(ic, plant->info());
  std::vector<double> x = {0.0, 2.5, 4.0, -3.0}, y(1);
  plant->outputs(nullptr, x.data(), y.data());
  const double e0 = y[0];
  double drift = 0.0, swing = 0.0;
  const double u = 0.0;
  for (int k = 0; k < 300; ++k) {
    integ->advance(*plant, 0.01 * k, 0.01, &u, x.data());
    plant->outputs(nullptr, x.data(), y.data());
    drift = std::max(drift, std::abs(y[0] - e0));
    swing = std::max(swing, std::abs(x[1]));
  }
  INFO("energy " << e0 << " J, drift " << drift << " J, max |alpha| " << swing);
  CHECK(swing > 3.0);                  // it swings through the bottom
  CHECK(drift < 1e-8 * std::abs(e0));  // measured 4.2e-13 J of 9.3e-3 J
  // and with friction it loses energy
  const rlx::Scenario f = rlx::load_scenario(own_plant("furuta_ode.yaml"));
  const auto damped = rlx::make_plant(f.plant);
  auto integ2 = rlx::make_integrator(ic, damped->info());
  std::vector<double> xd = {0.0, 2.5, 4.0, -3.0};
  for (int k = 0; k < 300; ++k) integ2->advance(*damped, 0.01 * k, 0.01, &u, xd.data());
  damped->outputs(nullptr, xd.data(), y.data());
  CHECK(y[0] < e0 - 1e-4);
}
