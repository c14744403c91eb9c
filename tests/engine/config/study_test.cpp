// From typed configs to solutions: errors found while building (located at their key), the
// registered costs and constraints against known answers, derivatives of the combinators, CSV
// and .sto tables, and the atomic result folder.
#include "engine/study/study.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "engine/components/point_functions.hpp"
#include "engine/components/register_engine.hpp"
#include "engine/config/config_loader.hpp"
#include "engine/config/registry.hpp"
#include "engine/config/task_config.hpp"
#include "engine/function/derivative_check.hpp"
#include "engine/io/result_writer.hpp"
#include "engine/io/table_io.hpp"
#include "engine/ocp/functions.hpp"
#include "tasks/examples/register_examples.hpp"

using namespace dynopt;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "dynopt_study_XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

class StudyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    registerEngine(reg);
    tasks::registerExamples(reg);
  }
  LoadedTask task(const std::string& text, const std::vector<std::string>& sets = {}) {
    ConfigNode root = parseYaml(text, "t.yaml");
    for (size_t i = 0; i < sets.size(); ++i) applyOverride(root, sets[i], static_cast<int>(i) + 1);
    return readTask(root, reg, "t.yaml");
  }
  std::string buildError(const std::string& text, const std::vector<std::string>& sets = {}) {
    try {
      Study s(task(text, sets), reg, [](const std::string&) {});
    } catch (const ConfigError& e) {
      return e.what();
    } catch (const std::exception& e) {
      return std::string("WRONG EXCEPTION: ") + e.what();
    }
    return "";
  }
  Solution solve(const std::string& text, const std::vector<std::string>& sets = {}) {
    Study s(task(text, sets), reg, [](const std::string&) {});
    return s.solve();
  }
  RegistrySet reg;
};

// Minimum effort double integrator, Hermite-Simpson (exact for the cubic optimum): J* = 12.
const char* kDi = R"(name: di
plant: { type: double_integrator }
problem:
  time: { initial: 0.0, final: 1.0 }
  initial: { x: 0.0, v: 0.0 }
  final: { x: 1.0, v: 0.0 }
  costs:
    - { type: control_effort, weight: 1.0 }
transcription: { type: hermite_simpson, intervals: 10 }
solver: { type: ipopt, tolerance: 1.0e-10, progress: false, bound_relax_factor: 0 }
)";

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
                .find(":1:64: problem.endpoint_constraints[0].map[0].to: no state 'vv' (did you "
                      "mean 'v'?)"),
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

TEST_F(StudyTest, ControlEffortKnownAnswer) {
  const Solution s = solve(kDi);
  EXPECT_TRUE(s.converged) << s.status;
  EXPECT_NEAR(s.objective, 12.0, 1e-7);
  ASSERT_EQ(s.cost_terms.size(), 1u);
  EXPECT_EQ(s.cost_terms[0].first, "control_effort");
}

TEST_F(StudyTest, IntegralOfSquareMatchesControlEffort) {
  const Solution s = solve(kDi, {"problem.costs=[{type: integral_of_square, variables: [u]}]"});
  EXPECT_NEAR(s.objective, 12.0, 1e-7);
}

TEST_F(StudyTest, NormalisationByDurationAndDisplacement) {
  // T = 2 s, distance 1 m: J = 12 / T^3 = 1.5; by duration 0.75
  Solution s = solve(kDi, {"problem.time.final=2.0", "problem.costs[0].normalise=duration"});
  EXPECT_NEAR(s.objective, 0.75, 1e-7);
  // distance 2 m in 1 s: J = 12 * 4 = 48; by displacement x(tf) - x(0) = 2 -> 24
  s = solve(kDi, {"problem.final.x=2.0", "problem.costs[0].normalise=displacement",
                  "problem.costs[0].displacement.state=x"});
  EXPECT_NEAR(s.objective, 24.0, 1e-6);
  EXPECT_NE(buildError(kDi, {"problem.costs[0].normalise=displacement"})
                .find("problem.costs[0].displacement.state: required when normalise is "
                      "'displacement'"),
            std::string::npos);
}

TEST_F(StudyTest, PeriodicMapWithSignAndOffset) {
  // x(tf) = x(0) + 1 and v(tf) = -v(0) = 0 replace the final bounds: same answer J* = 12
  const Solution s =
      solve(kDi, {"problem.final={}",
                  "problem.endpoint_constraints=[{type: periodic, map: [{from: x, to: x, offset: "
                  "1}, {from: v, to: v, sign: -1}]}]"});
  EXPECT_TRUE(s.converged);
  EXPECT_NEAR(s.objective, 12.0, 1e-7);
  const auto& tr = s.trajectory;
  EXPECT_NEAR(tr.states(tr.size() - 1, 0), 1.0, 1e-8);
}

TEST_F(StudyTest, EndpointValueConstraintAndCost) {
  Solution s = solve(kDi, {"problem.final={v: 0.0}",
                           "problem.endpoint_constraints=[{type: endpoint_value, variable: x, "
                           "lower: 1.0, upper: 1.0}]"});
  EXPECT_NEAR(s.objective, 12.0, 1e-7);
  // the final position as a cost (weight 1) next to the effort: min int u^2 + 10 x(1)... with
  // x(1) free and v(1) = 0: x moves backwards; just check the term is reported and consistent
  s = solve(kDi,
            {"problem.final={v: 0.0}",
             "problem.costs[1]={type: endpoint_value, variable: x, weight: -1.0, name: reach}"});
  ASSERT_EQ(s.cost_terms.size(), 2u);
  EXPECT_EQ(s.cost_terms[1].first, "reach");
  EXPECT_NEAR(s.cost_terms[1].second, -s.trajectory.states(s.trajectory.size() - 1, 0), 1e-10);
  // min int u^2 - x(1): x(1) = 1/12 maximises -(12 x^2) + x, J = -1/48
  EXPECT_NEAR(s.objective, -1.0 / 48.0, 1e-8);
}

TEST_F(StudyTest, PathBoundOnAPlantOutput) {
  // Bryson-Denham-like bound on kinetic energy v^2/2 <= 0.5 (|v| <= 1) while moving 1 m in 1 s:
  // feasible only with v = 1 throughout the interior, so the bound must bind.
  const Solution free = solve(kDi);
  const Solution s = solve(kDi, {"problem.path_constraints=[{type: bounds, variable: "
                                 "kinetic_energy, upper: 0.6}]"});
  EXPECT_TRUE(s.converged);
  EXPECT_GT(s.objective, free.objective + 1.0);
  for (int i = 0; i < s.trajectory.size(); i += 2)  // mesh points (HS interleaves midpoints)
    EXPECT_LE(0.5 * std::pow(s.trajectory.states(i, 1), 2), 0.6 + 1e-8);
}

TEST_F(StudyTest, PlantOutputCostIntegratesPower) {
  // int u v dt = [v^2/2] from 0 to 1 = 0 for rest-to-rest at any feasible point (up to the
  // quadrature error, which the optimiser may exploit a little)
  const Solution s = solve(kDi, {"problem.costs[1]={type: plant_output, output: power, weight: "
                                 "1.0}",
                                 "transcription.intervals=40"});
  ASSERT_EQ(s.cost_terms.size(), 2u);
  EXPECT_EQ(s.cost_terms[1].first, "plant_output");
  EXPECT_NEAR(s.cost_terms[1].second, 0.0, 1e-5);
  EXPECT_NEAR(s.objective, 12.0, 1e-5);
  // an output's value at t0 or tf is an endpoint_value (kinetic energy at rest: 0); the retired
  // `at` of plant_output says so at its key
  const Solution e = solve(kDi, {"problem.costs[1]={type: endpoint_value, variable: "
                                 "kinetic_energy, at: final}"});
  EXPECT_NEAR(e.cost_terms[1].second, 0.0, 1e-12);
  EXPECT_NE(buildError(kDi, {"problem.costs[1]={type: plant_output, output: kinetic_energy, "
                             "at: final}"})
                .find("problem.costs[1].at: 'at' is no longer a key here: plant_output is the "
                      "integral of the output over the motion; for its value at t0 or tf use "
                      "{type: endpoint_value"),
            std::string::npos);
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

TEST(Combinators, StackAndSumOfSquaresDerivatives) {
  auto plant = tasks::makeGoddardWithOutputs({});
  const auto pl = plant->pointLayout();
  const auto lin = makeLinearFunction(
      pl.size(), {{0.5, {{pl.x(0), 2.0}, {pl.u(0), -1.0}}}, {0.0, {{pl.x(1), 1.0}}}}, "lin");
  const auto outs = plant->outputs({"drag"});
  const auto stack = makeStack({lin, outs}, "stack");
  const auto sos = makeSumOfSquares(stack, 0.7, "sos");
  ASSERT_EQ(stack->numOutputs(), 3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> w = {U(rng), 1.0 + 0.01 * U(rng), U(rng), 0.6 + 0.4 * U(rng), 3.5 * U(rng)};
    for (const auto& f : {stack, sos}) {
      const DerivativeReport r = checkPointFunction(*f, w);
      EXPECT_TRUE(r.ok(1e-6)) << f->name() << ": " << r.max_error << " " << r.worst;
    }
  }
}

TEST(Tables, CsvAndStoRoundTripAtFullPrecision) {
  TempDir d;
  Table t;
  t.columns = {"time", "x", "v/y"};
  t.data.resize(3, 3);
  t.data << 0.0, 0.1 + 0.2, -1e-300, 0.5, 1.0 / 3.0, 2.0, 1.0, 1e10, -7.25;
  for (bool sto : {false, true}) {
    const fs::path p = d.path / (sto ? "t.sto" : "t.csv");
    {
      std::ofstream os(p);
      if (sto)
        writeSto(os, t, "name");
      else
        writeCsv(os, t);
    }
    const Table b = readTable(p);
    EXPECT_EQ(b.columns, t.columns);
    EXPECT_TRUE(b.data == t.data) << b.data;
  }
  std::ifstream sto(d.path / "t.sto");
  std::string all((std::istreambuf_iterator<char>(sto)), {});
  EXPECT_EQ(
      all.rfind("name\nversion=1\nnRows=3\nnColumns=3\ninDegrees=no\nendheader\ntime\tx\tv/y\n", 0),
      0u)
      << all;
}

TEST(Tables, BadFilesAreLocated) {
  TempDir d;
  auto err = [&](const std::string& text) {
    std::ofstream(d.path / "g.csv") << text;
    try {
      readTable(d.path / "g.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(err("time,x\n0,1\n1,abc\n").find("g.csv:3:3: 'abc' is not a finite number"),
            std::string::npos);
  EXPECT_NE(err("time,x\n0,1\n0,2\n").find("g.csv:3:1: time must be strictly increasing"),
            std::string::npos);
  EXPECT_NE(err("t,x\n0,1\n").find("g.csv:1:1: the first column must be 'time'"),
            std::string::npos);
  EXPECT_NE(err("time,x\n0,1,2\n").find("g.csv:2:1: expected 2 values, got 3"), std::string::npos);
  EXPECT_NE(err("a\nversion=1\ninDegrees=yes\nendheader\ntime\tq\n0\t1\n").find("inDegrees=yes"),
            std::string::npos);
}

TEST(ResultFolder, AtomicNeverOverwritesUnlessForced) {
  TempDir d;
  Solution s;
  s.name = "t";
  s.status = "converged";
  s.trajectory.time = {0.0, 1.0};
  s.trajectory.state_names = {"x"};
  s.trajectory.states = Eigen::MatrixXd::Zero(2, 1);
  s.trajectory.controls = Eigen::MatrixXd::Zero(2, 0);
  const fs::path dir = d.path / "runs" / "a";
  writeResultFolder(dir, s, "name: t\n", {});
  for (const char* f : {"summary.json", "states.csv", "controls.csv", "solution.sto",
                        "iterations.csv", "config.resolved.yaml"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ofstream(dir / "marker") << "old";
  EXPECT_THROW(writeResultFolder(dir, s, "name: t\n", {}), InputError);
  EXPECT_TRUE(fs::exists(dir / "marker"));
  ResultOptions force;
  force.force = true;
  force.write_sto = false;
  writeResultFolder(dir, s, "name: t2\n", force);
  EXPECT_FALSE(fs::exists(dir / "marker"));
  EXPECT_FALSE(fs::exists(dir / "solution.sto"));
  // nothing but the run folder is left next to it (no temporary or old siblings)
  int entries = 0;
  for (const auto& e : fs::directory_iterator(d.path / "runs")) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 1);
}
