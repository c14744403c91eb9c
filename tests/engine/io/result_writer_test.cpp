// The result folder (engine/io/result_writer.hpp): written atomically, never overwritten
// without force.
#include "engine/io/result_writer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/core/error.hpp"
#include "tests/support/test_files.hpp"

using namespace dynopt;
using dynopt::testing::TempDir;
namespace fs = std::filesystem;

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
