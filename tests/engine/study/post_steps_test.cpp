// Post-run steps (engine/study/post_steps.hpp): run after the folder is complete, in
// registration order, only when they apply; a failing step is reported and leaves the results
// and the following steps alone. writeFileAtomically replaces files whole.
#include "engine/study/post_steps.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/components/register_engine.hpp"
#include "engine/config/config_loader.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/study/study.hpp"
#include "tasks/examples/register_examples.hpp"

using namespace dynopt;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "dynopt_post_XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const char* kDi = R"(name: di
plant: { type: double_integrator }
problem:
  time: { initial: 0.0, final: 1.0 }
  initial: { x: 0.0, v: 0.0 }
  final: { x: 1.0, v: 0.0 }
  costs:
    - { type: control_effort, weight: 1.0 }
transcription: { type: trapezoidal, intervals: 10 }
solver: { type: ipopt, hessian: exact, tolerance: 1.0e-8 }
)";

class PostSteps : public ::testing::Test {
 protected:
  void SetUp() override {
    registerEngine(reg);
    tasks::registerExamples(reg);
  }
  LoadedTask task(const fs::path& dir, const std::vector<std::string>& sets = {}) {
    ConfigNode root = parseYaml(kDi, "t.yaml");
    applyOverride(root, "output.dir=" + dir.string(), 1);
    for (size_t i = 0; i < sets.size(); ++i) applyOverride(root, sets[i], static_cast<int>(i) + 2);
    return readTask(root, reg, "t.yaml");
  }
  RunOutcome run(const LoadedTask& t) {
    RunOptions ro;
    ro.log = [this](const std::string& l) { log += l + "\n"; };
    return runTask(t, reg, ro);
  }
  RegistrySet reg;
  std::string log;
};

}  // namespace

TEST_F(PostSteps, RunAfterTheFolderIsCompleteInOrderWhenTheyApply) {
  TempDir d;
  std::vector<std::string> order;
  addPostStep(
      reg, "first", "writes first.txt", [](const TaskConfig&) { return true; },
      [&](const PostStepInput& in) {
        // the folder is complete when a step runs
        EXPECT_TRUE(fs::exists(in.dir / "summary.json"));
        EXPECT_TRUE(fs::exists(in.dir / "states.csv"));
        EXPECT_TRUE(in.solution.converged);
        EXPECT_EQ(in.task.config.name, "di");
        writeFileAtomically(in.dir / "first.txt", "objective " + std::to_string(in.solution.objective));
        order.push_back("first");
      });
  addPostStep(
      reg, "never", "does not apply", [](const TaskConfig& t) { return t.plant.type == "x"; },
      [&](const PostStepInput&) { order.push_back("never"); });
  addPostStep(
      reg, "second", "reads first.txt", [](const TaskConfig& t) { return t.output.report; },
      [&](const PostStepInput& in) {
        EXPECT_TRUE(fs::exists(in.dir / "first.txt"));  // earlier steps' files are there
        order.push_back("second");
      });
  const RunOutcome out = run(task(d.path / "r"));
  EXPECT_EQ(out.exit_code, 0);
  EXPECT_TRUE(out.failed_post_steps.empty());
  EXPECT_EQ(order, (std::vector<std::string>{"first", "second"}));
  EXPECT_EQ(readAll(d.path / "r" / "first.txt").rfind("objective 12.", 0), 0u);
  // a step can be switched off through the task (here: output.report gates "second")
  order.clear();
  run(task(d.path / "r2", {"output.report=false"}));
  EXPECT_EQ(order, (std::vector<std::string>{"first"}));
  // listed with the other registries (dynopt describe post_step)
  const auto steps = postSteps(reg);
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0].name, "first");
  ASSERT_NE(reg.findKind("post_step"), nullptr);
  EXPECT_EQ(reg.findKind("post_step")->summary("second"), "reads first.txt");
  EXPECT_THROW(addPostStep(reg, "first", "again", nullptr, nullptr), InternalError);
}

TEST_F(PostSteps, AFailingStepIsReportedAndLeavesTheResults) {
  TempDir d;
  bool later = false;
  addPostStep(
      reg, "broken", "throws", [](const TaskConfig&) { return true; },
      [](const PostStepInput& in) {
        writeFileAtomically(in.dir / "partial.txt", "x");
        throw InputError("something is wrong");
      });
  addPostStep(
      reg, "broken_applies", "throws in applies",
      [](const TaskConfig&) -> bool { throw std::runtime_error("cannot tell"); },
      [](const PostStepInput&) {});
  addPostStep(
      reg, "later", "still runs", [](const TaskConfig&) { return true; },
      [&](const PostStepInput&) { later = true; });
  const RunOutcome out = run(task(d.path / "r"));
  EXPECT_EQ(out.exit_code, 0);  // the solver's code: the run itself succeeded
  EXPECT_EQ(out.failed_post_steps, (std::vector<std::string>{"broken", "broken_applies"}));
  EXPECT_TRUE(later);
  EXPECT_NE(log.find("post step 'broken' failed: something is wrong"), std::string::npos) << log;
  EXPECT_NE(log.find("post step 'broken_applies' failed: cannot tell"), std::string::npos) << log;
  for (const char* f : {"summary.json", "states.csv", "controls.csv", "config.resolved.yaml"})
    EXPECT_TRUE(fs::exists(d.path / "r" / f)) << f;
}

TEST(AtomicFile, ReplacesWholeAndLeavesNoTemporaryFiles) {
  TempDir d;
  const fs::path f = d.path / "a.txt";
  writeFileAtomically(f, "first");
  writeFileAtomically(f, "second, longer");
  EXPECT_EQ(readAll(f), "second, longer");
  int n = 0;
  for (const auto& e : fs::directory_iterator(d.path)) n += e.is_regular_file();
  EXPECT_EQ(n, 1);
  EXPECT_THROW(writeFileAtomically(d.path / "missing" / "b.txt", "x"), InputError);
  EXPECT_FALSE(fs::exists(d.path / "missing"));
}
