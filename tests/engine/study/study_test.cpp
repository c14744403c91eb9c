// From typed configs to a built and solved study (engine/study/study.hpp): errors found while
// building, located at their key; the description of the problem; guesses from a result folder
// and from a file.
#include "engine/study/study.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/task_fixture.hpp"
#include "tests/support/test_files.hpp"

using namespace dynopt;
using dynopt::testing::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string& kDi = dynopt::testing::doubleIntegratorHs();

class StudyTest : public dynopt::testing::TaskFixture {};

}  // namespace

TEST_F(StudyTest, SemanticErrorsPointAtTheirKey) {
  EXPECT_EQ(buildError(kDi, {"problem.bounds={uu: [0, 1]}"}),
            "--set[1]:1:17: problem.bounds.uu: no variable matches 'uu' (did you mean 'u'?)");
  std::string text = kDi;
  text.replace(text.find("initial: { x: 0.0"), 17, "initial: { q: 0.0");
  EXPECT_EQ(buildError(text),
            "t.yaml:5:14: problem.initial.q: no variable matches 'q' (did you mean 'x'?)");
  EXPECT_EQ(buildError(kDi, {"problem.costs[0].controls=w*"}),
            "--set[1]:1:1: problem.costs[0].controls: no control matches 'w*' (did you mean "
            "'u'?)");
  EXPECT_NE(buildError(kDi, {"problem.endpoint_constraints=[{type: periodic, map: [{from: x, to: "
                             "vv}]}]"})
                .find(":1:64: problem.endpoint_constraints[0].map[0].to: no state or control "
                      "'vv' (did you mean 'v'?)"),
            std::string::npos);
  EXPECT_NE(
      buildError(kDi, {"problem.costs=[{type: plant_output, output: powr}]"})
          .find("problem.costs[0].output: plant has no output 'powr' (did you mean 'power'?)"),
      std::string::npos);
  EXPECT_NE(
      buildError(kDi, {"problem.guess.file=missing.csv"}).find("problem.guess.file: cannot read"),
      std::string::npos);
  EXPECT_NE(buildError(kDi, {"transcription={type: single_shooting}"})
                .find("single_shooting has no exact Hessian"),
            std::string::npos);
  EXPECT_NE(buildError(kDi, {"problem.initial.x=[2, 3]", "problem.bounds.x=[-1, 1]"})
                .find("problem: variable 'x': initial bounds"),
            std::string::npos);
}

TEST_F(StudyTest, DescribeListsVariablesAndSize) {
  Study s(task(kDi), reg, [](const std::string&) {});
  const std::string d = s.describe();
  EXPECT_NE(d.find("states (2):"), std::string::npos) << d;
  EXPECT_NE(d.find("  x     m       bounds [-10, 10]  initial = 0  final = 1"), std::string::npos)
      << d;
  EXPECT_NE(d.find("NLP: " + std::to_string(s.size().variables) + " variables"), std::string::npos);
  EXPECT_EQ(s.size().variables, 3 * (11 + 10));  // HS: x, v, u at 11 mesh + 10 mid points
}

TEST_F(StudyTest, GuessFromAResultFolderAndAFile) {
  TempDir d;
  LoadedTask t = task(kDi, {"output.dir=" + (d.path / "first").string()});
  RunOptions ro;
  ro.log = [](const std::string&) {};
  const RunOutcome first = runTask(t, reg, ro);
  EXPECT_EQ(first.exit_code, 0);
  // the start point is the previous solution (same grid), from the folder or from its .sto
  for (const std::string& set :
       {"problem.guess.result=" + (d.path / "first").string(),
        "problem.guess.file=" + (d.path / "first" / "solution.sto").string()}) {
    Study s(task(kDi, {set}), reg, [](const std::string&) {});
    std::vector<double> z(s.transcription().nlp().numVariables());
    s.transcription().nlp().startPoint(z.data());
    const Trajectory start = s.transcription().unpack(z.data());
    const Trajectory& prev = first.solution.trajectory;
    ASSERT_EQ(start.size(), prev.size());
    EXPECT_LT((start.states - prev.states).cwiseAbs().maxCoeff(), 1e-12) << set;
    EXPECT_LT((start.controls - prev.controls).cwiseAbs().maxCoeff(), 1e-12) << set;
    EXPECT_NEAR(s.solve().objective, first.solution.objective, 1e-9) << set;
  }
  // a file with no matching column is refused
  std::ofstream(d.path / "other.csv") << "time,a\n0,1\n1,2\n";
  EXPECT_NE(buildError(kDi, {"problem.guess.file=" + (d.path / "other.csv").string()})
                .find("no column names a state or control"),
            std::string::npos);
}

// problem.guess.nlp_point: a run's final variables and multipliers start the next run of the
// same NLP (Ipopt's warm start). The control bound of 5 m/s^2 is active at the start and the
// end of the motion (the free optimum u = 6 - 12 t reaches 6), so the bound multipliers matter.
TEST_F(StudyTest, WarmStartFromTheNlpPointOfAnEarlierRun) {
  TempDir t;
  const std::string text =
      dynopt::testing::doubleIntegratorTask(
          "transcription: { type: hermite_simpson, intervals: 10 }\n"
          "solver: { type: ipopt, tolerance: 1.0e-9, progress: false }\n");
  const std::string bounded = "plant.control_bound=5";
  const RunOutcome cold = dynopt::testing::runTaskText(reg, text, t.path / "cold", {bounded});
  ASSERT_TRUE(cold.solution.converged);
  ASSERT_TRUE(fs::exists(t.path / "cold" / "nlp_point.csv"));
  EXPECT_GT(cold.solution.iterations, 3);
  const std::string point = "problem.guess.nlp_point=" + (t.path / "cold" / "nlp_point.csv").string();
  std::vector<std::string> lines;
  auto keep = [&](const std::string& l) { lines.push_back(l); };
  const RunOutcome warm =
      dynopt::testing::runTaskText(reg, text, t.path / "warm", {bounded, point}, keep);
  ASSERT_TRUE(warm.solution.converged);
  EXPECT_LE(warm.solution.iterations, 1) << "cold start: " << cold.solution.iterations;
  EXPECT_NEAR(warm.solution.objective, cold.solution.objective, 1e-9);
  // another mesh: the point is not used (and the run says so), the solve starts from the guess
  lines.clear();
  const RunOutcome other = dynopt::testing::runTaskText(
      reg, text, t.path / "other", {bounded, point, "transcription.intervals=12"}, keep);
  EXPECT_TRUE(other.solution.converged);
  bool said = false;
  for (const auto& l : lines) said = said || l.find("nlp_point not used") != std::string::npos;
  EXPECT_TRUE(said);
  EXPECT_GT(other.solution.iterations, 1);
  // output.write_nlp_point: false writes none
  dynopt::testing::runTaskText(reg, text, t.path / "none", {bounded, "output.write_nlp_point=false"});
  EXPECT_FALSE(fs::exists(t.path / "none" / "nlp_point.csv"));
}

TEST_F(StudyTest, BadNlpPointFileIsAnErrorAtItsKey) {
  TempDir t;
  const auto bad = t.write("p.csv", "kind,value,z_lower,z_upper,name\nx,1,0,0\n");
  const std::string m = buildError(kDi, {"problem.guess.nlp_point=" + bad.string()});
  EXPECT_NE(m.find("p.csv:2:"), std::string::npos) << m;
  EXPECT_NE(m.find("problem.guess.nlp_point"), std::string::npos) << m;
  const std::string missing =
      buildError(kDi, {"problem.guess.nlp_point=" + (t.path / "nope.csv").string()});
  EXPECT_NE(missing.find("--set[1]"), std::string::npos) << missing;
  EXPECT_NE(missing.find("cannot read the NLP point file"), std::string::npos) << missing;
}
