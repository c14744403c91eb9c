// A mid-frequency jaw cycle (5 Hz, A = 10 mm) solved end to end with `dynopt run` and
// post-processed with `dynopt speech metrics`: it converges, meets the opening, closing and
// periodicity constraints, and the metrics add up. The multiple-shooting variant (the seed
// paper's method) is solved too (~2-3 min) and compared with collocation of the same
// control parameterisation (within 2 %).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "engine/io/table_io.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kSrc = DYNOPT_SOURCE_DIR;

int run(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(DYNOPT_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

json readJson(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

struct TempDir {
  fs::path path;
  TempDir() : path(fs::temp_directory_path() / ("speech_cycle_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

}  // namespace

TEST(JawCycle, MidFrequencyCycleConvergesWithCollocation) {
  TempDir tmp;
  const fs::path out = tmp.path / "run";
  // The shipped guess is this task's solution; Ipopt's default bound push (1e-2 instead of the
  // task's 1e-8) moves it 1 % of each range off the bounds, to infeasibility ~2, so the solve
  // has to find the cycle again (~600 iterations, ~6 s).
  const int code = run("run " + kSrc + "/configs/speech/jaw_cycle.yaml -o " + out.string() +
                           " --set solver.progress=false --set solver.ipopt.bound_push=0.01"
                           " --set solver.ipopt.bound_frac=0.01",
                       tmp.path / "run.log");
  ASSERT_EQ(code, 0) << readFile(tmp.path / "run.log");
  const json s = readJson(out / "summary.json");
  EXPECT_TRUE(s["converged"].get<bool>());
  EXPECT_LT(s["max_constraint_violation"].get<double>(), 1e-5);
  std::printf("[ cycle    ] 5 Hz, 10 mm: %s after %d iterations, %.2f s solve; energy %.6g J/cycle\n",
              s["status"].get<std::string>().c_str(), s["iterations"].get<int>(),
              s["time"]["solve_wall_s"].get<double>(), s["objective"].get<double>());

  // periodic: first and last rows of every state agree
  const dynopt::Table st = dynopt::readTable(out / "states.csv");
  for (int c = 1; c < static_cast<int>(st.columns.size()); ++c)
    EXPECT_NEAR(st.data(0, c), st.data(st.rows() - 1, c), 1e-6) << st.columns[c];

  ASSERT_EQ(run("speech metrics " + out.string(), tmp.path / "metrics.log"), 0)
      << readFile(tmp.path / "metrics.log");
  const json m = readJson(out / "speech_metrics.json");
  EXPECT_NEAR(m["frequency_hz"].get<double>(), 5.0, 1e-12);
  // the opening constraint: at least A = 10 mm below the start, which is within c0 = 1.5 mm
  // of the closed incisor height (-37.9 mm)
  const json& inc = m["paths"]["lower_incisor"];
  EXPECT_GE(inc["opening_mm"].get<double>(), 10.0 - 1e-3);
  EXPECT_GE(inc["y0_mm"].get<double>(), -37.9 - 1.5 - 1e-3);
  EXPECT_NEAR(inc["phase_of_lowest"].get<double>(), 0.5, 0.1);
  // energy: the integral reproduces the objective, per second = per cycle x f, terms add up
  const json& e = m["energy"];
  EXPECT_LT(std::abs(e["objective_check"].get<double>()), 1e-9);
  EXPECT_NEAR(e["per_second_W"].get<double>(), 5.0 * e["per_cycle_J"].get<double>(), 1e-12);
  double sum = 0.0;
  for (const auto& [k, v] : m["terms_J"].items()) sum += v.get<double>();
  EXPECT_NEAR(sum, e["per_cycle_J"].get<double>(), 1e-9);
  EXPECT_GT(e["per_cycle_J"].get<double>(), 0.0);
  // the openers do the opening: their burst peaks in the first half of the cycle
  const double ph = m["bursts"]["openers"]["peak_phase"].get<double>();
  EXPECT_GT(ph, 0.0);
  EXPECT_LT(ph, 0.55);
  EXPECT_GT(m["group_energy_J"]["openers"].get<double>(), m["group_energy_J"]["hyoid"].get<double>());
}

TEST(JawCycle, MidFrequencyCycleWithMultipleShooting) {
  TempDir tmp;
  const std::string task = kSrc + "/configs/speech/jaw_cycle_shooting.yaml";
  // the shooting task is valid: 16 control nodes, point constraints on shooting nodes
  ASSERT_EQ(run("check " + task, tmp.path / "check.log"), 0) << readFile(tmp.path / "check.log");
  const std::string check = readFile(tmp.path / "check.log");
  EXPECT_NE(check.find("multiple shooting, 16 intervals, 16 piecewise-linear control nodes"),
            std::string::npos)
      << check;
  // the shipped task starts from the collocation optimum with the same 16-node controls and
  // integrates the 16 intervals on 2 threads (~170 L-BFGS iterations at ~1 s per evaluation)
  const fs::path out = tmp.path / "shoot";
  const int code = run("run " + task + " -o " + out.string() + " --set solver.progress=false",
                       tmp.path / "shoot.log");
  ASSERT_EQ(code, 0) << readFile(tmp.path / "shoot.log");
  const json s = readJson(out / "summary.json");
  EXPECT_EQ(s["transcription"].get<std::string>(), "multiple_shooting");
  EXPECT_TRUE(s["converged"].get<bool>());
  const double shooting = s["objective"].get<double>();
  std::printf("[ shooting ] %s after %d iterations, %.1f s; energy %.6g J/cycle\n",
              s["status"].get<std::string>().c_str(), s["iterations"].get<int>(),
              s["time"]["solve_wall_s"].get<double>(), shooting);
  // collocation with the same control parameterisation (16 linear nodes per muscle)
  const fs::path col = tmp.path / "col";
  ASSERT_EQ(run("run " + kSrc + "/configs/speech/jaw_cycle.yaml -o " + col.string() +
                    " --set solver.progress=false --set transcription.intervals=40"
                    " --set transcription.controls=nodes --set transcription.control_nodes=16",
                tmp.path / "col.log"),
            0)
      << readFile(tmp.path / "col.log");
  const double collocation = readJson(col / "summary.json")["objective"].get<double>();
  std::printf("[ shooting ] collocation, same 16 nodes, 40 intervals: %.6g J/cycle (%+.2f %%)\n",
              collocation, 100.0 * (shooting / collocation - 1.0));
  EXPECT_LT(std::abs(shooting / collocation - 1.0), 0.02);
}
