// The commands on model files, run as the real `dynopt` process: `check MODEL.yaml` (the
// summary), `simulate` (its files, controls and initial-state files, bad input: exit 2 and
// nothing written), `import-osim` (wired to the converter) and `model equilibrium` (the static
// squat of the jump tasks).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/config/config_loader.hpp"
#include "engine/io/table_io.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"
#include "tasks/musculoskeletal/static_equilibrium.hpp"
#include "tests/support/cli.hpp"
#include "tests/support/model_files.hpp"
#include "tests/support/test_files.hpp"

using namespace dynopt;
using namespace dynopt::tasks;
using dynopt::testing::CliResult;
using dynopt::testing::runDynopt;
using dynopt::testing::slurp;
using dynopt::testing::TempDir;
namespace fs = std::filesystem;

namespace {

const fs::path& kFull = dynopt::testing::kFullBodyModel;
const fs::path& kPlanar = dynopt::testing::kPlanarModel;

}  // namespace

TEST(MusculoskeletalCli, CheckReportsTheFullBodyModel) {
  REQUIRE_MODEL(kFull);
  TempDir d;
  const CliResult r = runDynopt(d.path, "check '" + kFull.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("coordinates: 23\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("muscles: 54 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("contacts: 10\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("muscle regions: 24 right leg, 24 left leg, 6 trunk"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("path surrogates: 54, max length error"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("total mass: 75.16"), std::string::npos) << r.out;
  // --set only applies to tasks
  EXPECT_EQ(runDynopt(d.path, "check '" + kFull.string() + "' --set name=x").code, 2);
}

TEST(MusculoskeletalCli, SimulatePlanarModelWritesItsFiles) {
  REQUIRE_MODEL(kPlanar);
  TempDir d;
  const CliResult r = runDynopt(
      d.path, "simulate '" + kPlanar.string() + "' --constant 0.05 --duration 0.1 -o sim");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("simulate: t = 0.1 of 0.1 s (100 %)"), std::string::npos) << r.err;
  for (const char* f : {"states.csv", "controls.csv", "solution.sto", "grf.csv",
                        "muscle_forces.csv", "summary.json", "config.resolved.yaml"})
    EXPECT_TRUE(fs::exists(d.path / "sim" / f)) << f;
  const Table states = readTable(d.path / "sim" / "states.csv");
  EXPECT_EQ(states.rows(), 21);  // 0, 0.005, ..., 0.1 s
  EXPECT_EQ(states.columns.size(), 1u + 2 * 10 + 2 * 18);
  EXPECT_DOUBLE_EQ(states.data(states.rows() - 1, 0), 0.1);
  const Table grf = readTable(d.path / "sim" / "grf.csv");
  EXPECT_EQ(grf.columns[1], "grf/right/x");
  EXPECT_EQ(grf.rows(), 21);
  const Table mf = readTable(d.path / "sim" / "muscle_forces.csv");
  EXPECT_EQ(mf.columns.size(), 1u + 18);
  // the model falls from its default pose: the pelvis height decreases, forces stay finite
  const int ty = static_cast<int>(std::find(states.columns.begin(), states.columns.end(),
                                            "q/pelvis_ty") - states.columns.begin());
  ASSERT_LT(ty, static_cast<int>(states.columns.size()));
  EXPECT_LT(states.data(20, ty), states.data(0, ty));
  EXPECT_TRUE(mf.data.allFinite());
  EXPECT_NE(slurp(d.path / "sim" / "summary.json").find("\"status\": \"simulated\""),
            std::string::npos);
  // never overwritten without --force
  EXPECT_EQ(runDynopt(d.path, "simulate '" + kPlanar.string() + "' --constant 0.05 --duration "
                              "0.01 -o sim").code,
            2);
  // --on-ground: the contacts carry the body weight at the start
  const CliResult g = runDynopt(d.path, "simulate '" + kPlanar.string() +
                                         "' --constant 0.05 --duration 0.01 --on-ground -o ground");
  ASSERT_EQ(g.code, 0) << g.err;
  const Table g0 = readTable(d.path / "ground" / "grf.csv");
  EXPECT_NEAR(g0.data(0, 8), 75.1646 * 9.80665, 1e-3);  // grf/total/y at t = 0
}

TEST(MusculoskeletalCli, OnGroundLowersThePoseTheUserGave) {
  REQUIRE_MODEL(kPlanar);
  TempDir d;
  const MusculoskeletalSetup s = loadMusculoskeletalSetup(kPlanar.string(), {});
  const double weight = s.plant->totalMass() * 9.80665;
  const int ty = s.skeleton.coordinateIndex("pelvis_ty");
  // a squat: bent hips, knees and ankles, without pelvis_ty (the default pelvis height would
  // leave the feet in the air) and, in the second file, with a pelvis far too low
  const auto squat = [&](const fs::path& f, bool with_pelvis) {
    std::ofstream o(f);
    o << "time,q/hip_flexion_r,q/hip_flexion_l,q/knee_angle_r,q/knee_angle_l,q/ankle_angle_r,"
         "q/ankle_angle_l"
      << (with_pelvis ? ",q/pelvis_ty" : "") << "\n0,0.9,0.9,-1.4,-1.4,0.4,0.4"
      << (with_pelvis ? ",0.5" : "") << "\n";
  };
  squat(d.path / "squat.csv", false);
  squat(d.path / "low.csv", true);
  for (const char* file : {"squat.csv", "low.csv"}) {
    const std::string out = std::string("out_") + file;
    const CliResult r = runDynopt(d.path, "simulate '" + kPlanar.string() +
                                           "' --constant 0.05 --duration 0.01 --on-ground "
                                           "--initial " + file + " -o " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    // the contacts carry the body weight at t = 0, in the squat the file gave
    const Table g = readTable(d.path / out / "grf.csv");
    EXPECT_NEAR(g.data(0, 8), weight, 1e-3) << file;
    const Table st = readTable(d.path / out / "states.csv");
    const auto col = [&](const std::string& n) {
      return static_cast<int>(std::find(st.columns.begin(), st.columns.end(), n) -
                              st.columns.begin());
    };
    EXPECT_DOUBLE_EQ(st.data(0, col("q/knee_angle_r")), -1.4) << file;
    EXPECT_DOUBLE_EQ(st.data(0, col("q/hip_flexion_l")), 0.9) << file;
    // and the shift is reported: from the given pelvis height to the one that carries the body
    const double given =
        std::string(file) == "low.csv" ? 0.5 : s.skeleton.defaultCoordinates()[ty];
    const double now = st.data(0, col("q/pelvis_ty"));
    char expect[128];
    std::snprintf(expect, sizeof expect,
                  "--on-ground: pelvis_ty %.4f -> %.4f m (moved by %+.4f m)", given, now,
                  now - given);
    EXPECT_NE(r.err.find(expect), std::string::npos) << r.err;
    if (std::string(file) == "low.csv")
      EXPECT_GT(now, 0.5);  // raised out of the ground
    else
      EXPECT_LT(now, given);  // lowered onto it
  }
}

TEST(MusculoskeletalCli, SimulateFromAControlsFileAndInitialState) {
  REQUIRE_MODEL(kPlanar);
  TempDir d;
  const MusculoskeletalSetup s = loadMusculoskeletalSetup(kPlanar.string(), {});
  // excitations ramping from 0.02 to 0.3; the initial pose lowered onto the ground
  std::ofstream c(d.path / "controls.csv");
  c << "time";
  for (const auto& m : s.model.muscles) c << "," << m.name;
  c << ",unrelated\n";
  for (double t : {0.0, 0.02, 0.05}) {
    c << t;
    for (size_t m = 0; m < s.model.muscles.size(); ++m) c << "," << 0.02 + 5.6 * t;
    c << ",7\n";
  }
  c.close();
  const Eigen::VectorXd q = lowerOntoGround(s, s.skeleton.defaultCoordinates(), 1e-3);
  std::ofstream ini(d.path / "initial.csv");
  ini << "time";
  for (int j = 0; j < 10; ++j) ini << "," << s.plant->states()[j].name;
  ini << "\n0";
  for (int j = 0; j < 10; ++j) ini << "," << formatValue(q[j]);
  ini << "\n";
  ini.close();
  const CliResult r = runDynopt(d.path, "simulate '" + kPlanar.string() +
                                   "' --controls controls.csv --initial initial.csv --duration "
                                   "0.05 --step 0.01 -o sim");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("ignored 1 column(s) that name no muscle: unrelated"), std::string::npos)
      << r.err;
  const Table u = readTable(d.path / "sim" / "controls.csv");
  ASSERT_EQ(u.rows(), 6);
  EXPECT_NEAR(u.data(1, 1), 0.02 + 5.6 * 0.01, 1e-12);
  EXPECT_NEAR(u.data(5, 1), 0.3, 1e-12);
  const Table grf = readTable(d.path / "sim" / "grf.csv");
  EXPECT_GT(grf.data(0, 8), 0.0);  // grf/total/y: on the ground from the start
  const Table x = readTable(d.path / "sim" / "states.csv");
  EXPECT_NEAR(x.data(0, 1 + 1), q[1], 1e-12);
}

TEST(MusculoskeletalCli, SimulateRejectsBadInput) {
  REQUIRE_MODEL(kPlanar);
  TempDir d;
  const std::string m = "'" + kPlanar.string() + "'";
  CliResult r = runDynopt(d.path, "simulate " + m + " --constant 0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("missing --duration"), std::string::npos) << r.err;
  r = runDynopt(d.path, "simulate " + m + " --duration 0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--controls FILE or --constant VALUE"), std::string::npos) << r.err;
  r = runDynopt(d.path, "simulate " + m + " --constant 1.5 --duration 0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("outside [0, 1]"), std::string::npos) << r.err;
  std::ofstream(d.path / "partial.csv") << "time,e/soleus_r\n0,0.1\n";
  r = runDynopt(d.path, "simulate " + m + " --controls partial.csv --duration 0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("partial.csv: no excitation column for 17 muscle(s)"), std::string::npos)
      << r.err;
  r = runDynopt(d.path, "simulate " + m + " --constant 0.1 --duraton 0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("did you mean '--duration'?"), std::string::npos) << r.err;
  std::ofstream(d.path / "task.yaml") << "name: x\nplant: { type: double_integrator }\n";
  r = runDynopt(d.path, "simulate task.yaml --constant 0.1 --duration 0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not a model file"), std::string::npos) << r.err;
  for (const auto& e : fs::directory_iterator(d.path))
    EXPECT_FALSE(e.is_directory()) << "wrote " << e.path();
}

TEST(MusculoskeletalCli, ImportOsimIsWired) {
  const fs::path osim = fs::path(DYNOPT_SOURCE_DIR) / ".." / "shared" / "data" / "opensim" /
                        "gait10dof18musc.osim";
  if (!fs::exists(osim)) GTEST_SKIP() << osim << " is absent";
  TempDir d;
  CliResult r = runDynopt(
      d.path, "import-osim '" + osim.string() + "' -o planar.yaml --add-foot-contacts");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(d.path / "planar.yaml"));
  r = runDynopt(d.path, "check planar.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("coordinates: 10\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("contacts: 10\n"), std::string::npos) << r.out;
  EXPECT_EQ(runDynopt(d.path, "import-osim").code, 2);
}

// ---------------------------------------------------------------------------------------------
// dynopt model equilibrium: the static squat of the jump tasks

TEST(MusculoskeletalCli, EquilibriumHoldsThePlanarSquatWithMinimalActivations) {
  REQUIRE_MODEL(kPlanar);
  TempDir t;
  const std::string pose =
      " --q pelvis_tilt=-0.435194554 --q hip_flexion_r=1.32645023 --q hip_flexion_l=1.32645023"
      " --q knee_angle_r=-1.396264572 --q knee_angle_l=-1.396264572 --q ankle_angle_r=0.5"
      " --q ankle_angle_l=0.5 --q lumbar_extension=-0.17453293";
  const CliResult r = runDynopt(t.path, "model equilibrium '" + kPlanar.string() + "'" + pose +
                                         " --free 'pelvis_*' --reserve lumbar_extension -o s.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
  // the fragment reads as a task's problem.initial and fixes every state of the plant
  const ConfigNode root = loadConfigFile(t.path / "s.yaml");
  const ConfigNode* init = root.find("initial");
  ASSERT_NE(init, nullptr);
  bodies::MusculoskeletalPlantOptions o;
  o.reserve_coordinates = {"lumbar_extension"};
  o.reserve_optimal_force = 100.0;
  o.reserve_bound = 1e3;
  o.min_excitation = 0.01;
  const MusculoskeletalSetup s = loadMusculoskeletalSetup(kPlanar.string(), o);
  const auto& p = *s.plant;
  const int nq = p.numCoordinates(), nm = p.numMuscles();
  Eigen::VectorXd x(p.numStates());
  for (int i = 0; i < p.numStates(); ++i) {
    const ConfigNode* v = init->find(p.states()[i].name);
    ASSERT_NE(v, nullptr) << p.states()[i].name;
    x[i] = std::stod(v->scalar());
  }
  // held joints exactly at the pose, at rest, activations in [0.01, 1] and below 0.6
  EXPECT_EQ(x[p.skeleton().coordinateIndex("knee_angle_r")], -1.396264572);
  EXPECT_EQ(x[p.skeleton().coordinateIndex("lumbar_extension")], -0.17453293);
  for (int j = 0; j < p.numCoordinates(); ++j) EXPECT_EQ(x[p.numCoordinates() + j], 0.0);
  for (int m = 0; m < nm; ++m) {
    EXPECT_GE(x[2 * nq + m], 0.01 - 1e-12);
    EXPECT_LT(x[2 * nq + m], 0.6);
  }
  // static: with excitations = activations and the reported lumbar moment, no acceleration
  // beyond the solver tolerance, and the contacts carry the body weight
  const std::string text = slurp(t.path / "s.yaml");
  const auto at = text.find("# reserve tau/lumbar_extension: ");
  ASSERT_NE(at, std::string::npos);
  const double lumbar = std::stod(text.substr(at + 32));
  const auto pl = p.pointLayout();
  std::vector<double> w(pl.size(), 0.0), xd(pl.nx);
  for (int i = 0; i < pl.nx; ++i) w[pl.x(i)] = x[i];
  for (int m = 0; m < nm; ++m) w[pl.u(m)] = x[2 * nq + m];
  w[pl.u(nm)] = lumbar / 100.0;
  auto ws = p.dynamics()->createWorkspace();
  p.dynamics()->eval(ws.get(), w.data(), xd.data());
  // accelerations (rad/s^2, m/s^2) to 1e-5; tendon-force rates (1/s) to 1e-4: Ipopt stops on
  // its scaled residual, and a slack tendon's row (bifemsh, F~T ~ -0.006) is scaled down the most
  // (5e-5 1/s measured: F~T would drift by 1.5e-5 over a 0.3 s jump)
  for (int i = 0; i < pl.nx; ++i)
    EXPECT_LT(std::abs(xd[i]), i < 2 * nq + nm ? 1e-5 : 1e-4) << p.states()[i].name;
  const auto f = p.outputs({"grf/total/y"});
  double fy = 0.0;
  auto fws = f->createWorkspace();
  f->eval(fws.get(), w.data(), &fy);
  EXPECT_NEAR(fy, p.totalMass() * 9.80665, 1e-3);
}

TEST(MusculoskeletalCli, EquilibriumRejectsBadInputAndKeepsFiles) {
  REQUIRE_MODEL(kPlanar);
  TempDir t;
  const std::string m = "'" + kPlanar.string() + "'";
  for (const std::string& bad :
       {std::string("--q knee=1"), std::string("--q knee_angle_r"), std::string("--free 'nope*'"),
        std::string("--min-activation 2"), std::string("--hold-weight -1"),
        std::string("--bogus")}) {
    const CliResult r = runDynopt(t.path, "model equilibrium " + m + " " + bad + " -o s.yaml");
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("equilibrium"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(t.path / "s.yaml")) << bad;
  }
  std::ofstream(t.path / "s.yaml") << "keep\n";
  const CliResult r = runDynopt(t.path, "model equilibrium " + m + " -o s.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(slurp(t.path / "s.yaml"), "keep\n");
}

TEST(MusculoskeletalCli, EquilibriumThatFailsKeepsTheEarlierFragment) {
  // every muscle at least 95 % active: no balance exists (the antagonists overpower the held
  // pose; exit 3); an existing fragment is not replaced, even with --force
  REQUIRE_MODEL(kPlanar);
  TempDir t;
  std::ofstream(t.path / "s.yaml") << "keep\n";
  const CliResult r = runDynopt(
      t.path, "model equilibrium '" + kPlanar.string() +
                  "' --q pelvis_ty=0.709 --q pelvis_tilt=-0.435 --q hip_flexion_r=1.3265"
                  " --q hip_flexion_l=1.3265 --q knee_angle_r=-1.3963 --q knee_angle_l=-1.3963"
                  " --q ankle_angle_r=0.5 --q ankle_angle_l=0.5 --q lumbar_extension=-0.1745"
                  " --free 'pelvis_t?' --reserve lumbar_extension --min-activation 0.95"
                  " -o s.yaml --force");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("nothing written"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(t.path / "s.yaml"), "keep\n");
}
