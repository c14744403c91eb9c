// The `dynopt` command-line tool, run as a real process in a fresh temporary folder per test:
// malformed tasks (exit 2, one located message, nothing written), solver limits (exit 3), the
// results folder (complete, never overwritten without --force), `check` on every shipped
// config, reruns of config.resolved.yaml, the known answers of configs/examples, Ctrl-C.
// Over 600 lines because of the table of malformed tasks (badCases), one entry per message.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "tests/support/cli.hpp"
#include "tests/support/task_fixture.hpp"
#include "tests/support/test_files.hpp"

namespace fs = std::filesystem;

namespace {

using Result = dynopt::testing::CliResult;
using dynopt::testing::slurp;

/// A fresh folder per test, kept when the test fails.
class Sandbox {
 public:
  const fs::path& dir() const { return tmp_.path; }
  void write(const std::string& name, const std::string& text) const { tmp_.write(name, text); }
  /// Runs `dynopt ARGS` in the sandbox (ARGS is shell text).
  Result run(const std::string& args) const {
    return dynopt::testing::runDynopt(dir(), args);
  }
  /// Every folder below the sandbox (results, temporaries...).
  std::vector<std::string> folders() const {
    std::vector<std::string> f;
    for (const auto& e : fs::recursive_directory_iterator(dir()))
      if (e.is_directory()) f.push_back(fs::relative(e.path(), dir()).string());
    return f;
  }
  nlohmann::json summary(const std::string& run_dir) const {
    return nlohmann::json::parse(slurp(dir() / run_dir / "summary.json"));
  }

 private:
  dynopt::testing::TempDir tmp_;
};

const std::string kBase = dynopt::testing::doubleIntegratorTask(
    "transcription: { type: trapezoidal, intervals: 20 }\n"
    "solver: { type: ipopt, hessian: exact }\n"
    "output: { dir: results/di }\n");

/// kBase with `from` replaced by `to` (which must occur).
std::string edit(const std::string& from, const std::string& to, std::string text = kBase) {
  const size_t p = text.find(from);
  if (p == std::string::npos) throw std::logic_error("edit: '" + from + "' not in the base task");
  return text.replace(p, from.size(), to);
}

struct BadCase {
  std::string name;
  std::map<std::string, std::string> files;  ///< task.yaml plus any fragments / data
  std::string args;                          ///< extra command-line arguments
  std::string where;                         ///< regex the message must start with (FILE:LINE:COL)
  std::string what;                          ///< text the message must contain
};

std::vector<BadCase> badCases() {
  const std::string task = "task\\.yaml:[0-9]+:[0-9]+: ";
  return {
      {"unknown_top_level_key",
       {{"task.yaml", kBase + "nmae: x\n"}},
       "",
       "task\\.yaml:12:1: ",
       "nmae: unknown key 'nmae' (did you mean 'name'?)"},
      {"unknown_nested_key_suggests",
       {{"task.yaml", edit("final: 1.0 }", "finel: 1.0 }")}},
       "",
       "task\\.yaml:4:25: ",
       "problem.time.finel: unknown key 'finel' (did you mean 'final'?)"},
      {"wrong_type",
       {{"task.yaml", edit("intervals: 20", "intervals: twenty")}},
       "",
       task,
       "transcription.intervals: expected an integer, got 'twenty'"},
      {"negative_intervals",
       {{"task.yaml", edit("intervals: 20", "intervals: -5")}},
       "",
       task,
       "transcription.intervals: must be >= 1, got -5"},
      {"final_time_below_initial",
       {{"task.yaml", edit("final: 1.0 }", "final: -1.0 }")}},
       "",
       task,
       "problem.time.final: the final time (-1 s) must be greater than the initial time"},
      {"empty_bounds",
       {{"task.yaml", edit("  initial: {", "  bounds: { u: [2, 1] }\n  initial: {")}},
       "",
       "task\\.yaml:5:16: ",
       "problem.bounds.u: empty interval [2, 1]"},
      {"unknown_plant_type",
       {{"task.yaml", edit("double_integrator }", "double_integrater }")}},
       "",
       task,
       "unknown plant type 'double_integrater' (did you mean 'double_integrator'?); "
       "registered plant types: double_integrator, brachistochrone, goddard"},
      {"unknown_cost_type",
       {{"task.yaml", edit("control_effort", "control_efort")}},
       "",
       task,
       "problem.costs[0].type: unknown cost type 'control_efort' (did you mean 'control_effort'?)"},
      {"unknown_variable_in_bounds",
       {{"task.yaml", edit("  initial: {", "  bounds: { uu: [0, 1] }\n  initial: {")}},
       "",
       "task\\.yaml:5:13: ",
       "problem.bounds.uu: no variable matches 'uu' (did you mean 'u'?)"},
      {"unknown_variable_in_initial",
       {{"task.yaml", edit("initial: { x:", "initial: { xx:")}},
       "",
       "task\\.yaml:5:14: ",
       "problem.initial.xx: no variable matches 'xx'"},
      {"missing_include_file",
       {{"task.yaml", kBase + "include: nothere.yaml\n"}},
       "",
       "task\\.yaml:12:10: ",
       "include: cannot open 'nothere.yaml'"},
      {"include_cycle",
       {{"task.yaml", kBase + "include: a.yaml\n"},
        {"a.yaml", "include: b.yaml\n"},
        {"b.yaml", "include: a.yaml\n"}},
       "",
       "b\\.yaml:1:10: ",
       "include cycle: a.yaml -> b.yaml -> a.yaml"},
      {"error_inside_fragment_names_it",
       {{"task.yaml", kBase + "include: frag.yaml\n"},
        {"frag.yaml", "\nsolver: { tolrance: 1 }\n"}},
       "",
       "frag\\.yaml:2:11: ",
       "solver.tolrance: unknown key 'tolrance' (did you mean 'tolerance'?)"},
      {"yaml_syntax_error",
       {{"task.yaml", edit("v: 0.0 }\n  final", "v: 0.0\n  final")}},
       "",
       task,
       "YAML syntax error"},
      {"bad_set_path",
       {{"task.yaml", kBase}},
       "--set problem.tiem.final=2",
       "--set\\[1\\]:1:1: ",
       "problem.tiem: unknown key 'tiem' (did you mean 'time'?)"},
      {"bad_set_value_type",
       {{"task.yaml", kBase}},
       "--set solver.tolerance=1e-6 --set solver.max_iterations=abc",
       "--set\\[2\\]:1:23: ",
       "solver.max_iterations: expected an integer, got 'abc'"},
      {"set_index_out_of_range",
       {{"task.yaml", kBase}},
       "--set 'problem.costs[4].weight=2'",
       "--set\\[1\\]:1:1: ",
       "problem.costs[4]: index out of range (the list has 1 items)"},
      {"linear_solver_ma57",
       {{"task.yaml",
         edit("hessian: exact }", "hessian: exact, ipopt: { linear_solver: ma57 } }")}},
       "",
       task,
       "solver.ipopt.linear_solver: 'ma57' is not available"},
      {"exact_hessian_with_shooting",
       {{"task.yaml",
         edit("type: trapezoidal, intervals: 20", "type: multiple_shooting, intervals: 5")}},
       "",
       "task\\.yaml:10:24: ",
       "solver.hessian: multiple_shooting has no exact Hessian"},
      {"missing_guess_file",
       {{"task.yaml", edit("  costs:", "  guess: { file: previous.sto }\n  costs:")}},
       "",
       "task\\.yaml:7:12: ",
       "problem.guess.file: cannot read the guess file"},
      {"malformed_guess_file",
       {{"task.yaml", edit("  costs:", "  guess: { file: g.csv }\n  costs:")},
        {"g.csv", "time,x,v\n0,0,0\n1,abc,0\n"}},
       "",
       "/[^ ]*/g\\.csv:3:3: ",
       "'abc' is not a finite number (guess file of task.yaml:7:12: problem.guess.file)"},
      {"periodic_map_with_unknown_state",
       {{"task.yaml", edit("transcription:",
                           "  endpoint_constraints:\n    - { type: periodic, map: [ { from: x, to: "
                           "y } ] }\ntranscription:")}},
       "",
       "task\\.yaml:10:",
       "problem.endpoint_constraints[0].map[0].to: no state or control 'y'"},
      {"periodic_map_state_mapped_twice",
       {{"task.yaml", edit("transcription:",
                           "  endpoint_constraints:\n    - { type: periodic, states: [x], map: [ "
                           "{ from: v, to: x, sign: -1 } ] }\ntranscription:")}},
       "",
       "task\\.yaml:10:45: ",
       "problem.endpoint_constraints[0].map[0]: 'x' is mapped twice at the final time (first by "
       "states[0])"},
      {"periodic_map_state_onto_control",
       {{"task.yaml", edit("transcription:",
                           "  endpoint_constraints:\n    - { type: periodic, map: [ { from: x, to: "
                           "u } ] }\ntranscription:")}},
       "",
       task,
       "map[0].to: 'x' is a state but 'u' is a control"},
      {"periodic_map_unpaired_star",
       {{"task.yaml", edit("transcription:",
                           "  endpoint_constraints:\n    - { type: periodic, map: [ { from: '*_r', "
                           "to: '*_l' } ] }\ntranscription:")}},
       "",
       task,
       "map[0].from: no state or control matches '*_r'"},
      {"periodic_sign_not_unit",
       {{"task.yaml", edit("transcription:",
                           "  endpoint_constraints:\n    - { type: periodic, map: [ { from: v, to: "
                           "v, sign: 2 } ] }\ntranscription:")}},
       "",
       task,
       "problem.endpoint_constraints[0].map[0].sign: must be +1 or -1, got 2"},
      {"duplicate_key",
       {{"task.yaml", kBase + "name: again\n"}},
       "",
       "task\\.yaml:12:1: ",
       "name: duplicate key (first given at line 1)"},
      {"missing_plant",
       {{"task.yaml", edit("plant: { type: double_integrator }\n", "")}},
       "",
       "task\\.yaml:1:1: ",
       "plant: missing required key 'plant'"},
      {"unknown_ipopt_option",
       {{"task.yaml", edit("hessian: exact }", "hessian: exact, ipopt: { max_itr: 4 } }")}},
       "",
       task,
       "solver.ipopt.max_itr: Ipopt has no option 'max_itr'"},
      {"ipopt_rejects_value",
       {{"task.yaml", edit("hessian: exact }", "hessian: exact, ipopt: { mu_oracle: nope } }")}},
       "",
       task,
       "solver.ipopt.mu_oracle: Ipopt rejects the value 'nope'"},
      {"odd_exponent_without_smoothing",
       {{"task.yaml", edit("weight: 1.0 }", "weight: 1.0, exponent: 3 }")}},
       "",
       task,
       "problem.costs[0].exponent: exponent 3 needs smoothing > 0"},
      {"displacement_without_state",
       {{"task.yaml", edit("weight: 1.0 }", "weight: 1.0, normalise: displacement }")}},
       "",
       task,
       "problem.costs[0].displacement.state: required when normalise is 'displacement'"},
      {"costs_not_a_list",
       {{"task.yaml", edit("  costs:\n    - { type: control_effort, weight: 1.0 }",
                           "  costs: { type: final_time }")}},
       "",
       task,
       "problem.costs: expected a list [...], got a map"},
      {"free_final_time_unbounded",
       {{"task.yaml", edit("final: 1.0 }", "final: [0.5, .inf] }")}},
       "",
       task,
       "problem.time.final: must be finite"},
      {"path_bound_on_unknown_output",
       {{"task.yaml", edit("transcription:",
                           "  path_constraints: [ { type: bounds, variable: speed, upper: 1 } "
                           "]\ntranscription:")}},
       "",
       task,
       "problem.path_constraints[0].variable: no state, control or output matches 'speed'"},
      {"unknown_normalisation",
       {{"task.yaml", edit("weight: 1.0 }", "weight: 1.0, normalise: time }")}},
       "",
       task,
       "problem.costs[0].normalise: unknown value 'time'; expected one of: none, duration, "
       "displacement"},
  };
}

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, ExitsTwoWithOneLocatedMessageAndWritesNothing) {
  const BadCase& c = GetParam();
  Sandbox box;
  for (const auto& [name, text] : c.files) box.write(name, text);
  const Result r = box.run("run task.yaml " + c.args);
  EXPECT_EQ(r.code, 2) << r.err;
  // one message line, starting with FILE:LINE:COL
  EXPECT_TRUE(std::regex_search(r.err, std::regex("^" + c.where))) << "stderr: " << r.err;
  EXPECT_NE(r.err.find(c.what), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(box.folders().empty()) << "a folder was written: " << box.folders().front();
  // `check` reports the same problem
  const Result k = box.run("check task.yaml " + c.args);
  EXPECT_EQ(k.code, 2);
  EXPECT_EQ(k.err, r.err);
}

INSTANTIATE_TEST_SUITE_P(Cli, BadInput, ::testing::ValuesIn(badCases()),
                         [](const auto& info) { return info.param.name; });

TEST(Cli, AtLeastFifteenDistinctMalformedTasks) {
  const auto cases = badCases();
  std::set<std::string> what;
  for (const auto& c : cases) what.insert(c.what);
  EXPECT_GE(what.size(), 15u);
  EXPECT_EQ(what.size(), cases.size());
}

// ---------------------------------------------------------------------------------------------

TEST(Cli, GoodRunWritesEveryFile) {
  Sandbox box;
  box.write("task.yaml", kBase);
  const Result r = box.run("run task.yaml -o out");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("iter"), std::string::npos) << "progress lines expected on stderr";
  for (const char* f : {"summary.json", "states.csv", "controls.csv", "solution.sto",
                        "iterations.csv", "config.resolved.yaml"})
    EXPECT_TRUE(fs::is_regular_file(box.dir() / "out" / f)) << f;
  const auto s = box.summary("out");
  EXPECT_EQ(s["status"], "converged");
  EXPECT_EQ(s["converged"], true);
  EXPECT_EQ(s["ipopt_status"], 0);
  EXPECT_EQ(s["ipopt_status_name"], "Solve_Succeeded");
  EXPECT_NEAR(s["objective"].get<double>(), 12.0, 0.15);  // trapezoidal, N = 20: ~1e-2 relative
  EXPECT_DOUBLE_EQ(s["cost_terms"]["control_effort"].get<double>(), s["objective"].get<double>());
  EXPECT_LT(s["max_constraint_violation"].get<double>(), 1e-6);
  EXPECT_EQ(s["problem"]["variables"], 3 * 21);
  EXPECT_EQ(s["problem"]["constraints"], 2 * 20);
  EXPECT_GT(s["problem"]["jacobian_nonzeros"].get<int>(), 0);
  EXPECT_GT(s["problem"]["hessian_nonzeros"].get<int>(), 0);
  EXPECT_EQ(s["transcription"], "trapezoidal");
  EXPECT_EQ(s["plant"], "double_integrator");
  EXPECT_FALSE(s["dynopt_version"].get<std::string>().empty());
  const double wall = s["time"]["solve_wall_s"], eval = s["time"]["nlp_evaluation_s"],
               inside = s["time"]["ipopt_internal_s"];
  EXPECT_NEAR(wall - eval, inside, 1e-12);
  const int iters = s["iterations"];
  const std::string states = slurp(box.dir() / "out" / "states.csv");
  EXPECT_EQ(states.rfind("time,x,v\n0,0,0\n", 0), 0u) << states;
  EXPECT_EQ(std::count(states.begin(), states.end(), '\n'), 22);
  EXPECT_EQ(slurp(box.dir() / "out" / "controls.csv").rfind("time,u\n", 0), 0u);
  const std::string sto = slurp(box.dir() / "out" / "solution.sto");
  EXPECT_EQ(
      sto.rfind("di\nversion=1\nnRows=21\nnColumns=4\ninDegrees=no\nendheader\ntime\tx\tv\tu\n", 0),
      0u)
      << sto;
  const std::string it = slurp(box.dir() / "out" / "iterations.csv");
  EXPECT_EQ(std::count(it.begin(), it.end(), '\n'), iters + 2);  // header + iterations 0..n
  const std::string resolved = slurp(box.dir() / "out" / "config.resolved.yaml");
  EXPECT_NE(resolved.find("max_iterations: 1000"), std::string::npos) << "defaults filled in";
  EXPECT_NE(resolved.find("dir: \"out\""), std::string::npos) << "-o recorded";
  EXPECT_EQ(box.folders(), std::vector<std::string>{"out"});
}

TEST(Cli, MaxIterationsExitsThreeAndStillWrites) {
  Sandbox box;
  box.write("task.yaml", kBase);
  const Result r = box.run("run task.yaml -o out --set solver.max_iterations=1");
  EXPECT_EQ(r.code, 3) << r.err;
  const auto s = box.summary("out");
  EXPECT_EQ(s["converged"], false);
  EXPECT_EQ(s["status"], "max_iterations");
  EXPECT_EQ(s["ipopt_status_name"], "Maximum_Iterations_Exceeded");
  EXPECT_TRUE(fs::exists(box.dir() / "out" / "states.csv"));
}

TEST(Cli, ExistingResultsNeedForce) {
  Sandbox box;
  box.write("task.yaml", kBase);
  ASSERT_EQ(box.run("run task.yaml").code, 0);
  const fs::path out = box.dir() / "results" / "di";
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  std::ofstream(out / "marker.txt") << "keep me";
  const std::string before = slurp(out / "summary.json");
  const Result again = box.run("run task.yaml --set solver.max_iterations=1");
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("already exists; use --force"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(out / "marker.txt"), "keep me");
  EXPECT_EQ(slurp(out / "summary.json"), before);
  const Result forced = box.run("run task.yaml --force --set solver.max_iterations=1");
  EXPECT_EQ(forced.code, 3) << forced.err;
  EXPECT_FALSE(fs::exists(out / "marker.txt"));
  EXPECT_EQ(box.summary("results/di")["status"], "max_iterations");
  EXPECT_EQ(box.folders(), (std::vector<std::string>{"results", "results/di"}));
  // --force never replaces the current directory or a folder that is not a run folder
  const Result dot = box.run("run task.yaml -o . --force");
  EXPECT_EQ(dot.code, 2);
  EXPECT_TRUE(fs::exists(box.dir() / "task.yaml"));
  fs::create_directories(box.dir() / "mine");
  std::ofstream(box.dir() / "mine" / "notes.txt") << "precious";
  const Result other = box.run("run task.yaml -o mine --force");
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("does not look like a dynopt results folder"), std::string::npos)
      << other.err;
  EXPECT_EQ(slurp(box.dir() / "mine" / "notes.txt"), "precious");
  // a trailing slash names the same folder
  EXPECT_EQ(box.run("run task.yaml -o fresh/").code, 0);
  EXPECT_TRUE(fs::exists(box.dir() / "fresh" / "summary.json"));
}

TEST(Cli, CheckAcceptsEveryShippedConfig) {
  Sandbox box;
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(DYNOPT_SOURCE_DIR) / "configs")) {
    if (!e.is_regular_file() || e.path().extension() != ".yaml") continue;
    if (e.path().string().find("/fragments/") != std::string::npos) continue;  // include-only
    ++n;
    const Result r = box.run("check '" + e.path().string() + "'");
    EXPECT_EQ(r.code, 0) << e.path() << "\n" << r.err;
    if (e.path().string().find("/models/") != std::string::npos) {  // model files: a summary
      EXPECT_NE(r.out.find("is a valid model file"), std::string::npos) << r.out;
      continue;
    }
    if (r.out.find("sweep: ") == 0) {  // sweep files: the task at the grid's corners
      EXPECT_NE(r.out.find("is a valid sweep"), std::string::npos) << r.out;
      continue;
    }
    EXPECT_NE(r.out.find("NLP: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("states ("), std::string::npos) << r.out;
  }
  EXPECT_GE(n, 5);
  EXPECT_TRUE(box.folders().empty());
}

TEST(Cli, CheckSweepBuildsTheTaskAtTheGridCorners) {
  Sandbox box;
  box.write("di.yaml", kBase);
  box.write("good.yaml",
            "task: di.yaml\naxes:\n  - {key: problem.time.final, values: [1, 2, 4], "
            "transform: reciprocal}\n  - {key: transcription.intervals, values: [10, 30]}\n");
  const Result ok = box.run("check good.yaml");
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("points: 6 (2 axes)"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("checked at 4 corner point(s)"), std::string::npos) << ok.out;
  // the last value of the second axis is invalid for the task: found without solving
  box.write("bad.yaml",
            "task: di.yaml\naxes:\n  - {key: problem.time.final, values: [1, 2]}\n"
            "  - {key: transcription.intervals, values: [10, 0]}\n");
  const Result bad = box.run("check bad.yaml");
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.err.find("transcription.intervals"), std::string::npos) << bad.err;
  // a misspelt sweep key: file, line and key
  box.write("typo.yaml", "task: di.yaml\naxis:\n  - {key: problem.time.final, values: [1]}\n");
  const Result typo = box.run("check typo.yaml");
  EXPECT_EQ(typo.code, 2) << typo.out;
  EXPECT_NE(typo.err.find("typo.yaml:2:1"), std::string::npos) << typo.err;
  EXPECT_NE(typo.err.find("axes"), std::string::npos) << typo.err;
  EXPECT_TRUE(box.folders().empty());
}

TEST(Cli, SweepWithABadOverrideFailsOnceBeforeAnyPoint) {
  Sandbox box;
  box.write("di.yaml", kBase);
  box.write("s.yaml", "task: di.yaml\noutput: out\naxes:\n  - {key: problem.time.final, values: [1, 2]}\n");
  // a key the task does not have: one message from the task checker, exit 2, nothing written
  const Result r = box.run("sweep s.yaml --set transcription.intervalz=10");
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("the task does not build with the sweep's overrides"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("transcription.intervalz"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("FAILED"), std::string::npos) << "no point may be launched:\n" << r.err;
  EXPECT_TRUE(box.folders().empty());
  // a good override runs
  const Result ok = box.run("sweep s.yaml --set transcription.intervals=10");
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(box.dir() / "out" / "table.csv"));
}

TEST(Cli, ResolvedConfigRepeatsTheRun) {
  Sandbox box;
  const std::string ex = std::string(DYNOPT_SOURCE_DIR) + "/configs/examples/brachistochrone.yaml";
  ASSERT_EQ(box.run("run '" + ex + "' -o first --set transcription.intervals=20").code, 0);
  const Result r = box.run("run first/config.resolved.yaml -o second");
  ASSERT_EQ(r.code, 0) << r.err;
  const double a = box.summary("first")["objective"], b = box.summary("second")["objective"];
  EXPECT_EQ(a, b);
  EXPECT_EQ(box.summary("first")["iterations"], box.summary("second")["iterations"]);
  EXPECT_EQ(box.summary("second")["problem"]["variables"], 41 * 4 + 1)
      << "HS with 20 intervals: 41 points x (3 states + 1 control) + tf";
}

struct Known {
  std::string file;
  double answer;
  double rel_tol;
};

class KnownAnswer : public ::testing::TestWithParam<Known> {};

TEST_P(KnownAnswer, ExampleSolvesToTheKnownObjective) {
  const Known& k = GetParam();
  Sandbox box;
  const std::string ex = std::string(DYNOPT_SOURCE_DIR) + "/configs/examples/" + k.file;
  const Result r = box.run("run '" + ex + "' -o out");
  ASSERT_EQ(r.code, 0) << r.err;
  const double J = box.summary("out")["objective"];
  EXPECT_LE(std::abs(J - k.answer), k.rel_tol * std::abs(k.answer))
      << k.file << ": objective " << J << ", known " << k.answer;
}

INSTANTIATE_TEST_SUITE_P(Cli, KnownAnswer,
                         ::testing::Values(Known{"double_integrator.yaml", 12.0, 2e-3},
                                           Known{"double_integrator_hs.yaml", 12.0, 1e-6},
                                           Known{"brachistochrone.yaml", std::sqrt(M_PI / 9.80665),
                                                 1e-4},
                                           Known{"goddard.yaml", -1.01283, 1e-3},
                                           Known{"bryson_denham.yaml", 4.0, 1e-3}),
                         [](const auto& info) {
                           std::string n = info.param.file.substr(0, info.param.file.find('.'));
                           return n;
                         });

TEST(Cli, ShootingTranscriptionsSolveTheDoubleIntegrator) {
  Sandbox box;
  box.write("task.yaml", edit("hessian: exact }", "hessian: limited_memory, tolerance: 1.0e-9 }"));
  for (const std::string t : {"{type: single_shooting, control_nodes: 5}",
                              "{type: multiple_shooting, intervals: 4, control_nodes: 5}"}) {
    const std::string out = t.find("single") != std::string::npos ? "single" : "multiple";
    const Result r = box.run("run task.yaml -o " + out + " --set 'transcription=" + t + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    // u* = 6 - 12 t is piecewise linear: represented exactly by the control nodes
    EXPECT_NEAR(box.summary(out)["objective"].get<double>(), 12.0, 12.0 * 1e-4) << t;
    EXPECT_EQ(box.summary(out)["transcription"], out + "_shooting");
  }
}

TEST(Cli, DerivativeCheckIsReported) {
  Sandbox box;
  box.write("task.yaml", kBase);
  const Result r = box.run("run task.yaml -o out --check-derivatives");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("derivative check at the start point"), std::string::npos);
  const auto s = box.summary("out");
  EXPECT_EQ(s["derivative_check"]["ok"], true);
  EXPECT_LT(s["derivative_check"]["max_error"].get<double>(), 1e-6);
}

TEST(Cli, HelpVersionAndMisuse) {
  Sandbox box;
  for (const std::string a : {"--help", "-h", "run --help", "check -h", "describe --help"}) {
    const Result r = box.run(a);
    EXPECT_EQ(r.code, 0) << a;
    EXPECT_NE(r.out.find("usage: dynopt"), std::string::npos) << a << ": " << r.out;
  }
  const Result v = box.run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_TRUE(std::regex_search(v.out, std::regex("^dynopt [0-9]+\\.[0-9]+\\.[0-9]+")));
  EXPECT_EQ(box.run("").code, 2);
  EXPECT_EQ(box.run("frobnicate").code, 2);
  EXPECT_EQ(box.run("run").code, 2);
  const Result opt = box.run("run task.yaml --forse");
  EXPECT_EQ(opt.code, 2);
  EXPECT_NE(opt.err.find("unknown option '--forse' (did you mean '--force'?)"), std::string::npos);
  const Result missing = box.run("run nothere.yaml");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("nothere.yaml: cannot open"), std::string::npos) << missing.err;
  EXPECT_TRUE(box.folders().empty());
}

TEST(Cli, DescribeListsComponentsAndFields) {
  Sandbox box;
  const Result all = box.run("describe");
  ASSERT_EQ(all.code, 0);
  for (const char* t : {"double_integrator", "brachistochrone", "goddard", "control_effort",
                        "final_time", "endpoint_value", "integral_of_square", "plant_output",
                        "bounds", "periodic", "trapezoidal", "hermite_simpson", "single_shooting",
                        "multiple_shooting", "ipopt", "final_guess", "write_sto"})
    EXPECT_NE(all.out.find(t), std::string::npos) << t;
  const Result one = box.run("describe control_effort");
  EXPECT_EQ(one.code, 0);
  EXPECT_NE(one.out.find("exponent"), std::string::npos);
  EXPECT_EQ(one.out.find("gravity"), std::string::npos);
  const Result two = box.run("describe endpoint_value");  // a cost and an endpoint constraint
  EXPECT_NE(two.out.find("cost endpoint_value"), std::string::npos) << two.out;
  EXPECT_NE(two.out.find("endpoint_constraint endpoint_value"), std::string::npos);
  const Result kind = box.run("describe transcription");
  EXPECT_NE(kind.out.find("interpolate_control_midpoints"), std::string::npos);
  const Result bad = box.run("describe contol_effort");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("did you mean 'control_effort'?"), std::string::npos) << bad.err;
}

TEST(Cli, InterruptStopsAfterTheCurrentIterationAndWrites) {
  Sandbox box;
  const std::string ex = std::string(DYNOPT_SOURCE_DIR) + "/configs/examples/goddard.yaml";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (chdir(box.dir().c_str()) != 0) _exit(127);
    const int fd = open("_stderr.txt", O_CREAT | O_WRONLY | O_TRUNC, 0644);
    dup2(fd, 2);
    const int nul = open("/dev/null", O_WRONLY);
    dup2(nul, 1);
    execl(DYNOPT_BINARY, "dynopt", "run", ex.c_str(), "-o", "out", "--set",
          "transcription.intervals=3000", "--set", "solver.hessian=limited_memory", "--set",
          "solver.max_iterations=100000", static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  bool started = false;
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
    if (slurp(box.dir() / "_stderr.txt").find("iter    1") != std::string::npos) {
      started = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_TRUE(started) << slurp(box.dir() / "_stderr.txt");
  kill(pid, SIGINT);
  int status = 0;
  bool done = false;
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      done = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!done) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
  }
  ASSERT_TRUE(done) << "dynopt did not stop after SIGINT";
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 3) << slurp(box.dir() / "_stderr.txt");
  const auto s = box.summary("out");
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_EQ(s["converged"], false);
  EXPECT_NE(slurp(box.dir() / "_stderr.txt").find("interrupted: stopping"), std::string::npos);
}

}  // namespace

TEST(Cli, SweepPointsLiveUnderPointsAndTheSweepWritesItsReport) {
  Sandbox box;
  box.write("di.yaml", kBase);
  box.write("s.yaml",
            "task: di.yaml\noutput: out\naxes:\n  - {key: problem.time.final, values: [1, 2]}\n");
  const Result r = box.run("sweep s.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
  std::set<std::string> top;
  for (const auto& e : fs::directory_iterator(box.dir() / "out")) top.insert(e.path().filename());
  EXPECT_EQ(top, (std::set<std::string>{"points", "report.html", "table.csv", "table.json"}));
  for (const char* p : {"point_0-1", "point_1-2"}) {
    EXPECT_TRUE(fs::exists(box.dir() / "out" / "points" / p / "summary.json")) << p;
    EXPECT_TRUE(fs::exists(box.dir() / "out" / "points" / (std::string(p) + ".log"))) << p;
  }
  EXPECT_NE(r.err.find("sweep: report written to out/report.html"), std::string::npos) << r.err;
  const std::string rep = slurp(box.dir() / "out" / "report.html");
  EXPECT_NE(rep.find("\"report\":\"points/point_0-1/report.html\""), std::string::npos);
  // a sweep folder of the earlier layout (points beside the table) resumes: moved into points/
  fs::rename(box.dir() / "out" / "points" / "point_0-1", box.dir() / "out" / "point_0-1");
  fs::rename(box.dir() / "out" / "points" / "point_0-1.log", box.dir() / "out" / "point_0-1.log");
  const Result again = box.run("sweep s.yaml");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("moved 1 point folder(s) of an earlier sweep into out/points"),
            std::string::npos)
      << again.err;
  EXPECT_NE(again.err.find("2 of 2 points already finished"), std::string::npos) << again.err;
  EXPECT_TRUE(fs::exists(box.dir() / "out" / "points" / "point_0-1.log"));
  EXPECT_FALSE(fs::exists(box.dir() / "out" / "point_0-1"));
  // report: false skips the report
  box.write("n.yaml", "task: di.yaml\noutput: n\nreport: false\naxes:\n"
                      "  - {key: problem.time.final, values: [1]}\n");
  ASSERT_EQ(box.run("sweep n.yaml").code, 0);
  EXPECT_FALSE(fs::exists(box.dir() / "n" / "report.html"));
}

TEST(Cli, ReportCommand) {
  Sandbox box;
  box.write("di.yaml", kBase);
  ASSERT_EQ(box.run("run di.yaml -o r").code, 0);
  EXPECT_FALSE(fs::exists(box.dir() / "r" / "report.html"));  // not a musculoskeletal plant
  const Result ok = box.run("report r -o page.html");
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.err.find("report written to page.html"), std::string::npos) << ok.err;
  EXPECT_NE(slurp(box.dir() / "page.html").find("<!DOCTYPE html>"), std::string::npos);
  EXPECT_EQ(box.run("report --help").code, 0);
  for (const char* bad :
       {"report", "report nothing", "report r --bogus", "report r -o r", "report r r"}) {
    const Result e = box.run(bad);
    EXPECT_EQ(e.code, 2) << bad << ": " << e.err;
    EXPECT_NE(e.err.find("dynopt: error: "), std::string::npos) << bad << ": " << e.err;
  }
  // a folder that is no run: the missing file is named
  box.write("empty/x.txt", "");
  const Result none = box.run("report empty");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("no config.resolved.yaml"), std::string::npos) << none.err;
}
