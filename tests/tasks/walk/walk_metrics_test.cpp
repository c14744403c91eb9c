// Walk metrics of a result folder (tasks/walk/walk_metrics.hpp): a synthetic half cycle of the
// planar model written as a run folder (no solve) with known kinematics and excitations — the
// right leg straight with its foot 1.5 mm into the ground over 62 % of the stride, its knee
// flexed 60 deg in swing, the pelvis moving at 1.3 m/s — read back by computeWalkMetrics, the
// walk_metrics post step and `dynopt walk metrics DIR`; which tasks count as walks; bad
// folders are errors (exit 2) that write nothing.
#include "tasks/walk/walk_metrics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "engine/components/register_engine.hpp"
#include "engine/config/config_loader.hpp"
#include "engine/io/result_writer.hpp"
#include "engine/study/post_steps.hpp"
#include "engine/study/study.hpp"
#include "tasks/examples/register_examples.hpp"
#include "tasks/musculoskeletal/register_musculoskeletal.hpp"
#include "tasks/results/run_folder.hpp"
#include "tasks/walk/register_walk.hpp"
#include "tests/support/cli.hpp"
#include "tests/support/model_files.hpp"
#include "tests/support/test_files.hpp"

using namespace dynopt;
using namespace dynopt::tasks;
namespace fs = std::filesystem;
using dynopt::testing::TempDir;

namespace {

constexpr double kT = 0.55, kV = 1.3, kStance = 62.0;
constexpr int kIntervals = 110;

std::string walkTask(bool symmetric = true) {
  return "name: walk_test\nplant:\n  type: musculoskeletal\n  model: " +
         dynopt::testing::kPlanarModel.string() +
         "\nproblem:\n  time: { initial: 0.0, final: [0.4, 0.7] }\n"
         "  costs:\n    - { type: plant_output, output: metabolic_rate_with_basal, normalise: "
         "displacement, displacement: { state: q/pelvis_tx } }\n"
         "  endpoint_constraints:\n    - { type: periodic, states: ['?/pelvis_tilt', "
         "'?/pelvis_ty', 'v/pelvis_tx'" +
         std::string(symmetric ? "], map: [ { from: '*_r', to: '*_l' }, { from: '*_l', to: "
                                 "'*_r' } ] }\n"
                               : ", '*_r', '*_l'] }\n") +
         "transcription: { type: trapezoidal, intervals: " + std::to_string(kIntervals) +
         " }\nsolver: { type: ipopt, hessian: limited_memory }\n";
}

/// 0.05 + 0.5 w(p), w a trapezoid rising over [a - 1, a + 1], falling over [b - 1, b + 1]
/// (periodic), crossing the 25 % level at a - 0.5 and b + 0.5.
double pulse(double p, double a, double b) {
  const double L = std::fmod(b - a + 100.0, 100.0), g = std::fmod(p - a + 101.0, 100.0);
  const double w = g < 2.0 ? g / 2.0 : g <= L ? 1.0 : g < L + 2.0 ? 1.0 - (g - L) / 2.0 : 0.0;
  return 0.05 + 0.5 * w;
}

class WalkMetricsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    REQUIRE_MODEL(dynopt::testing::kPlanarModel);
    registerEngine(reg);
    registerExamples(reg);
    registerMusculoskeletal(reg);
    registerWalk(reg);
  }
  LoadedTask task(const std::string& text) {
    return readTask(parseYaml(text, (dir.path / "task.yaml").string()), reg,
                    dir.path / "task.yaml");
  }
  /// The synthetic half cycle written as run folder `name`, the pelvis `lift` m higher.
  fs::path writeRun(const std::string& name, double lift = 0.0) {
    const LoadedTask t = task(walkTask());
    Study study(t, reg, [](const std::string&) {});
    const Plant& plant = *study.problem().plant;
    Trajectory tr;
    tr.state_names = plant.stateNames();
    tr.control_names = plant.controlNames();
    const int n = kIntervals + 1;
    for (int k = 0; k < n; ++k) tr.time.push_back(kT * k / kIntervals);
    tr.states = Eigen::MatrixXd::Zero(n, plant.numStates());
    tr.controls = Eigen::MatrixXd::Constant(n, plant.numControls(), 0.02);
    const auto col = [&](const std::vector<std::string>& names, const std::string& s) {
      const auto it = std::find(names.begin(), names.end(), s);
      EXPECT_NE(it, names.end()) << s;
      return static_cast<int>(it - names.begin());
    };
    for (int i = 0; i < plant.numStates(); ++i)
      if (tr.state_names[i].rfind("a/", 0) == 0) tr.states.col(i).setConstant(0.1);
    // the deepest contact sphere of a straight leg 1.5 mm below the ground
    std::vector<std::string> clear;
    for (const auto& o : plant.outputNames())
      if (o.rfind("contact_clearance/", 0) == 0) clear.push_back(o);
    Trajectory pose = tr;
    const auto c0 = evaluateOutputs(plant, pose, clear);
    double lowest = 1e9;
    for (const auto& c : c0) lowest = std::min(lowest, c[0]);
    const double height = -lowest - 1.5e-3 + lift;
    for (int k = 0; k < n; ++k) {
      const double t = tr.time[k];
      tr.states(k, col(tr.state_names, "q/pelvis_ty")) = height;
      tr.states(k, col(tr.state_names, "q/pelvis_tx")) = 0.1 + kV * t;
      for (const auto& [side, shift] : {std::pair{"_r", 0.0}, std::pair{"_l", 50.0}}) {
        const double p = std::fmod(100.0 * t / (2.0 * kT) + shift, 100.0);
        const double flex = p < kStance ? 0.0 : 60.0;
        tr.states(k, col(tr.state_names, std::string("q/knee_angle") + side)) =
            -flex * std::numbers::pi / 180.0;
        tr.controls(k, col(tr.control_names, std::string("e/soleus") + side)) =
            pulse(p, 10.0, 50.0);
      }
    }
    Solution s;
    s.name = "walk_test";
    s.status = "converged";
    s.converged = true;
    s.final_time = kT;
    s.trajectory = tr;
    const fs::path d = dir.path / name;
    writeResultFolder(d, s, resolvedYaml(t.config), {});
    return d;
  }
  TempDir dir;
  RegistrySet reg;
};

}  // namespace

TEST_F(WalkMetricsTest, KnownValuesOfASyntheticHalfCycle) {
  const fs::path d = writeRun("r");
  const WalkMetricsFiles f = computeWalkMetrics(d, reg);
  const auto& j = f.metrics;
  EXPECT_NEAR(j["speed_m_per_min"].get<double>(), 60.0 * kV, 1e-9);
  EXPECT_NEAR(j["stride_length_m"].get<double>(), 2.0 * kV * kT, 1e-12);
  EXPECT_NEAR(j["cadence_steps_per_min"].get<double>(), 60.0 / kT, 1e-9);
  // the knee flexes from one row to the next, so heel strike and toe-off fall within a row
  // (0.45 % of the stride) of the rows where the foot lands and lifts, on the swing side (the
  // 20 N threshold is ~1 % of the stance force): heel strike in the stride's last row interval,
  // stance from 62 % less a row to 62 % plus two rows (the rows with p < 62 % stand)
  const double row = 100.0 / (2 * kIntervals);
  const double hs = 100.0 * j["heel_strike_time_s"].get<double>() / (2.0 * kT);  // % of stride
  EXPECT_GE(hs, 100.0 - row);
  EXPECT_LT(hs, 100.0);
  EXPECT_GE(100.0 * j["stance_fraction"].get<double>(), kStance - row);
  EXPECT_LE(100.0 * j["stance_fraction"].get<double>(), kStance + 2.0 * row);
  EXPECT_NEAR(j["knee_flexion_swing_peak_deg"].get<double>(), 60.0, 1e-9);
  // (the stance peak of this step-shaped knee is the interpolation across heel strike; the
  // analytic stride of gait_cycle_test.cpp checks the stance peak)
  EXPECT_TRUE(j["pelvis_lateral_excursion_m"].is_null()) << "planar: no pelvis_tz";
  // the metabolic rate is the trapezoid of the plant output over the rows, per kg
  const MusculoskeletalRun run = readMusculoskeletalRun(d, reg);
  const auto E = evaluateOutputs(run.plant(), run.run.trajectory, {"metabolic_rate_with_basal"});
  double energy = 0.0;
  for (int k = 0; k < kIntervals; ++k) energy += 0.5 * kT / kIntervals * (E[0][k] + E[0][k + 1]);
  const double mass = run.plant().totalMass();
  EXPECT_NEAR(j["metabolic_rate_W_per_kg"].get<double>(), energy / (kT * mass), 1e-9);
  EXPECT_NEAR(j["cost_of_transport_J_per_kg_m"].get<double>(), energy / (mass * kV * kT), 1e-9);
  EXPECT_NEAR(j["body_mass_kg"].get<double>(), mass, 1e-12);
  // the soleus pulse: right on [9.5, 50.5] % of the stride from the rows' heel strike, rebuilt
  // from both sides; the detected heel strike is (100 - hs) % earlier
  const auto& sol = j["excitations"]["soleus_r"]["on_off_percent"];
  ASSERT_EQ(sol.size(), 1u) << j["excitations"].dump();
  EXPECT_NEAR(sol[0][0].get<double>(), 9.5 + 100.0 - hs, 0.06);
  EXPECT_NEAR(sol[0][1].get<double>(), 50.5 + 100.0 - hs, 0.06);
  EXPECT_FALSE(j["excitations"].contains("soleus_l")) << "the left column is the stride's "
                                                         "second half";
  EXPECT_TRUE(j["excitations"]["tib_ant_r"]["on_off_percent"].empty());
  // a static stance: one flat hump of vertical force, so one peak (in either half) and no
  // valley; its value is the force of the stance rows
  const auto& pk = j["peak_vertical_grf_bw"];
  EXPECT_NE(pk[0].is_null(), pk[1].is_null()) << pk.dump();
  EXPECT_TRUE(j["valley_vertical_grf_bw"].is_null());
  const auto F = evaluateOutputs(run.plant(), run.run.trajectory, {"grf/right/y"});
  const double bw = mass * run.setup.model.gravity.norm();
  EXPECT_NEAR((pk[0].is_null() ? pk[1] : pk[0]).get<double>(), F[0][kIntervals / 4] / bw, 1e-6);
  // the CSV: the muscles of the right leg (and midline), 101 rows
  EXPECT_EQ(f.curves_csv.rfind("percent,grf_vertical_bw,grf_fore_aft_bw,grf_lateral_bw,"
                                "hip_flexion_deg,knee_flexion_deg,ankle_angle_deg,e/",
                                0),
            0u);
  EXPECT_EQ(std::count(f.curves_csv.begin(), f.curves_csv.end(), '\n'), 102);
  EXPECT_NE(f.curves_csv.find("e/soleus_r"), std::string::npos);
  EXPECT_EQ(f.curves_csv.find("e/soleus_l"), std::string::npos);
  ASSERT_EQ(f.plots.size(), 3u);
  EXPECT_EQ(f.plots[0].first, "walk_grf.svg");
  EXPECT_NE(f.plots[0].second.find("<svg"), std::string::npos);
  // the feet's smallest mediolateral gap is the contact_gap output's smallest row
  for (const char* b : {"calcn", "toes"}) {
    const std::string o = std::string("contact_gap/") + b + "_r/" + b + "_l";
    const auto G = evaluateOutputs(run.plant(), run.run.trajectory, {o});
    ASSERT_TRUE(j["min_foot_gap_m"].contains(b)) << j["min_foot_gap_m"].dump();
    EXPECT_DOUBLE_EQ(j["min_foot_gap_m"][b].get<double>(), *std::min_element(G[0].begin(), G[0].end()));
  }
  // the re-simulation (tasks/musculoskeletal/resimulate_test.cpp checks its values): this
  // kinematic half cycle is not a motion the excitations make, so its pelvis is far from the
  // simulated one; the difference is the Euclidean one over the pelvis translations
  const auto& rs = j["resimulation"];
  ASSERT_TRUE(rs.is_object()) << j.dump();
  EXPECT_GT(rs["pelvis_max_difference_m"].get<double>(), 0.02);
  EXPECT_FALSE(rs["within_2cm"].get<bool>());
  EXPECT_GE(rs["pelvis_max_difference_time_s"].get<double>(), 0.0);
  EXPECT_LE(rs["pelvis_max_difference_time_s"].get<double>(), kT + 1e-12);
  EXPECT_TRUE(rs["max_coordinate_difference_at"].is_string());
  EXPECT_FALSE(computeWalkMetrics(d, reg, {}, false).metrics.contains("resimulation"));
}

TEST_F(WalkMetricsTest, WalksAreTasksWithASymmetricMap) {
  EXPECT_TRUE(isWalkTask(task(walkTask(true)).config));
  EXPECT_FALSE(isWalkTask(task(walkTask(false)).config));
  const auto steps = postSteps(reg);
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0].name, "walk_metrics");
}

TEST_F(WalkMetricsTest, ThePostStepAndTheCommandWriteTheFiles) {
  const fs::path d = writeRun("r");
  const LoadedTask t = task(walkTask());
  Solution s;
  std::string log;
  const auto failed =
      runPostSteps({t, s, d, reg, [&](const std::string& l) { log += l + "\n"; }});
  EXPECT_TRUE(failed.empty()) << log;
  EXPECT_NE(log.find("dynopt: walk metrics: speed 78.0 m/min"), std::string::npos) << log;
  for (const char* f : {"walk_metrics.json", "gait_curves.csv", "walk_grf.svg",
                        "walk_angles.svg", "walk_excitations.svg"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  fs::remove(d / "walk_metrics.json");
  const auto r = dynopt::testing::runDynopt(dir.path, "walk metrics r");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("r: speed 78.0 m/min, stride 1.43 m, cadence 109 steps/min"),
            std::string::npos)
      << r.out;
  EXPECT_TRUE(fs::exists(d / "walk_metrics.json"));
  EXPECT_NE(r.out.find("re-simulated pelvis within"), std::string::npos) << r.out;
  const auto nr = dynopt::testing::runDynopt(dir.path, "walk metrics --no-resimulation r");
  EXPECT_EQ(nr.code, 0) << nr.err;
  EXPECT_EQ(nr.out.find("re-simulated"), std::string::npos) << nr.out;
  EXPECT_EQ(dynopt::testing::runDynopt(dir.path, "walk metrics --no-resim r").code, 2);
}

TEST_F(WalkMetricsTest, BadFoldersAreErrorsThatWriteNothing) {
  writeRun("r");
  // a folder whose right foot never lands: no stance, exit 2, nothing written
  writeRun("high", 0.2);
  auto r = dynopt::testing::runDynopt(dir.path, "walk metrics high");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no stance"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path / "high" / "walk_metrics.json"));
  EXPECT_FALSE(fs::exists(dir.path / "high" / "gait_curves.csv"));
  // not a folder, no subcommand
  r = dynopt::testing::runDynopt(dir.path, "walk metrics nowhere");
  EXPECT_EQ(r.code, 2);
  r = dynopt::testing::runDynopt(dir.path, "walk metrix r");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown subcommand 'metrix'"), std::string::npos) << r.err;
}
