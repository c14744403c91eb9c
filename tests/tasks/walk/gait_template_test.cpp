// The kinematic template guess (tasks/walk/gait_template.hpp) on the planar model: the pelvis
// moves at the given speed with the lowest contact sphere at the given penetration, the joint
// speeds are the derivatives of the joint angles, the half cycle obeys the symmetric map
// (right at tf = left at t0 and vice versa), and `dynopt walk template` writes it (bad input:
// exit 2, nothing written).
#include "tasks/walk/gait_template.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/names.hpp"
#include "engine/io/table_io.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"
#include "tasks/results/run_folder.hpp"
#include "tests/support/cli.hpp"
#include "tests/support/model_files.hpp"
#include "tests/support/test_files.hpp"

using namespace dynopt;
using namespace dynopt::tasks;
namespace fs = std::filesystem;

TEST(GaitTemplate, ThePelvisHeightCarriesTheBodyWeight) {
  REQUIRE_MODEL(dynopt::testing::kPlanarModel);
  const auto setup = loadMusculoskeletalSetup(dynopt::testing::kPlanarModel.string(), {});
  GaitTemplateOptions o;  // support_fraction 1 by default
  const Trajectory tr = gaitTemplate(setup, o);
  const double weight = setup.plant->totalMass() * 9.80665;
  const auto f = evaluateOutputs(*setup.plant, tr, {"grf/total/y"})[0];
  for (int k = 0; k < tr.size(); ++k) EXPECT_NEAR(f[k], weight, 1e-6 * weight) << k;
  o.support_fraction = 0.5;
  const Trajectory half = gaitTemplate(setup, o);
  const auto g = evaluateOutputs(*setup.plant, half, {"grf/total/y"})[0];
  for (int k = 0; k < half.size(); ++k) {
    EXPECT_NEAR(g[k], 0.5 * weight, 1e-6 * weight) << k;
    // less load, less penetration: the pelvis is higher
    EXPECT_GT(half.states(k, indexOf(half.state_names, "q/pelvis_ty")),
              tr.states(k, indexOf(tr.state_names, "q/pelvis_ty")));
  }
  o.support_fraction = -1.0;
  EXPECT_THROW(gaitTemplate(setup, o), InputError);
}

TEST(GaitTemplate, KinematicsOfThePlanarTemplate) {
  REQUIRE_MODEL(dynopt::testing::kPlanarModel);
  const auto setup = loadMusculoskeletalSetup(dynopt::testing::kPlanarModel.string(), {});
  GaitTemplateOptions o;
  o.speed = 1.2;
  o.half_cycle = 0.5;
  o.rows = 101;
  o.penetration = 2e-3;
  o.support_fraction = 0.0;  // the height from the penetration
  const Trajectory tr = gaitTemplate(setup, o);
  ASSERT_EQ(tr.size(), 101);
  EXPECT_EQ(tr.state_names, setup.plant->stateNames());
  const auto col = [&](const std::string& s) {
    const int i = indexOf(tr.state_names, s);
    EXPECT_GE(i, 0) << s;
    return tr.states.col(i);
  };
  const int n = tr.size();
  EXPECT_NEAR(tr.time.back(), 0.5, 1e-15);
  for (int k = 0; k < n; ++k) {
    EXPECT_NEAR(col("q/pelvis_tx")[k], 1.2 * tr.time[k], 1e-12);
    EXPECT_EQ(col("v/pelvis_tx")[k], 1.2);
  }
  // the lowest sphere 2 mm into the ground at every row
  std::vector<std::string> clear;
  for (const auto& s : setup.plant->outputNames())
    if (s.rfind("contact_clearance/", 0) == 0) clear.push_back(s);
  const auto c = evaluateOutputs(*setup.plant, tr, clear);
  for (int k = 0; k < n; ++k) {
    double lowest = 1e9;
    for (const auto& s : c) lowest = std::min(lowest, s[k]);
    EXPECT_NEAR(lowest, -2e-3, 1e-12) << k;
  }
  // symmetry: right at tf = left at t0 and vice versa, for every joint angle and speed
  for (const char* j : {"hip_flexion", "knee_angle", "ankle_angle"})
    for (const char* x : {"q/", "v/"}) {
      const std::string r = std::string(x) + j + "_r", l = std::string(x) + j + "_l";
      EXPECT_NEAR(col(l)[n - 1], col(r)[0], 1e-12) << r;
      EXPECT_NEAR(col(r)[n - 1], col(l)[0], 1e-12) << r;
    }
  EXPECT_NEAR(col("q/pelvis_ty")[n - 1], col("q/pelvis_ty")[0], 1e-9);
  // speeds: the derivatives of the angles (central differences on a fine template: h = 0.25 ms,
  // error h^2 |q^(3)| / 6 < 1e-5 rad/s)
  o.rows = 2001;
  const Trajectory fine = gaitTemplate(setup, o);
  for (const char* j : {"hip_flexion_r", "knee_angle_r", "ankle_angle_l"}) {
    const auto q = fine.states.col(indexOf(fine.state_names, std::string("q/") + j));
    const auto v = fine.states.col(indexOf(fine.state_names, std::string("v/") + j));
    for (int k = 1; k + 1 < fine.size(); k += 10)
      EXPECT_NEAR(v[k], (q[k + 1] - q[k - 1]) / (fine.time[k + 1] - fine.time[k - 1]), 1e-4)
          << j << " " << k;
  }
  // knee flexion peaks near 60 deg in swing (the template's 5 + 55 deg bump)
  double kmax = 0.0;
  for (int k = 0; k < n; ++k) kmax = std::max(kmax, -col("q/knee_angle_l")[k]);
  EXPECT_NEAR(kmax * 180.0 / M_PI, 60.0, 0.5);
}

TEST(GaitTemplate, TheCommandWritesAGuessFile) {
  REQUIRE_MODEL(dynopt::testing::kPlanarModel);
  dynopt::testing::TempDir d;
  d.write("walk.yaml", "name: w\nplant: { type: musculoskeletal, model: " +
                           dynopt::testing::kPlanarModel.string() + " }\n");
  auto r = dynopt::testing::runDynopt(d.path, "walk template walk.yaml -o g.sto --rows 11 "
                                              "--speed 1.4");
  ASSERT_EQ(r.code, 0) << r.err;
  const Table t = readTable(d.path / "g.sto");
  EXPECT_EQ(t.rows(), 11);
  EXPECT_EQ(t.columns.front(), "time");
  const auto tx = std::find(t.columns.begin(), t.columns.end(), "q/pelvis_tx") - t.columns.begin();
  EXPECT_NEAR(t.data(10, tx), 1.4 * 0.55, 1e-12);
  // bad input: exit 2, no file
  r = dynopt::testing::runDynopt(d.path, "walk template walk.yaml -o h.sto --sped 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown option '--sped' (did you mean '--speed'?)"), std::string::npos)
      << r.err;
  r = dynopt::testing::runDynopt(d.path, "walk template walk.yaml -o h.sto --rows 2");
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(d.path / "h.sto"));
}
