/// \file shipped_derivatives_test.cpp
/// `--check-derivatives` on every shipped task: each task file under configs/ (a YAML file with a
/// top-level `plant:` or `include:` key that is neither a model file nor a sweep file; the
/// include-only fragments have neither) is built at its own initial guess and its NLP
/// derivatives (objective gradient, constraint Jacobian, Lagrangian Hessian when exact) must
/// agree with the finite-difference oracle to 1e-6 (engine/function/derivative_check.hpp:
/// central differences, then the Richardson step sweep on failing columns), with no undeclared
/// non-zero.
///
/// Sampling, to stay within a CI budget: a task with more NLP variables n than its column
/// budget B checks every s-th column, s the smallest prime >= n / B (a prime so that the sample
/// does not lock onto the per-node variable layout: every state, control and node kind is
/// visited); B = 300 for collocation (an evaluation is ~0.1 ms: the full jaw cycle, 882
/// columns, takes ~2 s) and 12 for the shooting transcriptions (every evaluation integrates all
/// intervals with sensitivities, ~50 ms for the jaw cycle: checking all ~1000 columns takes
/// minutes). Within a checked column every entry is compared; no entry is excluded.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "app/register_all.hpp"
#include "engine/config/registry.hpp"
#include "engine/config/task_config.hpp"
#include "engine/study/study.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"

namespace dynopt {
namespace {

namespace fs = std::filesystem;

constexpr int kColumnBudget = 300;
constexpr int kShootingColumnBudget = 12;

bool hasTopLevelKey(const fs::path& f, const std::string& key) {
  std::ifstream in(f);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key + ":", 0) == 0) return true;
  return false;
}

/// The shipped task files, relative to configs/ (sorted, for stable test names).
std::vector<std::string> shippedTasks() {
  const fs::path root = fs::path(DYNOPT_SOURCE_DIR) / "configs";
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file() || e.path().extension() != ".yaml") continue;
    const fs::path& f = e.path();
    if (tasks::isModelFile(f.string())) continue;
    if (hasTopLevelKey(f, "task") || hasTopLevelKey(f, "axes")) continue;  // sweep file
    if (!hasTopLevelKey(f, "plant") && !hasTopLevelKey(f, "include")) continue;  // fragment
    out.push_back(fs::relative(f, root).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

int smallestPrimeAtLeast(int k) {
  for (int p = std::max(2, k);; ++p) {
    bool prime = true;
    for (int d = 2; d * d <= p && prime; ++d) prime = p % d != 0;
    if (prime) return p;
  }
}

/// The shooting transcriptions' derivatives are CVODES's forward sensitivities, accurate to
/// the integration tolerance, and their finite differences are differences of an adaptive
/// integration (noise ~ rtol / h): at the shipped jaw settings (rtol 1e-5, sensitivities out of
/// the error test) the check of 24 columns took 224 s and found errors up to 0.13 on both
/// sides of the comparison (the FD estimates scatter with the step: differences of an adaptive
/// step sequence), so 1e-6 cannot be asked of it. With the integration tightened (below) the
/// check tests the sensitivity right-hand side, the chain rule and the Jacobian assembly against
/// the exact flow map, but each NLP evaluation of the 16-interval jaw cycle then takes seconds
/// and 12 columns did not finish in 20 minutes: the shipped shooting tasks are skipped unless
/// DYNOPT_SLOW_CHECKS is set. The shooting Jacobian itself is checked to 1e-6 at tight
/// tolerances on small plants by tests/engine/transcription/shooting_test.cpp.
const std::vector<std::string> kTightIntegration = {
    "transcription.rtol=1e-12", "transcription.atol=1e-12",
    "transcription.sensitivity_error_control=true"};

/// Tasks where some entries cannot be resolved by finite differences to 1e-6, and why; for
/// them the check requires no *wrong* entry (an analytic value off by more than the FD
/// uncertainty) and reports the unresolved count.
const std::map<std::string, std::string> kUnresolvable = {
    {"jump/squat_jump.yaml",
     "the 3-D squat's stiff foot contacts (Hunt-Crossley, k = 4.7e6 N/m^1.5) make the "
     "inverse-dynamics residual's second derivatives so large that the Richardson sweep's "
     "uncertainty (~1e-4) exceeds 1e-6 for a few entries; the errors found (<= 6e-6) lie within "
     "that uncertainty"}};

bool isShooting(const fs::path& file, const RegistrySet& reg) {
  return loadTask(file, {}, reg).config.transcription.type.find("shooting") != std::string::npos;
}

class ShippedTask : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedTask, DerivativesAgreeWithFiniteDifferencesAtTheGuess) {
  const fs::path file = fs::path(DYNOPT_SOURCE_DIR) / "configs" / GetParam();
  RegistrySet reg;
  app::registerAll(reg);
  std::vector<std::string> sets;
  if (isShooting(file, reg)) {
    if (!std::getenv("DYNOPT_SLOW_CHECKS"))
      GTEST_SKIP() << GetParam() << ": shooting task, checked only with DYNOPT_SLOW_CHECKS=1 "
                   << "(see kTightIntegration)";
    sets = kTightIntegration;
  }
  const LoadedTask task = loadTask(file, sets, reg);
  std::string log;
  Study study(task, reg, [&](const std::string& l) { log += l + "\n"; });
  const int n = study.size().variables;
  const bool shooting = task.config.transcription.type.find("shooting") != std::string::npos;
  const int budget = shooting ? kShootingColumnBudget : kColumnBudget;
  DerivativeCheckOptions opt;
  if (n > budget) opt.column_stride = smallestPrimeAtLeast((n + budget - 1) / budget);
  const DerivativeReport r = study.checkDerivatives(opt);
  EXPECT_GT(r.checked, 0);
  EXPECT_EQ(r.missing, 0);
  if (const auto it = kUnresolvable.find(GetParam()); it != kUnresolvable.end()) {
    // no entry may be wrong; entries the differences cannot resolve are allowed, for the
    // stated reason
    EXPECT_EQ(r.wrong, 0) << GetParam() << ": " << r.verdict(1e-6) << "\n" << log;
    std::cout << GetParam() << ": " << r.unresolved << " entries unresolved (" << it->second
              << ")\n";
  } else {
    EXPECT_TRUE(r.ok(1e-6)) << GetParam() << ": " << r.verdict(1e-6) << "\n" << log;
    EXPECT_LE(r.max_error, 1e-6) << r.worst;
  }
  std::cout << GetParam() << ": " << log;
}

std::string testName(const ::testing::TestParamInfo<std::string>& i) {
  std::string s = i.param;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Configs, ShippedTask, ::testing::ValuesIn(shippedTasks()), testName);

TEST(ShippedTasks, AreFound) {
  const auto t = shippedTasks();
  EXPECT_NE(std::find(t.begin(), t.end(), "speech/jaw_cycle.yaml"), t.end());
  EXPECT_NE(std::find(t.begin(), t.end(), "examples/goddard.yaml"), t.end());
  EXPECT_NE(std::find(t.begin(), t.end(), "speech/jaw_cycle_shooting.yaml"), t.end());
  EXPECT_EQ(std::find(t.begin(), t.end(), "fragments/ipopt_exact.yaml"), t.end());
  EXPECT_EQ(std::find(t.begin(), t.end(), "speech/rate_sweep.yaml"), t.end());
}

}  // namespace
}  // namespace dynopt

namespace dynopt {
namespace {

// Every shipped task reads back from its config.resolved.yaml (the writer emits every key with
// its default; the post steps and `dynopt run config.resolved.yaml` read it again).
TEST(ShippedTaskFiles, ResolvedConfigReadsBackEqual) {
  RegistrySet reg;
  app::registerAll(reg);
  const auto tasks = shippedTasks();
  ASSERT_GE(tasks.size(), 5u);
  for (const auto& t : tasks) {
    const fs::path f = fs::path(DYNOPT_SOURCE_DIR) / "configs" / t;
    const LoadedTask a = loadTask(f, {}, reg);
    const std::string ya = resolvedYaml(a.config);
    try {
      const LoadedTask b = readTask(parseYaml(ya, (f.parent_path() / "r.yaml").string()), reg,
                                    (f.parent_path() / "r.yaml").string());
      EXPECT_EQ(ya, resolvedYaml(b.config)) << t;
    } catch (const InputError& e) {
      ADD_FAILURE() << t << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace dynopt
