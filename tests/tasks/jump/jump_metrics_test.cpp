// Jump metrics (tasks/jump/jump_metrics.hpp) on hand-made run folders of the planar
// 10-dof/18-muscle model whose answers are known independently: a static stance carrying the
// body weight with ramped excitations (onsets known in closed form, jump height = minus the
// stance's pelvis drop computed by the pose helpers, peak force = body weight), a rigid rise
// at constant speed (take-off velocity and ballistic rise exact, lift-off found by bisection
// on the contact force), and a CVODES push-off (the re-simulation reproduces it; GRF/m - g
// agrees with the derivative of the COM velocity). Also the post step's applies test, the
// post step after `dynopt run`, and `dynopt jump metrics` on good and bad folders.
#include "tasks/jump/jump_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/components/register_engine.hpp"
#include "engine/config/config_loader.hpp"
#include "engine/config/registry.hpp"
#include "engine/core/names.hpp"
#include "engine/io/table_io.hpp"
#include "engine/study/post_steps.hpp"
#include "engine/study/study.hpp"
#include "tasks/examples/register_examples.hpp"
#include "tasks/jump/register_jump.hpp"
#include "tasks/musculoskeletal/register_musculoskeletal.hpp"
#include "tasks/musculoskeletal/simulate.hpp"
#include "tasks/musculoskeletal/static_equilibrium.hpp"
#include "tasks/results/run_folder.hpp"
#include "tests/support/cli.hpp"
#include "tests/support/test_files.hpp"

using namespace dynopt;
using namespace dynopt::tasks;
namespace fs = std::filesystem;
using dynopt::testing::slurp;
using dynopt::testing::TempDir;
using nlohmann::ordered_json;

namespace {

const double kG = 9.80665;

std::string planarModel() {
  return (fs::path(DYNOPT_SOURCE_DIR) / "configs/models/planar_10dof_18mus.yaml").string();
}

/// A planar jump task (cost: - com/apex_height at tf).
std::string jumpTask(const std::string& costs =
                         "    - { type: endpoint_value, variable: com/apex_height, at: final, "
                         "weight: -1.0 }\n") {
  return "name: jump\nplant:\n  type: musculoskeletal\n  model: " + planarModel() +
         "\nproblem:\n  time: { initial: 0.0, final: [0.05, 0.5] }\n"
         "  bounds: { \"e/*\": [0.01, 1.0] }\n"
         "  costs:\n" + costs +
         "transcription: { type: trapezoidal, intervals: 4 }\n"
         "solver: { type: ipopt, hessian: limited_memory, max_iterations: 1, progress: false }\n"
         "output: { report: false }\n";
}

class JumpMetricsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    registerEngine(reg);
    tasks::registerExamples(reg);
    tasks::registerMusculoskeletal(reg);
    tasks::registerJump(reg);
    cfg = tmp.write("task.yaml", jumpTask());
    const LoadedTask t = loadTask(cfg, {}, reg);
    PlantContext ctx;
    ctx.base_dir = tmp.path;
    setup = buildMusculoskeletalSetup(t.config.plant.as<MusculoskeletalPlantConfig>(), ctx);
    nq = setup.plant->numCoordinates();
    ty = setup.skeleton.coordinateIndex("pelvis_ty");
  }
  /// A run folder `name` holding the task, a summary and the trajectory.
  fs::path folder(const std::string& name, const Trajectory& tr) {
    const fs::path d = tmp.path / name;
    fs::create_directories(d);
    fs::copy_file(cfg, d / "config.resolved.yaml");
    std::ofstream(d / "summary.json") << "{\"status\": \"converged\", \"converged\": true}\n";
    std::ofstream s(d / "states.csv"), c(d / "controls.csv");
    writeCsv(s, stateTable(tr));
    writeCsv(c, controlTable(tr));
    return d;
  }
  /// Rows at times t, every row the state x, controls e.
  Trajectory constant(const std::vector<double>& t, const Eigen::VectorXd& x, double e) const {
    Trajectory tr;
    tr.time = t;
    tr.state_names = setup.plant->stateNames();
    tr.control_names = setup.plant->controlNames();
    tr.states = x.transpose().replicate(static_cast<int>(t.size()), 1);
    tr.controls = Eigen::MatrixXd::Constant(static_cast<int>(t.size()),
                                            setup.plant->numControls(), e);
    tr.parameters = Eigen::VectorXd(0);
    return tr;
  }
  int control(const std::string& muscle) const {
    return indexOf(setup.plant->controlNames(), "e/" + muscle);
  }
  /// grf/total/y at one state.
  double fy(const Eigen::VectorXd& x) const {
    Trajectory one = constant({0.0}, x, 0.01);
    return evaluateOutputs(*setup.plant, one, {"grf/total/y"})[0][0];
  }
  double comY(const Eigen::VectorXd& x) const {
    Trajectory one = constant({0.0}, x, 0.01);
    return evaluateOutputs(*setup.plant, one, {"com/y"})[0][0];
  }
  RegistrySet reg;
  TempDir tmp{"dynopt_jump"};
  fs::path cfg;
  MusculoskeletalSetup setup;
  int nq = 0, ty = -1;
};

std::vector<double> grid(double t0, double t1, int n) {
  std::vector<double> t(n + 1);
  for (int k = 0; k <= n; ++k) t[k] = t0 + (t1 - t0) * k / n;
  return t;
}

}  // namespace

TEST(JumpMetricsParts, CrossingsAndGroups) {
  const std::vector<double> t = {0.0, 1.0, 2.0, 3.0};
  EXPECT_DOUBLE_EQ(*firstCrossing(t, {0.0, 0.2, 0.6, 1.0}, 0.5), 1.75);
  EXPECT_DOUBLE_EQ(*firstCrossing(t, {0.9, 0.2, 0.6, 1.0}, 0.5), 0.0);  // starts above
  EXPECT_FALSE(firstCrossing(t, {0.0, 0.5, 0.5, 0.1}, 0.5).has_value());  // never exceeds
  // lift-off: force from 105 N to -95 N between t = 1 and 2 crosses 5 N at 1.5
  const Liftoff lo = findLiftoff(t, {200, 105, -95, 0}, {1, 2, 3, 4}, {0, 1, 3, 3}, kG);
  EXPECT_TRUE(lo.lifted_off);
  EXPECT_DOUBLE_EQ(lo.time, 1.5);
  EXPECT_DOUBLE_EQ(lo.height, 2.5);
  EXPECT_DOUBLE_EQ(lo.velocity, 2.0);
  EXPECT_DOUBLE_EQ(lo.apex, 2.5 + 4.0 / (2.0 * kG));
  EXPECT_EQ(lo.last_row, 1);
  const Liftoff never = findLiftoff(t, {200, 105, 95, 10}, {1, 2, 3, 4}, {0, 1, -3, -1}, kG);
  EXPECT_FALSE(never.lifted_off);
  EXPECT_DOUBLE_EQ(never.time, 3.0);
  EXPECT_DOUBLE_EQ(never.apex, 4.0);  // falling: no ballistic rise
  // a bounce (10 ms below 5 N) is not lift-off; the flight from 0.0495 s is
  const std::vector<double> tb = {0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07};
  const std::vector<double> fb = {700, 0, 700, 900, 100, 0, 0, 0}, yb(8, 1.0), vb(8, 1.5);
  const Liftoff b = findLiftoff(tb, fb, yb, vb, kG);
  EXPECT_TRUE(b.lifted_off);
  EXPECT_NEAR(b.time, 0.04 + 0.01 * 95.0 / 100.0, 1e-15);
  EXPECT_EQ(b.last_row, 4);
  // a run that ends with F_y = 5 N exactly ends in flight (a lift-off constraint F_y(tf) <= 5)
  const Liftoff e = findLiftoff(t, {200, 105, 50, 5}, {1, 2, 3, 4}, {0, 1, 3, 3}, kG);
  EXPECT_TRUE(e.lifted_off);
  EXPECT_DOUBLE_EQ(e.time, 3.0);
  EXPECT_EQ(e.last_row, 2);
  for (const char* m : {"ercspn_r"}) EXPECT_EQ(extensorGroup(m), "back");
  for (const char* m : {"glut_max1_l", "hamstrings_r", "bifemlh_r", "semimem_l"})
    EXPECT_EQ(extensorGroup(m), "hip") << m;
  for (const char* m : {"vasti_r", "vas_int_l", "rect_fem_r"}) EXPECT_EQ(extensorGroup(m), "knee");
  for (const char* m : {"soleus_r", "med_gas_l", "gastroc_r"}) EXPECT_EQ(extensorGroup(m), "ankle");
  for (const char* m : {"tib_ant_r", "iliopsoas_r", "bifemsh_r", "glut_med1_r"})
    EXPECT_EQ(extensorGroup(m), "") << m;
}

TEST_F(JumpMetricsTest, StaticStanceWithRampedExcitations) {
  // upright (every coordinate 0) and lowered until the contacts carry the body weight
  const Eigen::VectorXd q_touch = lowerOntoGround(setup, Eigen::VectorXd::Zero(nq), 0.0);
  const Eigen::VectorXd q = lowerToCarryWeight(setup, Eigen::VectorXd::Zero(nq));
  const double drop = q_touch[ty] - q[ty];
  ASSERT_GT(drop, 1e-5);  // the contacts sink in under the weight
  const Eigen::VectorXd x = restingState(setup, q, Eigen::VectorXd::Constant(18, 0.01));
  const std::vector<double> t = grid(0.0, 0.3, 30);  // rows every 10 ms
  Trajectory tr = constant(t, x, 0.01);
  // ramps e = 0.01 + 10 (t - s) from s (a row), clamped to [0.01, 1]: 0.5 is crossed at s + 0.049
  const std::map<std::string, double> start = {{"glut_max_r", 0.05}, {"hamstrings_l", 0.08},
                                               {"vasti_r", 0.06},    {"rect_fem_l", 0.12},
                                               {"soleus_r", 0.10},   {"gastroc_l", 0.15}};
  for (const auto& [m, s] : start)
    for (int k = 0; k < tr.size(); ++k)
      tr.controls(k, control(m)) = std::clamp(0.01 + 10.0 * (t[k] - s), 0.01, 1.0);
  tr.controls.col(control("tib_ant_r")).setConstant(0.5);  // at, never above, the threshold
  const fs::path d = folder("stance", tr);
  const ordered_json j = writeJumpMetrics(d, reg, {.resimulate = false});

  // heights: the COM moves with the pelvis (a pure translation), so apex - standing = -drop
  EXPECT_NEAR(j["jump_height_m"].get<double>(), -drop, 1e-12);
  EXPECT_NEAR(j["standing_com_height_m"].get<double>(), comY(x) + drop, 1e-12);
  EXPECT_NEAR(j["jump_height_from_squat_m"].get<double>(), 0.0, 1e-14);
  EXPECT_EQ(j["ballistic_rise_m"].get<double>(), 0.0);
  EXPECT_EQ(j["takeoff_velocity_m_s"].get<double>(), 0.0);
  EXPECT_FALSE(j["lifted_off"].get<bool>());
  EXPECT_DOUBLE_EQ(j["liftoff_time_s"].get<double>(), 0.3);
  // forces: the body weight, nothing fore-aft at rest, no acceleration
  const double w = setup.plant->totalMass() * kG;
  EXPECT_NEAR(j["body_weight_N"].get<double>(), w, 1e-9);
  EXPECT_NEAR(j["peak_vertical_grf_bw"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(j["peak_vertical_grf_N"].get<double>(), w, 1e-6 * w);
  EXPECT_LT(j["peak_fore_aft_grf_N"].get<double>(), 1e-6 * w);
  EXPECT_NEAR(j["peak_com_acceleration_m_s2"].get<double>(), 0.0, 1e-5);
  EXPECT_NEAR(j["peak_com_acceleration_fd_m_s2"].get<double>(), 0.0, 1e-12);
  // onsets
  for (const auto& [m, s] : start)
    EXPECT_NEAR(j["onset_time_s"][m].get<double>(), s + 0.049, 1e-12) << m;
  EXPECT_TRUE(j["onset_time_s"]["tib_ant_r"].is_null());
  EXPECT_TRUE(j["onset_time_s"]["iliopsoas_r"].is_null());
  EXPECT_EQ(j["onset_threshold"].get<double>(), 0.5);
  const auto& g = j["extensor_groups"];
  EXPECT_FALSE(g.contains("back"));  // the planar model has no erector spinae
  EXPECT_NEAR(g["hip"]["onset_time_s"].get<double>(), 0.099, 1e-12);
  EXPECT_NEAR(g["knee"]["onset_time_s"].get<double>(), 0.109, 1e-12);
  EXPECT_NEAR(g["ankle"]["onset_time_s"].get<double>(), 0.149, 1e-12);
  EXPECT_EQ(g["hip"]["muscles"],
            (ordered_json{"hamstrings_r", "glut_max_r", "hamstrings_l", "glut_max_l"}));
  EXPECT_EQ(j["extensor_group_order"], (ordered_json{"hip", "knee", "ankle"}));
  EXPECT_TRUE(j["proximal_to_distal"].get<bool>());
  EXPECT_DOUBLE_EQ(j["paper"]["jump_height_m"].get<double>(), 0.369);
  EXPECT_FALSE(j.contains("resimulation"));

  // the files: grf.csv columns per foot and total, total = sum of the feet
  const Table grf = readTable(d / "grf.csv");
  EXPECT_EQ(grf.columns, (std::vector<std::string>{"time", "grf/right/x", "grf/right/y",
                                                   "grf/right/z", "grf/left/x", "grf/left/y",
                                                   "grf/left/z", "grf/total/x", "grf/total/y",
                                                   "grf/total/z"}));
  ASSERT_EQ(grf.rows(), 31);
  for (int k = 0; k < grf.rows(); ++k) {
    EXPECT_NEAR(grf.data(k, 2) + grf.data(k, 5), grf.data(k, 8), 1e-9);
    EXPECT_NEAR(grf.data(k, 8), w, 1e-6 * w);
  }
  for (const char* f : {"jump_grf.svg", "jump_angles.svg", "jump_excitations.svg"}) {
    const std::string s = slurp(d / f);
    EXPECT_EQ(s.rfind("<svg", 0), 0u) << f;
  }
  EXPECT_NE(slurp(d / "jump_angles.svg").find("knee_angle_r"), std::string::npos);
  EXPECT_EQ(slurp(d / "jump_angles.svg").find("knee_angle_l"), std::string::npos);  // twin
  EXPECT_EQ(slurp(d / "jump_angles.svg").find("pelvis_ty"), std::string::npos);  // metres
  EXPECT_NE(slurp(d / "jump_excitations.svg").find("soleus_r (ankle)"), std::string::npos);
  EXPECT_EQ(slurp(d / "jump_excitations.svg").find("tib_ant_r"), std::string::npos);

  // the ankle first: not proximal to distal
  for (int k = 0; k < tr.size(); ++k)
    tr.controls(k, control("soleus_l")) = std::clamp(0.01 + 10.0 * (t[k] - 0.0), 0.01, 1.0);
  const ordered_json j2 = computeJumpMetrics(folder("ankle_first", tr), reg,
                                             {.resimulate = false}).metrics;
  EXPECT_EQ(j2["extensor_group_order"], (ordered_json{"ankle", "hip", "knee"}));
  EXPECT_FALSE(j2["proximal_to_distal"].get<bool>());
}

TEST_F(JumpMetricsTest, RigidRiseAtConstantSpeed) {
  // the whole body rises from the weight-carrying stance at 0.1 m/s: the contact force falls
  // to zero as the spheres leave the ground
  const Eigen::VectorXd q = lowerToCarryWeight(setup, Eigen::VectorXd::Zero(nq));
  Eigen::VectorXd x0 = restingState(setup, q, Eigen::VectorXd::Constant(18, 0.01));
  const double v0 = 0.1;
  x0[nq + ty] = v0;
  const std::vector<double> t = grid(0.0, 0.06, 600);  // rows every 0.1 ms
  Trajectory tr = constant(t, x0, 0.01);
  const auto state = [&](double s) {
    Eigen::VectorXd x = x0;
    x[ty] += v0 * s;
    return x;
  };
  for (int k = 0; k < tr.size(); ++k) tr.states.row(k) = state(t[k]).transpose();
  const ordered_json j = computeJumpMetrics(folder("rise", tr), reg, {.resimulate = false}).metrics;
  // lift-off where F_y = 5 N, by bisection on the exact motion (F_y decreases as it rises)
  double lo = 0.0, hi = 0.06;
  ASSERT_GT(fy(state(lo)), 5.0);
  ASSERT_LT(fy(state(hi)), 5.0);
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (fy(state(mid)) > 5.0 ? lo : hi) = mid;
  }
  const double t_lo = j["liftoff_time_s"].get<double>();
  EXPECT_TRUE(j["lifted_off"].get<bool>());
  EXPECT_NEAR(t_lo, lo, 2e-5) << "bisection " << lo;  // a fifth of the row spacing
  EXPECT_NEAR(j["takeoff_velocity_m_s"].get<double>(), v0, 1e-12);
  EXPECT_NEAR(j["ballistic_rise_m"].get<double>(), v0 * v0 / (2.0 * kG), 1e-15);
  const double y0 = comY(x0);
  EXPECT_NEAR(j["apex_com_height_m"].get<double>(), y0 + v0 * t_lo + v0 * v0 / (2 * kG), 1e-12);
  EXPECT_NEAR(j["jump_height_from_squat_m"].get<double>(), v0 * t_lo + v0 * v0 / (2 * kG),
              1e-12);
  // the peak force is the first row's (it only falls) and counts rows up to lift-off only
  EXPECT_NEAR(j["peak_vertical_grf_N"].get<double>(), fy(x0), 1e-9 * fy(x0));
  EXPECT_DOUBLE_EQ(j["peak_vertical_grf_time_s"].get<double>(), 0.0);
}

TEST_F(JumpMetricsTest, PushOffByCvodesIsReproducedByTheResimulation) {
  // a crouch, lowered onto its contacts, with the extensors fully excited for 0.25 s
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq);
  const auto& sk = setup.skeleton;
  for (const char* s : {"_r", "_l"}) {
    q[sk.coordinateIndex(std::string("hip_flexion") + s)] = 0.9;
    q[sk.coordinateIndex(std::string("knee_angle") + s)] = -1.2;
    q[sk.coordinateIndex(std::string("ankle_angle") + s)] = 0.35;
  }
  q = lowerToCarryWeight(setup, q);
  const Eigen::VectorXd x0 = restingState(setup, q, Eigen::VectorXd::Constant(18, 0.01));
  PiecewiseLinearControl u = constantExcitation(18, 0.01);
  for (const auto& m : setup.model.muscles)
    if (!extensorGroup(m.name).empty() && m.name.rfind("rect_fem", 0) != 0)
      u.values.col(control(m.name)).setConstant(1.0);
  SimulationSettings ss;
  ss.duration = 0.25;
  ss.output_step = 0.001;
  const SimulationResult sim = simulate(setup, x0, u, ss);
  ASSERT_TRUE(sim.completed) << sim.failure;
  const fs::path d = folder("pushoff", sim.trajectory);
  const ordered_json j = writeJumpMetrics(d, reg);
  // lift-off after the push (not at the bounce in the first milliseconds), upwards
  EXPECT_TRUE(j["lifted_off"].get<bool>());
  EXPECT_GT(j["liftoff_time_s"].get<double>(), 0.1);
  EXPECT_GT(j["takeoff_velocity_m_s"].get<double>(), 0.5);
  // Newton's law: GRF / m - g against the derivative of the COM velocity on the 1 ms grid,
  // and the impulse of F_y - m g against the change of momentum
  const double a = j["peak_com_acceleration_m_s2"].get<double>();
  EXPECT_GT(a, 5.0);
  EXPECT_NEAR(j["peak_com_acceleration_fd_m_s2"].get<double>(), a, 0.03 * a);
  const double dp = j["momentum_change_N_s"].get<double>();
  EXPECT_GT(dp, 30.0);
  EXPECT_NEAR(j["net_vertical_impulse_N_s"].get<double>(), dp, 0.005 * dp);
  // the re-simulation integrates the same controls from the same state
  const auto& r = j["resimulation"];
  ASSERT_TRUE(r["completed"].get<bool>());
  EXPECT_NEAR(r["apex_difference_m"].get<double>(), 0.0, 1e-4);
  EXPECT_TRUE(r["within_1cm"].get<bool>());
  EXPECT_LT(r["max_coordinate_difference"].get<double>(), 1e-3);
  EXPECT_NEAR(r["takeoff_velocity_m_s"].get<double>(), j["takeoff_velocity_m_s"].get<double>(),
              1e-3);
}

TEST_F(JumpMetricsTest, ResimulationOfAnImplicitPlantIntegratesThePhysics) {
  // the same push-off stored as the run of an implicit-multibody plant whose acceleration
  // controls qdd/* are all zero: integrating them would keep the body at rest, the explicit
  // forward dynamics reproduces the push
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq);
  const auto& sk = setup.skeleton;
  for (const char* s : {"_r", "_l"}) {
    q[sk.coordinateIndex(std::string("hip_flexion") + s)] = 0.9;
    q[sk.coordinateIndex(std::string("knee_angle") + s)] = -1.2;
    q[sk.coordinateIndex(std::string("ankle_angle") + s)] = 0.35;
  }
  q = lowerToCarryWeight(setup, q);
  const Eigen::VectorXd x0 = restingState(setup, q, Eigen::VectorXd::Constant(18, 0.01));
  PiecewiseLinearControl u = constantExcitation(18, 0.01);
  for (const auto& m : setup.model.muscles)
    if (extensorGroup(m.name) == "knee") u.values.col(control(m.name)).setConstant(1.0);
  SimulationSettings ss;
  ss.duration = 0.1;
  ss.output_step = 0.002;
  const SimulationResult sim = simulate(setup, x0, u, ss);
  ASSERT_TRUE(sim.completed) << sim.failure;
  const fs::path d = tmp.path / "implicit";
  fs::create_directories(d);
  std::string task = slurp(cfg);
  task.replace(task.find("\nproblem:"), 9, "\n  implicit_multibody: true\nproblem:");
  std::ofstream(d / "config.resolved.yaml") << task;
  std::ofstream(d / "summary.json") << "{}\n";
  Trajectory tr = sim.trajectory;
  Table c = controlTable(tr);
  for (const auto& name : sk.coordinateNames()) c.columns.push_back("qdd/" + name);
  c.data.conservativeResize(Eigen::NoChange, c.data.cols() + nq);
  c.data.rightCols(nq).setZero();
  std::ofstream s(d / "states.csv"), cs(d / "controls.csv");
  writeCsv(s, stateTable(tr));
  writeCsv(cs, c);
  s.close();
  cs.close();
  const ordered_json j = computeJumpMetrics(d, reg).metrics;
  const auto& r = j["resimulation"];
  ASSERT_TRUE(r["completed"].get<bool>());
  EXPECT_NE(r["method"].get<std::string>().find("explicit forward dynamics"), std::string::npos);
  EXPECT_GT(j["apex_com_height_m"].get<double>() - j["com_height_t0_m"].get<double>(), 0.01);
  EXPECT_NEAR(r["apex_difference_m"].get<double>(), 0.0, 1e-4);
  EXPECT_LT(r["max_coordinate_difference"].get<double>(), 1e-3);
}

TEST_F(JumpMetricsTest, PostStepAppliesToJumpTasksOnly) {
  const auto applies = [&](const std::string& text) {
    return isJumpTask(loadTask(tmp.write("a.yaml", text), {}, reg).config);
  };
  EXPECT_TRUE(applies(jumpTask()));
  EXPECT_TRUE(applies(jumpTask(
      "    - { type: integral_of_square, variables: [\"e/*\"], weight: 1.0e-3 }\n"
      "    - { type: endpoint_value, variable: com/apex_height, weight: -1.0 }\n")));
  EXPECT_FALSE(applies(jumpTask("    - { type: endpoint_value, variable: com/y, weight: -1 }\n")));
  EXPECT_FALSE(applies(dynopt::testing::kDoubleIntegratorTask));
  bool listed = false;
  for (const auto& s : postSteps(reg)) listed = listed || s.name == "jump_metrics";
  EXPECT_TRUE(listed);
}

TEST_F(JumpMetricsTest, RunsAfterAJumpRun) {
  const RunOutcome out = dynopt::testing::runTaskText(reg, jumpTask(), tmp.path / "run");
  EXPECT_TRUE(out.failed_post_steps.empty());
  const fs::path d = tmp.path / "run";
  for (const char* f : {"jump_metrics.json", "grf.csv", "jump_grf.svg", "jump_angles.svg",
                        "jump_excitations.svg"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  const ordered_json j = ordered_json::parse(slurp(d / "jump_metrics.json"));
  EXPECT_TRUE(j.contains("resimulation"));
  EXPECT_EQ(j["rows"].get<int>(), 5);
  // and not after other runs
  const RunOutcome di = dynopt::testing::runTaskText(reg, dynopt::testing::kDoubleIntegratorTask,
                                                      tmp.path / "di");
  EXPECT_EQ(di.exit_code, 0);
  EXPECT_FALSE(fs::exists(tmp.path / "di" / "jump_metrics.json"));
}

TEST_F(JumpMetricsTest, CommandLineGoodAndBadFolders) {
  const Eigen::VectorXd q = lowerToCarryWeight(setup, Eigen::VectorXd::Zero(nq));
  const Eigen::VectorXd x = restingState(setup, q, Eigen::VectorXd::Constant(18, 0.01));
  const fs::path good = folder("good", constant(grid(0.0, 0.1, 10), x, 0.01));
  using dynopt::testing::runDynopt;
  const auto r = runDynopt(tmp.path, "jump metrics --no-resimulation good");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("good: jump height"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(good / "jump_metrics.json"));

  const auto files = [](const fs::path& dir) {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(dir)) v.push_back(e.path().filename());
    std::sort(v.begin(), v.end());
    return v;
  };
  // a missing column: exit 2, the file named, nothing written (neither folder)
  fs::copy(good, tmp.path / "bad", fs::copy_options::recursive);
  for (const char* f : {"jump_metrics.json", "grf.csv", "jump_grf.svg", "jump_angles.svg",
                        "jump_excitations.svg"})
    fs::remove(tmp.path / "bad" / f);
  std::string st = slurp(tmp.path / "bad" / "states.csv");
  st.replace(st.find("q/knee_angle_r"), 14, "q/knee_angle_x");
  std::ofstream(tmp.path / "bad" / "states.csv") << st;
  fs::remove(good / "jump_metrics.json");
  const auto before_bad = files(tmp.path / "bad"), before_good = files(good);
  const auto b = runDynopt(tmp.path, "jump metrics good bad");
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("states.csv: no column 'q/knee_angle_r'"), std::string::npos) << b.err;
  EXPECT_EQ(files(tmp.path / "bad"), before_bad);
  EXPECT_EQ(files(good), before_good);
  // not a folder; not a musculoskeletal run; a bad key in config.resolved.yaml
  EXPECT_EQ(runDynopt(tmp.path, "jump metrics nothing").code, 2);
  ASSERT_EQ(dynopt::testing::runTaskText(reg, dynopt::testing::kDoubleIntegratorTask,
                                         tmp.path / "di")
                .exit_code,
            0);
  const auto di_before = files(tmp.path / "di");
  const auto di = runDynopt(tmp.path, "jump metrics di");
  EXPECT_EQ(di.code, 2);
  EXPECT_NE(di.err.find("plant.type"), std::string::npos) << di.err;
  EXPECT_EQ(files(tmp.path / "di"), di_before);
  fs::copy(good, tmp.path / "cfg", fs::copy_options::recursive);
  std::ofstream(tmp.path / "cfg" / "config.resolved.yaml", std::ios::app) << "bogus_key: 1\n";
  const auto c = runDynopt(tmp.path, "jump metrics cfg");
  EXPECT_EQ(c.code, 2);
  EXPECT_NE(c.err.find("config.resolved.yaml:"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("bogus_key"), std::string::npos) << c.err;
  // usage errors
  EXPECT_EQ(runDynopt(tmp.path, "jump").code, 2);
  const auto u = runDynopt(tmp.path, "jump metrix good");
  EXPECT_EQ(u.code, 2);
  EXPECT_NE(u.err.find("did you mean 'metrics'"), std::string::npos) << u.err;
  EXPECT_EQ(runDynopt(tmp.path, "jump metrics").code, 2);
  EXPECT_EQ(runDynopt(tmp.path, "jump metrics --bogus good").code, 2);
  EXPECT_EQ(runDynopt(tmp.path, "jump metrics --help").code, 0);
}

TEST_F(JumpMetricsTest, SimulateFoldersAreMeasuredToo) {
  // a dynopt simulate folder, and a run folder holding the same motion
  using dynopt::testing::runDynopt;
  const auto s = runDynopt(tmp.path, "simulate '" + planarModel() +
                                         "' --constant 0.2 --duration 0.05 --on-ground -o sim");
  ASSERT_EQ(s.code, 0) << s.err;
  const fs::path sim = tmp.path / "sim", run = tmp.path / "run";
  fs::create_directories(run);
  fs::copy_file(cfg, run / "config.resolved.yaml");
  fs::copy_file(sim / "states.csv", run / "states.csv");
  fs::copy_file(sim / "controls.csv", run / "controls.csv");
  std::ofstream(run / "summary.json") << "{}\n";
  const std::string grf_before = slurp(sim / "grf.csv");
  const auto r = runDynopt(tmp.path, "jump metrics sim");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(sim / "grf.csv"), grf_before);  // the simulation's own file is kept
  const ordered_json a = ordered_json::parse(slurp(sim / "jump_metrics.json"));
  const ordered_json b = computeJumpMetrics(run, reg, {.resimulate = false}).metrics;
  EXPECT_EQ(a["source"], "dynopt simulate");
  EXPECT_EQ(b["source"], "dynopt run");
  EXPECT_FALSE(a.contains("resimulation"));
  for (const char* k : {"jump_height_m", "standing_com_height_m", "peak_vertical_grf_N",
                        "peak_fore_aft_grf_N", "liftoff_time_s", "takeoff_velocity_m_s"})
    EXPECT_DOUBLE_EQ(a[k].get<double>(), b[k].get<double>()) << k;
  EXPECT_EQ(a["onset_time_s"], b["onset_time_s"]);
  // a simulate folder whose states do not match its model
  std::string st = slurp(sim / "states.csv");
  st.replace(st.find("q/knee_angle_r"), 14, "q/knee_angle_x");
  std::ofstream(sim / "states.csv") << st;
  fs::remove(sim / "jump_metrics.json");
  const auto bad = runDynopt(tmp.path, "jump metrics sim");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("states.csv: no column 'q/knee_angle_r'"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(sim / "jump_metrics.json"));
}
