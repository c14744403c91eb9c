// The read root (engine/io/read_root.hpp): while a ScopedReadRoot lives, the task, fragment,
// table and NLP-point readers refuse files outside it (as bad input, at the include's mark);
// without one (dynopt itself) they read them as before.
#include "engine/io/read_root.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "engine/config/config_loader.hpp"
#include "engine/core/error.hpp"
#include "engine/io/nlp_point_io.hpp"
#include "engine/io/table_io.hpp"
#include "tests/support/test_files.hpp"

using namespace dynopt;
using dynopt::testing::TempDir;
namespace fs = std::filesystem;

TEST(ReadRoot, ConfinesToTheFolderSegmentBySegment) {
  TempDir d;
  EXPECT_FALSE(readRoot().has_value());
  EXPECT_TRUE(readAllowed("/etc/passwd"));
  {
    const ScopedReadRoot r(d.path / "in");
    ASSERT_TRUE(readRoot().has_value());
    EXPECT_TRUE(readAllowed(d.path / "in" / "task.yaml"));        // need not exist
    EXPECT_TRUE(readAllowed(d.path / "in" / "a" / ".." / "b.yaml"));
    EXPECT_FALSE(readAllowed(d.path / "in" / ".." / "x.yaml"));   // `..` resolved
    EXPECT_FALSE(readAllowed(d.path / "in2" / "x.yaml"));         // a shared prefix is not inside
    EXPECT_FALSE(readAllowed(d.path));
    EXPECT_FALSE(readAllowed("/etc/passwd"));
    {
      const ScopedReadRoot inner("/");
      EXPECT_TRUE(readAllowed("/etc/passwd"));
    }
    EXPECT_FALSE(readAllowed("/etc/passwd"));  // the outer root is back
  }
  EXPECT_FALSE(readRoot().has_value());
  EXPECT_TRUE(readAllowed(d.path / "in2" / "x.yaml"));
}

TEST(ReadRoot, ASymbolicLinkInsideThatPointsOutsideIsOutside) {
  TempDir d;
  const fs::path out = d.write("secret.yaml", "name: secret\n");
  fs::create_directories(d.path / "in");
  fs::create_symlink(out, d.path / "in" / "link.yaml");
  const ScopedReadRoot r(d.path / "in");
  EXPECT_FALSE(readAllowed(d.path / "in" / "link.yaml"));
}

TEST(ReadRoot, IncludesOutsideAreRefusedAtTheirMarkOnlyWhileARootIsSet) {
  TempDir d;
  d.write("frag.yaml", "name: from_outside\n");
  const fs::path task = d.write("in/task.yaml", "x: 1\ninclude: ../frag.yaml\n");
  // dynopt itself: the fragment is read
  EXPECT_EQ(loadConfigFile(task).find("name")->scalar(), "from_outside");
  {
    const ScopedReadRoot r(d.path / "in");
    try {
      loadConfigFile(task);
      FAIL() << "the include outside the root was read";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("task.yaml:2:10"), std::string::npos) << m;
      EXPECT_NE(m.find("include"), std::string::npos) << m;
      EXPECT_NE(m.find("lies outside the folder reads are confined to"), std::string::npos) << m;
    }
    // a task file outside the root is refused as well (a sweep's `task:`)
    EXPECT_THROW(loadConfigFile(d.path / "frag.yaml"), InputError);
    // and one inside is read
    d.write("in/ok.yaml", "name: inside\n");
    EXPECT_EQ(loadConfigFile(d.path / "in" / "ok.yaml").find("name")->scalar(), "inside");
  }
  EXPECT_EQ(loadConfigFile(task).find("name")->scalar(), "from_outside");
}

TEST(ReadRoot, TablesAndNlpPointsOutsideAreRefused) {
  TempDir d;
  const fs::path csv = d.write("g.csv", "time,x\n0,1\n1,2\n");
  const fs::path pt = d.write("p.csv", "kind,value,z_lower,z_upper,name\n");
  EXPECT_EQ(readTable(csv).data.rows(), 2);
  {
    const ScopedReadRoot r(d.path / "in");
    EXPECT_THROW(readTable(csv), InputError);
    try {
      readNlpPoint(pt);
      FAIL() << "the NLP point outside the root was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("outside the folder"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(readTable(csv).data.rows(), 2);
}
