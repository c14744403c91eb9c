// dynopt jump guess (tasks/jump/jump_guess.hpp): the forward-simulated first guess of a jump
// task, on the planar task shipped in configs/jump.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "engine/components/register_engine.hpp"
#include "engine/config/registry.hpp"
#include "engine/core/names.hpp"
#include "tasks/jump/jump_guess.hpp"
#include "tasks/musculoskeletal/register_musculoskeletal.hpp"
#include "tests/support/cli.hpp"
#include "tests/support/test_files.hpp"

using namespace dynopt;
namespace fs = std::filesystem;

namespace {

const fs::path kPlanarJump =
    fs::path(DYNOPT_SOURCE_DIR) / "configs" / "jump" / "squat_jump_planar.yaml";

struct Rollout {
  RegistrySet reg;
  LoadedTask task;
  tasks::JumpGuess guess;
  Rollout() {
    registerEngine(reg);
    tasks::registerMusculoskeletal(reg);
    task = loadTask(kPlanarJump, {}, reg);
    guess = tasks::makeJumpGuess(task, {}, [](const std::string&) {});
  }
  int column(const std::string& name) const {
    const auto& c = guess.table.columns;
    const auto it = std::find(c.begin(), c.end(), name);
    return it == c.end() ? -1 : static_cast<int>(it - c.begin());
  }
};

const Rollout& rollout() {
  static const Rollout r;
  return r;
}

}  // namespace

TEST(JumpGuess, PushesWithTheExtensorsUntilLiftOff) {
  const Rollout& r = rollout();
  ASSERT_TRUE(r.guess.lifted_off);
  // the extensor rule picks the hip, knee and ankle extensors, not their antagonists
  const auto& e = r.guess.extensors;
  for (const char* m : {"glut_max_r", "vasti_r", "soleus_r", "gastroc_r", "hamstrings_r"})
    EXPECT_NE(std::find(e.begin(), e.end(), m), e.end()) << m;
  for (const char* m : {"tib_ant_r", "iliopsoas_r", "bifemsh_r"})
    EXPECT_EQ(std::find(e.begin(), e.end(), m), e.end()) << m;
  EXPECT_GT(r.guess.liftoff_time, 0.1);
  EXPECT_LT(r.guess.liftoff_time, 1.0);
  EXPECT_GT(r.guess.com_velocity_liftoff, 0.5);  // it leaves the ground upwards
  // the first row is the task's start state
  const Table& t = r.guess.table;
  for (const auto& [pattern, iv] : r.task.config.problem.initial.items) {
    if (pattern.find('*') != std::string::npos) continue;
    const int c = r.column(pattern);
    ASSERT_GE(c, 0) << pattern;
    EXPECT_DOUBLE_EQ(t.data(0, c), iv.lower) << pattern;
  }
  EXPECT_DOUBLE_EQ(t.data(t.rows() - 1, 0), r.guess.liftoff_time);
}

TEST(JumpGuess, AccelerationColumnsAreTheDerivativeOfTheSpeeds) {
  // qdd/<coordinate> (for implicit tasks) must match the rollout's own speeds: central
  // differences of v/<coordinate> over the 5 ms rows agree to O(h^2) while the motion is
  // smooth, i.e. before the knees reach their passive limit springs (~0.1 s; the contact and
  // the limits then ring at a period near the row spacing)
  const Rollout& r = rollout();
  const Table& t = r.guess.table;
  for (const char* q : {"hip_flexion_r", "knee_angle_r", "ankle_angle_r", "pelvis_ty"}) {
    const int v = r.column(std::string("v/") + q), a = r.column(std::string("qdd/") + q);
    ASSERT_GE(v, 0);
    ASSERT_GE(a, 0);
    double worst = 0.0, scale = 0.0;
    for (int k = 4; t.data(k + 1, 0) <= 0.09; ++k) {  // from 20 ms: the feet's springs settle
      const double fd = (t.data(k + 1, v) - t.data(k - 1, v)) / (t.data(k + 1, 0) - t.data(k - 1, 0));
      worst = std::max(worst, std::abs(fd - t.data(k, a)));
      scale = std::max(scale, std::abs(t.data(k, a)));
    }
    EXPECT_LT(worst, 0.03 * scale + 0.5) << q;
  }
}

TEST(JumpGuessCli, WritesTheStoAndRefusesBadInput) {
  dynopt::testing::TempDir dir("jump_guess");
  const std::string task = "'" + kPlanarJump.string() + "'";
  auto r = dynopt::testing::runDynopt(dir.path, "jump guess " + task + " -o g.sto");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(dynopt::testing::slurp(dir.path / "g.sto").find("qdd/knee_angle_r"), std::string::npos);
  // an existing file is kept without --force
  const std::string before = dynopt::testing::slurp(dir.path / "g.sto");
  r = dynopt::testing::runDynopt(dir.path, "jump guess " + task + " -o g.sto --ramp 0.2");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(dynopt::testing::slurp(dir.path / "g.sto"), before);
  // a bad task key: file:line:col, exit 2, nothing written
  dir.write("bad.yaml", "include: " + kPlanarJump.string() + "\nplant: {min_excitation: 2}\n");
  r = dynopt::testing::runDynopt(dir.path, "jump guess bad.yaml -o bad.sto");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.yaml:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path / "bad.sto"));
  // no lift-off within the allowed time: exit 3, nothing written
  r = dynopt::testing::runDynopt(dir.path, "jump guess " + task + " -o short.sto --max-duration 0.15");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_FALSE(fs::exists(dir.path / "short.sto"));
}
