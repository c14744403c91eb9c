// Post-run steps (engine/study/post_steps.hpp): run after the folder is complete, in
// registration order, only when they apply; a failing step is reported and leaves the results
// and the following steps alone. writeFileAtomically replaces files whole.
#include "engine/study/post_steps.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/components/register_engine.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/study/study.hpp"
#include "tasks/examples/register_examples.hpp"
#include "tests/support/test_files.hpp"

using namespace dynopt;
namespace fs = std::filesystem;

namespace {

using dynopt::testing::kDoubleIntegratorTask;
using dynopt::testing::slurp;
using dynopt::testing::TempDir;

class PostSteps : public ::testing::Test {
 protected:
  void SetUp() override {
    registerEngine(reg);
    tasks::registerExamples(reg);
  }
  RunOutcome run(const fs::path& dir, const std::vector<std::string>& sets = {}) {
    return dynopt::testing::runTaskText(reg, kDoubleIntegratorTask, dir, sets,
                                        [this](const std::string& l) { log += l + "\n"; });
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
        writeFileAtomically(in.dir / "first.txt",
                            "objective " + std::to_string(in.solution.objective));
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
  const RunOutcome out = run(d.path / "r");
  EXPECT_EQ(out.exit_code, 0);
  EXPECT_TRUE(out.failed_post_steps.empty());
  EXPECT_EQ(order, (std::vector<std::string>{"first", "second"}));
  EXPECT_EQ(slurp(d.path / "r" / "first.txt").rfind("objective 12.", 0), 0u);
  // a step can be switched off through the task (here: output.report gates "second")
  order.clear();
  run(d.path / "r2", {"output.report=false"});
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
  const RunOutcome out = run(d.path / "r");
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
  EXPECT_EQ(slurp(f), "second, longer");
  int n = 0;
  for (const auto& e : fs::directory_iterator(d.path)) n += e.is_regular_file();
  EXPECT_EQ(n, 1);
  EXPECT_THROW(writeFileAtomically(d.path / "missing" / "b.txt", "x"), InputError);
  EXPECT_FALSE(fs::exists(d.path / "missing"));
}
