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
    EXPECT_NE(std::string(e.what()).find(":3:3: axes: the grid has more than 10000 points"),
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
