// Faults inside a run lose nothing (engine/study/study.hpp, runTask): a plant that returns NaN
// at some iterates or at the guess, and CVODES failing inside multiple shooting, each end in a
// clean stop (exit code 3) with a complete results folder whose states are finite and whose
// summary.json says what happened (stop_reason, iterate, nonfinite_evaluations); a memory limit
// stops after the iteration that exceeds it; peak memory is recorded.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/config/task_config.hpp"
#include "engine/io/table_io.hpp"
#include "engine/ocp/kernel_plant.hpp"
#include "tests/support/task_fixture.hpp"
#include "tests/support/test_files.hpp"

using namespace dynopt;
using dynopt::testing::slurp;
using dynopt::testing::TempDir;
namespace fs = std::filesystem;

namespace {

/// The double integrator (x' = v, v' = u) whose acceleration is NaN once v > limit (m/s): a
/// model leaving its valid range. Rest to rest over 1 m in 1 s needs v up to 1.5 m/s.
struct NanBeyondKernel {
  double limit;
  template <class T>
  void operator()(const T* w, T* xd) const {  // w = [t, x, v, u]
    xd[0] = w[2];
    xd[1] = w[2] > limit ? T(std::numeric_limits<double>::quiet_NaN()) : T(w[3]);
  }
};

struct NanBeyondConfig {
  double limit = 1.2;
  template <class V>
  void visit(V& v) {
    v("limit", limit, "m/s", "speed beyond which the acceleration is NaN");
  }
  bool operator==(const NanBeyondConfig&) const = default;
};

VariableInfo var(const std::string& name, const std::string& unit, double lo, double hi) {
  VariableInfo v;
  v.name = name;
  v.unit = unit;
  v.bounds = {lo, hi};
  return v;
}

class Faults : public dynopt::testing::TaskFixture {
 protected:
  void SetUp() override {
    TaskFixture::SetUp();
    plantRegistry(reg).add<NanBeyondConfig>(
        "nan_beyond", "double integrator, v' = NaN beyond v = limit",
        [](const NanBeyondConfig& c, const PlantContext&) -> PlantPtr {
          return std::make_shared<KernelPlant<NanBeyondKernel>>(
              NanBeyondKernel{c.limit},
              std::vector<VariableInfo>{var("x", "m", -10, 10), var("v", "m/s", -10, 10)},
              std::vector<VariableInfo>{var("u", "m/s^2", -50, 50)}, std::vector<VariableInfo>{},
              "nan_beyond");
        });
  }
  /// The double-integrator task on the nan_beyond plant (rest to rest over 1 m in 1 s).
  static std::string task(const std::string& limit, const std::string& transcription) {
    std::string t = dynopt::testing::doubleIntegratorTask("transcription: " + transcription +
                                                          "\nsolver: { type: ipopt, hessian: "
                                                          "limited_memory, max_iterations: 30, "
                                                          "progress: false }\n");
    const std::string from = "plant: { type: double_integrator }";
    t.replace(t.find(from), from.size(), "plant: { type: nan_beyond, limit: " + limit + " }");
    return t;
  }
  nlohmann::json summary(const fs::path& dir) {
    return nlohmann::json::parse(slurp(dir / "summary.json"));
  }
  /// Every value of states.csv is finite (and there is at least one row).
  static void expectFiniteStates(const fs::path& dir) {
    const std::string csv = slurp(dir / "states.csv");
    ASSERT_FALSE(csv.empty());
    EXPECT_EQ(csv.find("nan"), std::string::npos) << csv;
    EXPECT_EQ(csv.find("inf"), std::string::npos) << csv;
    int lines = 0;
    for (char c : csv) lines += c == '\n';
    EXPECT_GT(lines, 2);
  }
  std::string log;
  dynopt::testing::TempDir tmp;
};

TEST_F(Faults, PlantNanAtSomeIteratesStopsCleanlyWithTheLastFiniteIterate) {
  // the optimum needs v = 1.5 m/s > 1.2: the steps towards it hit NaN
  const fs::path dir = tmp.path / "out";
  const RunOutcome out = dynopt::testing::runTaskText(
      reg, task("1.2", "{ type: trapezoidal, intervals: 10 }"), dir, {},
      [&](const std::string& l) { log += l + "\n"; });
  EXPECT_EQ(out.exit_code, 3) << log;
  ASSERT_TRUE(fs::exists(dir / "summary.json")) << log;
  const auto s = summary(dir);
  EXPECT_EQ(s["converged"], false);
  EXPECT_GT(s["nonfinite_evaluations"].get<long>(), 0);
  ASSERT_TRUE(s.contains("stop_reason")) << s.dump(2);
  EXPECT_NE(s["stop_reason"].get<std::string>().find("NaN or Inf"), std::string::npos);
  EXPECT_TRUE(s["objective"].is_number()) << s.dump(2);  // a finite iterate was written
  expectFiniteStates(dir);
  // and it is a point where the plant is valid: v <= 1.2 everywhere
  const Table st = readTable(dir / "states.csv");
  const auto c = std::find(st.columns.begin(), st.columns.end(), "v") - st.columns.begin();
  ASSERT_LT(c, static_cast<long>(st.columns.size()));
  for (int r = 0; r < st.rows(); ++r) EXPECT_LE(st.data(r, c), 1.2) << "row " << r;
}

TEST_F(Faults, PlantNanAtTheGuessWritesTheStartPointFlagged) {
  // every point is invalid (v > -1 everywhere): nothing better than the start point exists
  const fs::path dir = tmp.path / "out";
  const RunOutcome out = dynopt::testing::runTaskText(
      reg, task("-1.0", "{ type: trapezoidal, intervals: 10 }"), dir, {},
      [&](const std::string& l) { log += l + "\n"; });
  EXPECT_EQ(out.exit_code, 3) << log;
  ASSERT_TRUE(fs::exists(dir / "summary.json")) << log;
  const auto s = summary(dir);
  EXPECT_EQ(s["converged"], false);
  EXPECT_EQ(s["iterate"], "start_point") << s.dump(2);
  // the defects are NaN there: written as null, never as a number
  EXPECT_TRUE(s["max_constraint_violation"].is_null()) << s.dump(2);
  EXPECT_NE(s["stop_reason"].get<std::string>().find("start point"), std::string::npos);
  expectFiniteStates(dir);
}

TEST_F(Faults, CvodesFailureInShootingSaysWhichIntervalAndWhen) {
  const fs::path dir = tmp.path / "out";
  const RunOutcome out = dynopt::testing::runTaskText(
      reg, task("1.2", "{ type: multiple_shooting, intervals: 4, control_nodes: 5 }"), dir, {},
      [&](const std::string& l) { log += l + "\n"; });
  EXPECT_EQ(out.exit_code, 3) << log;
  ASSERT_TRUE(fs::exists(dir / "summary.json")) << log;
  const auto s = summary(dir);
  EXPECT_EQ(s["converged"], false);
  const std::string why = s.value("stop_reason", std::string());
  EXPECT_NE(why.find("shooting interval "), std::string::npos) << why << "\n" << log;
  EXPECT_NE(why.find(" of 4 (t = "), std::string::npos) << why;
  EXPECT_TRUE(s["objective"].is_number()) << s.dump(2);
  expectFiniteStates(dir);
}

TEST_F(Faults, MemoryLimitStopsAfterTheIterationThatExceedsIt) {
  const fs::path dir = tmp.path / "out";
  // any process is above 1 MB: the limit trips at the first iteration
  const RunOutcome out = dynopt::testing::runTaskText(
      reg, dynopt::testing::kDoubleIntegratorTask, dir, {"solver.max_memory_mb=1"},
      [&](const std::string& l) { log += l + "\n"; });
  EXPECT_EQ(out.exit_code, 3);
  const auto s = summary(dir);
  EXPECT_EQ(s["status"], "memory_limit");
  EXPECT_LE(s["iterations"].get<int>(), 1);
  EXPECT_NE(s["stop_reason"].get<std::string>().find("exceeds solver.max_memory_mb = 1.0 MB"),
            std::string::npos)
      << s.dump(2);
  EXPECT_NE(log.find("stopped: peak resident memory"), std::string::npos) << log;
  // without a limit (and with a generous one) the same task converges and records its peak
  for (const std::string set : {"solver.max_memory_mb=0", "solver.max_memory_mb=100000"}) {
    const fs::path d2 = tmp.path / ("ok" + std::to_string(set.size()));
    const RunOutcome ok =
        dynopt::testing::runTaskText(reg, dynopt::testing::kDoubleIntegratorTask, d2, {set});
    EXPECT_EQ(ok.exit_code, 0) << set;
    const auto s2 = summary(d2);
    const double mb = s2["memory"]["peak_rss_mb"].get<double>();
    EXPECT_GT(mb, 1.0);
    EXPECT_LT(mb, 100000.0);
    EXPECT_FALSE(s2.contains("stop_reason"));
  }
}

}  // namespace
