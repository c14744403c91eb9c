// CSV and OpenSim .sto tables (engine/io/table_io.hpp): round trips at full precision and
// malformed files located at their line and column.
#include "engine/io/table_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "engine/core/error.hpp"
#include "tests/support/test_files.hpp"

using namespace dynopt;
using dynopt::testing::TempDir;
namespace fs = std::filesystem;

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
