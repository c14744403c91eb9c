// From typed configs to a built and solved study (engine/study/study.hpp): errors found while
// building, located at their key; the description of the problem; guesses from a result folder
// and from a file.
#include "engine/study/study.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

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
  // one constraint more (an inactive mean-speed bound): the variables match, so the point is
  // used; the multipliers go over by constraint name and the new one starts at 0
  lines.clear();
  const RunOutcome more = dynopt::testing::runTaskText(
      reg, text, t.path / "more",
      {bounded, point,
       "problem.endpoint_constraints=[{type: average_rate, variable: x, lower: 0.5}]"},
      keep);
  ASSERT_TRUE(more.solution.converged);
  said = false;
  for (const auto& l : lines)
    said = said || l.find("constraints by name: 40 of 41 matched, the others start at 0, 0 of "
                          "the point's dropped") != std::string::npos;
  EXPECT_TRUE(said) << ::testing::PrintToString(lines);
  EXPECT_LE(more.solution.iterations, 1) << "cold start: " << cold.solution.iterations;
  EXPECT_NEAR(more.solution.objective, cold.solution.objective, 1e-9);
  // output.write_nlp_point: false writes none
  dynopt::testing::runTaskText(reg, text, t.path / "none", {bounded, "output.write_nlp_point=false"});
  EXPECT_FALSE(fs::exists(t.path / "none" / "nlp_point.csv"));
}

// The stationarity report of a run (summary.json "stationarity"): at a tight solution the
// residual of the Lagrangian's gradient is at Ipopt's tolerance (the fixed end states, which
// Ipopt returns no multipliers for, left out), and it names the variable groups; a run stopped after one iteration is far from stationary; output.stationarity: false
// leaves it out.
TEST_F(StudyTest, StationarityReportOfARun) {
  TempDir t;
  const std::string text = dynopt::testing::doubleIntegratorTask(
      "transcription: { type: hermite_simpson, intervals: 10 }\n"
      "solver: { type: ipopt, tolerance: 1.0e-9, progress: false }\n");
  const RunOutcome done =
      dynopt::testing::runTaskText(reg, text, t.path / "done", {"plant.control_bound=5"});
  ASSERT_TRUE(done.solution.converged);
  ASSERT_TRUE(done.solution.stationarity.has_value());
  const StationarityReport& st = *done.solution.stationarity;
  EXPECT_LT(st.max_abs, 1e-6);
  EXPECT_FALSE(st.groups.empty());
  for (const auto& v : st.violations) EXPECT_LT(v.value, 1e-6) << v.name;
  const std::string summary = dynopt::testing::slurp(t.path / "done" / "summary.json");
  EXPECT_NE(summary.find("\"stationarity\""), std::string::npos);
  EXPECT_NE(summary.find("\"largest_violations\""), std::string::npos);

  const RunOutcome early = dynopt::testing::runTaskText(
      reg, text, t.path / "early", {"plant.control_bound=5", "solver.max_iterations=1"});
  ASSERT_TRUE(early.solution.stationarity.has_value());
  EXPECT_GT(early.solution.stationarity->max_abs, 1e3 * st.max_abs);

  const RunOutcome off = dynopt::testing::runTaskText(
      reg, text, t.path / "off", {"plant.control_bound=5", "output.stationarity=false"});
  EXPECT_FALSE(off.solution.stationarity.has_value());
  EXPECT_EQ(dynopt::testing::slurp(t.path / "off" / "summary.json").find("\"stationarity\""),
            std::string::npos);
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

TEST_F(StudyTest, PerturbedGuessIsSeededSmoothBoundedAndClipped) {
  TempDir d;
  LoadedTask t = task(kDi, {"output.dir=" + (d.path / "first").string()});
  RunOptions ro;
  ro.log = [](const std::string&) {};
  const RunOutcome first = runTask(t, reg, ro);
  ASSERT_EQ(first.exit_code, 0);
  const std::string res = "problem.guess.result=" + (d.path / "first").string();
  auto start = [&](const std::vector<std::string>& sets) {
    Study s(task(kDi, sets), reg, [](const std::string&) {});
    std::vector<double> z(s.transcription().nlp().numVariables());
    s.transcription().nlp().startPoint(z.data());
    return s.transcription().unpack(z.data());
  };
  const Trajectory& prev = first.solution.trajectory;
  const double a = 0.2;
  const std::string amp = "problem.guess.perturb.amplitude=0.2";
  const Trajectory p5 = start({res, amp, "problem.guess.perturb.seed=5"});
  const Trajectory q5 = start({res, amp, "problem.guess.perturb.seed=5"});
  const Trajectory p6 = start({res, amp, "problem.guess.perturb.seed=6"});
  ASSERT_EQ(p5.size(), prev.size());
  EXPECT_EQ(p5.states, q5.states);  // deterministic for a seed
  EXPECT_EQ(p5.controls, q5.controls);
  EXPECT_GT((p5.states - p6.states).cwiseAbs().maxCoeff(), 1e-3);  // another seed, another start
  // each variable moves by at most a x its range over the guess, by a sum of a constant and
  // one harmonic over the time span (so the differences of a column span a 3-dimensional space)
  for (const auto* m : {&prev.states, &prev.controls}) {
    const Eigen::MatrixXd& got = m == &prev.states ? p5.states : p5.controls;
    for (int c = 0; c < m->cols(); ++c) {
      const double range = m->col(c).maxCoeff() - m->col(c).minCoeff();
      const Eigen::VectorXd delta = got.col(c) - m->col(c);
      EXPECT_LE(delta.cwiseAbs().maxCoeff(), a * range * (1.0 + 1e-12)) << c;
      EXPECT_GT(delta.cwiseAbs().maxCoeff(), 0.0) << c;
      const int n = static_cast<int>(prev.time.size());
      Eigen::MatrixXd basis(n, 3);
      const double t0 = prev.time.front(), span = prev.time.back() - t0;
      for (int r = 0; r < n; ++r) {
        const double w = 2.0 * std::numbers::pi * (prev.time[r] - t0) / span;
        basis.row(r) << 1.0, std::sin(w), std::cos(w);
      }
      // (interior rows: the start point keeps x and v at their fixed initial and final values)
      const Eigen::MatrixXd B = basis.middleRows(1, n - 2);
      const Eigen::VectorXd D = delta.segment(1, n - 2);
      const Eigen::VectorXd fit = B * B.colPivHouseholderQr().solve(D);
      EXPECT_LT((fit - D).cwiseAbs().maxCoeff(), 1e-9 * range) << c;
    }
  }
  // clipped to the bounds: a huge amplitude ends on them (x in [-10, 10], u unbounded here)
  const Trajectory big = start({res, "problem.guess.perturb.amplitude=100",
                                "problem.guess.perturb.seed=5"});
  EXPECT_LE(big.states.col(0).cwiseAbs().maxCoeff(), 10.0);
  EXPECT_EQ(big.states.col(0).cwiseAbs().maxCoeff(), 10.0);
  // without a guess to perturb: an error at the key
  EXPECT_NE(buildError(kDi, {amp}).find("problem.guess.perturb.amplitude: perturbs a guess file"),
            std::string::npos)
      << buildError(kDi, {amp});
}
