// Sweep files: warm-start chains along the first axis, split at `chain_from`, and the strict
// reading of that key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <unistd.h>

#include "engine/core/error.hpp"
#include "engine/sweep/sweep.hpp"

namespace fs = std::filesystem;

namespace {

/// A sweep file in its own temporary folder, next to the (empty) task file t.yaml it names.
struct SweepFile {
  fs::path dir, path;
  explicit SweepFile(const std::string& text)
      : dir(fs::temp_directory_path() /
            ("sweep_chains_" + std::to_string(::getpid()) + "_" + std::to_string(counter++))),
        path(dir / "sweep.yaml") {
    fs::create_directories(dir);
    std::ofstream(dir / "t.yaml") << "name: t\n";
    std::ofstream(path) << text;
  }
  ~SweepFile() { fs::remove_all(dir); }
  static inline int counter = 0;
};

std::vector<std::vector<int>> chainIndices(const dynopt::SweepConfig& cfg) {
  std::vector<std::vector<int>> out;
  for (const auto& chain : dynopt::sweepChains(cfg)) {
    out.emplace_back();
    for (const auto& p : chain) out.back().push_back(p.index[0] * 10 + p.index[1]);
  }
  return out;
}

}  // namespace

TEST(SweepChains, OneChainPerCombinationOfTheOtherAxes) {
  SweepFile f("task: t.yaml\naxes:\n  - {key: a, values: [1, 2, 3]}\n  - {key: b, values: [7, 8]}\n");
  const auto cfg = dynopt::loadSweepConfig(f.path.string(), {});
  EXPECT_EQ(cfg.axes[0].chain_from, 0);
  const std::vector<std::vector<int>> expected = {{0, 10, 20}, {1, 11, 21}};
  EXPECT_EQ(chainIndices(cfg), expected);
}

TEST(SweepChains, ChainFromSplitsEachChainUpwardsAndDownwards) {
  SweepFile f("task: t.yaml\naxes:\n  - {key: a, values: [1, 2, 3, 4, 5], chain_from: 4}\n"
              "  - {key: b, values: [7, 8]}\n");
  const auto cfg = dynopt::loadSweepConfig(f.path.string(), {});
  EXPECT_EQ(cfg.axes[0].chain_from, 3);
  // upwards from value 4 (index 3), downwards from value 3 (index 2): four independent chains
  const std::vector<std::vector<int>> expected = {{30, 40}, {20, 10, 0}, {31, 41}, {21, 11, 1}};
  EXPECT_EQ(chainIndices(cfg), expected);
  // every grid point exactly once, each in its own folder
  std::set<std::string> dirs;
  for (const auto& chain : dynopt::sweepChains(cfg))
    for (const auto& p : chain) dirs.insert(p.dir);
  EXPECT_EQ(dirs.size(), 10u);
}

TEST(SweepChains, ChainFromTheFirstValueIsTheDefault) {
  SweepFile f("task: t.yaml\naxes:\n  - {key: a, values: [1, 2], chain_from: 1}\n");
  const auto cfg = dynopt::loadSweepConfig(f.path.string(), {});
  const std::vector<std::vector<int>> expected = {{0, 10}};
  std::vector<std::vector<int>> got;
  for (const auto& chain : dynopt::sweepChains(cfg)) {
    got.emplace_back();
    for (const auto& p : chain) got.back().push_back(p.index[0] * 10);
  }
  EXPECT_EQ(got, expected);
}

TEST(SweepChains, BadChainFromIsAnInputErrorWithItsLine) {
  SweepFile notvalue("task: t.yaml\naxes:\n  - {key: a, values: [1, 2], chain_from: 5}\n");
  try {
    dynopt::loadSweepConfig(notvalue.path.string(), {});
    FAIL() << "accepted chain_from outside the values";
  } catch (const dynopt::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(":3:"), std::string::npos) << m;
    EXPECT_NE(m.find("chain_from"), std::string::npos) << m;
    EXPECT_NE(m.find("not one of the axis values"), std::string::npos) << m;
  }
  SweepFile second("task: t.yaml\naxes:\n  - {key: a, values: [1, 2]}\n"
                   "  - {key: b, values: [1, 2], chain_from: 2}\n");
  try {
    dynopt::loadSweepConfig(second.path.string(), {});
    FAIL() << "accepted chain_from on the second axis";
  } catch (const dynopt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("first (chain) axis"), std::string::npos) << e.what();
  }
}

namespace {
/// The message of loading `text` as a sweep file ("" when it loads).
std::string loadError(const std::string& text) {
  SweepFile f(text);
  try {
    dynopt::loadSweepConfig(f.path.string(), {});
  } catch (const dynopt::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

// The sweep file goes through the task files' config reader: each bad key is named with its
// line and column, and includes work as in task files.
TEST(SweepFileReader, BadKeysAreNamedAtTheirLineAndColumn) {
  struct Case {
    std::string text, where, what;
  };
  const std::vector<Case> cases = {
      {"task: t.yaml\naxes: []\n", ":2:", "axes: expected a non-empty list"},
      {"task: nope.yaml\naxes: [{key: a, values: [1]}]\n", ":1:", "task: file not found"},
      {"task: t.yaml\naxes: [{key: a, values: [1, 0], transform: reciprocal}]\n", ":2:",
       "values[1] = '0'"},
      {"task: t.yaml\naxes: [{key: a, values: [1], transform: reciprokal}]\n", ":2:",
       "did you mean 'reciprocal'"},
      {"task: t.yaml\naxes: [{key: a, values: [1]}]\npost: {creates: x.json}\n", ":3:",
       "post.command: expected a non-empty list"},
      {"task: t.yaml\naxes: [{key: a, values: [1]}]\njobs: -1\n", ":3:", "jobs: must be >= 0"},
      {"task: t.yaml\naxes: [{key: a, values: [1], colour: red}]\n", ":2:",
       "axes[0].colour"},
      {"task: t.yaml\naxes: [{key: a, values: [1]}]\nset: {b: [1, 2]}\n", ":3:", "set.b"},
      {"axes: [{key: a, values: [1]}]\n", ":1:", "missing required key 'task'"},
  };
  for (const auto& c : cases) {
    const std::string m = loadError(c.text);
    EXPECT_NE(m.find(c.where), std::string::npos) << c.text << " -> " << m;
    EXPECT_NE(m.find(c.what), std::string::npos) << c.text << " -> " << m;
  }
}

TEST(SweepFileReader, IncludesDefaultsAndDerivedFields) {
  SweepFile f("include: axes.yaml\ntask: t.yaml\nset: {solver.tol: 1e-8}\n"
              "plots: [{y: objective}]\n");
  std::ofstream(f.dir / "axes.yaml")
      << "axes:\n  - {key: problem.time.final, values: [0.5, 0.25], transform: reciprocal,"
         " chain_from: 0.25}\n";
  const auto cfg = dynopt::loadSweepConfig(f.path.string(), {"solver.max_iterations=5"});
  ASSERT_EQ(cfg.axes.size(), 1u);
  EXPECT_TRUE(cfg.axes[0].reciprocal);
  EXPECT_EQ(cfg.axes[0].chain_from, 1);
  EXPECT_EQ(cfg.axes[0].label, "problem.time.final");  // default label: the key
  EXPECT_EQ(cfg.plots.at(0).label, "objective");
  EXPECT_EQ(cfg.output, "results/sweep");
  EXPECT_TRUE(fs::path(cfg.task.path).is_absolute());
  EXPECT_TRUE(fs::equivalent(cfg.task.path, f.dir / "t.yaml"));
  const auto sets = dynopt::pointOverrides(cfg, {1});
  const std::vector<std::string> expected = {"problem.time.final=4", "solver.tol=1e-8",
                                             "solver.max_iterations=5"};
  EXPECT_EQ(sets, expected);
}

TEST(SweepChains, GridsBeyondTheLimitAndUnreadableTaskNamesAreInputErrors) {
  // 100 x 100 points is the largest grid; 100 x 101 is refused at the axes key (line 2)
  auto values = [](int n) {
    std::string v = "[";
    for (int i = 0; i < n; ++i) v += std::to_string(i) + (i + 1 < n ? ", " : "]");
    return v;
  };
  SweepFile ok("task: t.yaml\naxes:\n  - {key: a, values: " + values(100) +
               "}\n  - {key: b, values: " + values(100) + "}\n");
  EXPECT_EQ(dynopt::sweepChains(dynopt::loadSweepConfig(ok.path.string(), {})).size(), 100u);
  SweepFile big("task: t.yaml\naxes:\n  - {key: a, values: " + values(100) +
                "}\n  - {key: b, values: " + values(101) + "}\n");
  try {
    dynopt::loadSweepConfig(big.path.string(), {});
    FAIL() << "accepted a grid of 10100 points";
  } catch (const dynopt::InputError& e) {
    // (marked at the axes key: the whole grid is too large, not one axis)
    EXPECT_NE(std::string(e.what()).find(":2:1: axes: the grid has more than 10000 points"),
              std::string::npos)
        << e.what();
  }
  // a task name longer than the system allows (ENAMETOOLONG) is bad input, not a throw of
  // std::filesystem_error (which was an internal error, exit 1; found by fuzz_sweep)
  SweepFile longname("task: " + std::string(300, 't') +
                     ".yaml\naxes:\n  - {key: a, values: [1]}\n");
  try {
    dynopt::loadSweepConfig(longname.path.string(), {});
    FAIL() << "accepted a task name of 305 characters";
  } catch (const dynopt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("task: cannot read"), std::string::npos) << e.what();
  }
}

TEST(SweepChains, CornersDoubleOnlyForAxesWithMoreThanOneValue) {
  // 40 one-value axes are one corner (looping over 2^40 corners hung dynopt check)
  std::string many = "task: t.yaml\naxes:\n";
  for (int i = 0; i < 40; ++i) many += "  - {key: k" + std::to_string(i) + ", values: [1]}\n";
  SweepFile one(many);
  const auto c1 = dynopt::sweepCorners(dynopt::loadSweepConfig(one.path.string(), {}));
  ASSERT_EQ(c1.size(), 1u);
  EXPECT_EQ(c1[0], std::vector<int>(40, 0));
  SweepFile three("task: t.yaml\naxes:\n  - {key: a, values: [1, 2]}\n  - {key: b, values: [1]}\n"
                  "  - {key: c, values: [1, 2, 3]}\n");
  const auto c3 = dynopt::sweepCorners(dynopt::loadSweepConfig(three.path.string(), {}));
  const std::set<std::vector<int>> got(c3.begin(), c3.end());
  EXPECT_EQ(c3.size(), 4u);
  EXPECT_EQ(got, (std::set<std::vector<int>>{{0, 0, 0}, {1, 0, 0}, {0, 0, 2}, {1, 0, 2}}));
}
