// Reading result folders back (tasks/results/run_folder.hpp): what a run wrote comes back
// (config, plant, trajectory, summary), for any plant and for musculoskeletal plants with
// their model; bad folders fail with the file (and line of config.resolved.yaml) named.
#include "tasks/results/run_folder.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bodies/skeleton/skeleton_algorithms.hpp"
#include "engine/study/study.hpp"
#include "tasks/register/register_all.hpp"
#include "tests/support/test_files.hpp"

using namespace dynopt;
using namespace dynopt::tasks;
namespace fs = std::filesystem;

using dynopt::testing::slurp;
using dynopt::testing::TempDir;

namespace {

// the double integrator by Hermite-Simpson (mesh points and midpoints in the files)
std::string hermiteSimpson() {
  std::string t = dynopt::testing::kDoubleIntegratorTask;
  const std::string from = "type: trapezoidal, intervals: 8";
  return t.replace(t.find(from), from.size(), "type: hermite_simpson, intervals: 6");
}
const std::string kDi = hermiteSimpson();

class RunFolderTest : public ::testing::Test {
 protected:
  void SetUp() override { registerAll(reg); }
  RunOutcome run(const std::string& text, const fs::path& dir,
                 const std::vector<std::string>& sets = {}) {
    return dynopt::testing::runTaskText(reg, text, dir, sets);
  }
  RegistrySet reg;
};

std::string planarTask() {
  return "name: stand\nplant:\n  type: musculoskeletal\n  model: " +
         (fs::path(DYNOPT_SOURCE_DIR) / "configs/models/planar_10dof_18mus.yaml").string() +
         "\n  reserve_coordinates: [\"pelvis_*\"]\n  reserve_optimal_force: 100\n"
         "problem:\n  time: { initial: 0.0, final: 0.3 }\n"
         "  costs: [ { type: control_effort, controls: \"e/*\" } ]\n"
         "transcription: { type: trapezoidal, intervals: 5 }\n"
         "solver: { type: ipopt, hessian: limited_memory, max_iterations: 2 }\n";
}

}  // namespace

TEST_F(RunFolderTest, ReadsBackWhatTheRunWrote) {
  TempDir d;
  const RunOutcome out = run(kDi, d.path / "r");
  ASSERT_EQ(out.exit_code, 0);
  const RunFolder r = readRunFolder(d.path / "r", reg);
  EXPECT_EQ(r.task.config.name, "di");
  EXPECT_EQ(r.task.config.transcription.type, "hermite_simpson");
  ASSERT_TRUE(r.plant);
  EXPECT_EQ(r.plant->stateNames(), (std::vector<std::string>{"x", "v"}));
  EXPECT_EQ(r.summary.value("status", ""), "converged");
  EXPECT_DOUBLE_EQ(r.summary.value("objective", 0.0), out.solution.objective);
  const Trajectory& a = r.trajectory;
  const Trajectory& b = out.solution.trajectory;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.time, b.time);  // written at full precision
  EXPECT_EQ((a.states - b.states).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a.controls - b.controls).cwiseAbs().maxCoeff(), 0.0);
  // plant outputs at every row (here: none offered, so an unknown name is an error)
  EXPECT_THROW(evaluateOutputs(*r.plant, a, {"nothing"}), InputError);
  // other files
  EXPECT_TRUE(r.has("iterations.csv"));
  EXPECT_FALSE(r.json("speech_metrics.json").has_value());
  std::ofstream(d.path / "r" / "x_metrics.json") << "{\"a\": 1}";
  EXPECT_EQ(r.json("x_metrics.json")->value("a", 0), 1);
  // the config alone
  const RunFolder c = readRunFolder(d.path / "r", reg, {.build_plant = false});
  EXPECT_FALSE(c.plant);
  EXPECT_EQ(c.trajectory.size(), 0);
}

TEST_F(RunFolderTest, BadFoldersFailWithTheFileNamed) {
  TempDir d;
  ASSERT_EQ(run(kDi, d.path / "r").exit_code, 0);
  const fs::path r = d.path / "r";
  const auto error = [&](const fs::path& dir) {
    try {
      readRunFolder(dir, reg);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error(d.path / "nothing").find("no such results folder"), std::string::npos);
  // a column of the plant missing from states.csv
  fs::copy(r, d.path / "cols", fs::copy_options::recursive);
  std::string st = slurp(r / "states.csv");
  st.replace(st.find(",v"), 2, ",w");
  std::ofstream(d.path / "cols" / "states.csv") << st;
  EXPECT_NE(error(d.path / "cols").find("states.csv: no column 'v' of the plant"),
            std::string::npos)
      << error(d.path / "cols");
  // a bad key in config.resolved.yaml: the strict reader names file, line and key
  fs::copy(r, d.path / "cfg", fs::copy_options::recursive);
  std::ofstream(d.path / "cfg" / "config.resolved.yaml", std::ios::app) << "bogus_key: 1\n";
  const std::string e = error(d.path / "cfg");
  EXPECT_NE(e.find("config.resolved.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("bogus_key"), std::string::npos) << e;
  // no summary.json
  fs::copy(r, d.path / "nosum", fs::copy_options::recursive);
  fs::remove(d.path / "nosum" / "summary.json");
  EXPECT_NE(error(d.path / "nosum").find("no summary.json"), std::string::npos);
  // not musculoskeletal
  try {
    readMusculoskeletalRun(r, reg);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& ce) {
    EXPECT_NE(std::string(ce.what()).find("plant.type: expected a musculoskeletal plant"),
              std::string::npos)
        << ce.what();
  }
}

TEST_F(RunFolderTest, MusculoskeletalRunsComeWithTheirModel) {
  TempDir d;
  const RunOutcome out = run(planarTask(), d.path / "r", {"output.report=false"});
  EXPECT_FALSE(fs::exists(d.path / "r" / "report.html"));
  const MusculoskeletalRun m = readMusculoskeletalRun(d.path / "r", reg);
  EXPECT_EQ(m.setup.model.muscles.size(), 18u);
  EXPECT_EQ(m.plant().numMuscles(), 18);
  EXPECT_EQ(m.run.plant.get(), m.setup.plant.get());
  EXPECT_EQ(m.plant().stateNames(), readRunFolder(d.path / "r", reg).plant->stateNames());
  EXPECT_EQ(m.plant().controls().size(), 18u + 3u);  // the resolved reserves came back
  const Trajectory& a = m.run.trajectory;
  ASSERT_EQ(a.size(), out.solution.trajectory.size());
  EXPECT_EQ((a.states - out.solution.trajectory.states).cwiseAbs().maxCoeff(), 0.0);
  // outputs row by row
  const auto y = evaluateOutputs(m.plant(), a, {"com/y", "grf/total/y"});
  ASSERT_EQ(y.size(), 2u);
  ASSERT_EQ(y[0].size(), static_cast<size_t>(a.size()));
  // com/y of the last row is the skeleton's mass centre at that row's coordinates
  const auto& skel = m.setup.skeleton;
  Eigen::VectorXd q(skel.numCoordinates());
  const int last = a.size() - 1;
  for (int c = 0; c < q.size(); ++c) q[c] = a.states(last, c);  // q/ come first
  bodies::SkeletonWorkspace<double> ws(skel);
  bodies::forwardKinematics<double>(skel, ws, q);
  EXPECT_NEAR(y[0][last], bodies::centerOfMassPosition<double>(skel, ws).y(), 1e-12);
}
