// `problem.tied_controls` through the dynopt binary, on the jaw-cycle task (17 excitations): a
// bad tie stops with FILE:LINE:COL at its key, exit 2, and nothing written; a good one shows in
// `dynopt check` and the results still list every control.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::string kJaw = std::string(DYNOPT_SOURCE_DIR) + "/configs/speech/jaw_cycle.yaml";

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A task file in a fresh folder: line 1 includes the jaw cycle, line 3 is `problem:`, then
/// `problem` (its keys, from line 4).
struct TieTask {
  fs::path dir;
  explicit TieTask(const std::string& problem) {
    std::string t = (fs::temp_directory_path() / "dynopt_ties_XXXXXX").string();
    dir = mkdtemp(t.data());
    std::ofstream(dir / "task.yaml") << "include: " << kJaw << "\nname: ties\nproblem:\n"
                                     << problem;
  }
  ~TieTask() {
    std::error_code ec;
    if (!::testing::Test::HasFailure()) fs::remove_all(dir, ec);
  }
  /// exit code of `dynopt ARGS` run in the folder; stdout and stderr in out / err
  int dynopt(const std::string& args) {
    const std::string cmd = "cd '" + dir.string() + "' && '" + DYNOPT_BINARY + "' " + args +
                            " >stdout.txt 2>stderr.txt";
    const int st = std::system(cmd.c_str());
    out = readAll(dir / "stdout.txt");
    err = readAll(dir / "stderr.txt");
    fs::remove(dir / "stdout.txt");
    fs::remove(dir / "stderr.txt");
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }
  std::string out, err;
};

struct BadTie {
  const char* name;
  std::string ties;   // the list items (from line 5)
  std::string where;  // the message starts with this (regex)
  std::string what;   // and contains this
};

std::vector<BadTie> badTies() {
  const std::string l = "    - ";
  // each entry is one tied_controls list (the task adds e/geniohyoid in [0.1, 1] after it)
  return {
      {"glob_matches_nothing", l + "{ from: \"e/nothing_*\", to: \"e/digastric_*\" }\n",
       "task\\.yaml:5:9: problem\\.tied_controls\\[0\\]\\.from: ", "no control matches"},
      {"to_without_partner", l + "{ from: \"e/mylohyoid_*\", to: \"e/temporalis_*\" }\n",
       "task\\.yaml:5:32: problem\\.tied_controls\\[0\\]\\.to: ",
       "'e/temporalis_middle' has no partner"},
      {"from_without_partner", l + "{ from: \"e/temporalis_*\", to: \"e/mylohyoid_*\" }\n",
       "task\\.yaml:5:9: problem\\.tied_controls\\[0\\]\\.from: ",
       "'e/temporalis_middle' has no partner"},
      {"tied_to_itself", l + "{ from: e/geniohyoid, to: e/geniohyoid }\n",
       "task\\.yaml:5:7: problem\\.tied_controls\\[0\\]: ", "to itself"},
      {"tied_twice",
       l + "{ from: e/geniohyoid, to: e/stylohyoid }\n" + l +
           "{ from: e/thyrohyoid, to: e/stylohyoid }\n",
       "task\\.yaml:6:29: problem\\.tied_controls\\[1\\]\\.to: ", "tied twice"},
      {"chain",
       l + "{ from: e/geniohyoid, to: e/stylohyoid }\n" + l +
           "{ from: e/stylohyoid, to: e/omohyoid }\n",
       "task\\.yaml:6:9: problem\\.tied_controls\\[1\\]\\.from: ", "is itself tied"},
      {"bad_sign", l + "{ from: e/geniohyoid, to: e/stylohyoid, sign: 2 }\n",
       "task\\.yaml:5:47: problem\\.tied_controls\\[0\\]\\.sign: ", "must be 1 or -1"},
      {"bounds_apart_through_the_sign",
       l + "{ from: e/geniohyoid, to: e/stylohyoid, sign: -1 }\n",
       "task\\.yaml:5:7: problem\\.tied_controls\\[0\\]: ", "through the sign -1"},
  };
}

void PrintTo(const BadTie& c, std::ostream* os) { *os << c.name; }

}  // namespace

class BadTies : public ::testing::TestWithParam<BadTie> {};

TEST_P(BadTies, ExitTwoAtTheKeyAndWriteNothing) {
  const BadTie& c = GetParam();
  // the bounds come after the ties in the file: they are applied first all the same
  TieTask task("  tied_controls:\n" + c.ties + "  bounds: { e/geniohyoid: [0.1, 1] }\n");
  for (const char* cmd : {"run task.yaml -o results", "check task.yaml"}) {
    EXPECT_EQ(task.dynopt(cmd), 2) << cmd << ": " << task.err;
    EXPECT_TRUE(std::regex_search(task.err, std::regex("^" + c.where))) << task.err;
    EXPECT_NE(task.err.find(c.what), std::string::npos) << task.err;
    EXPECT_EQ(std::count(task.err.begin(), task.err.end(), '\n'), 1) << task.err;
  }
  // nothing written: the folder holds the task file alone
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(task.dir)) files.push_back(e.path().filename());
  EXPECT_EQ(files, std::vector<std::string>{"task.yaml"});
}

INSTANTIATE_TEST_SUITE_P(Cli, BadTies, ::testing::ValuesIn(badTies()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(CliTiedControls, CheckCountsThemAndResultsListEveryControl) {
  // the two mylohyoid excitations drive the two digastric ones: 15 free, 2 tied
  TieTask task("  tied_controls:\n    - { from: \"e/mylohyoid_*\", to: \"e/digastric_*\" }\n");
  ASSERT_EQ(task.dynopt("check task.yaml"), 0) << task.err;
  EXPECT_NE(task.out.find("controls 15 free x 21, 2 tied"), std::string::npos) << task.out;
  EXPECT_NE(task.out.find("840 variables"), std::string::npos) << task.out;  // 882 untied
  // a few iterations are enough to see the unpacked controls (exit 3: not converged)
  ASSERT_EQ(task.dynopt("run task.yaml -o results --set solver.max_iterations=3 --set "
                        "solver.progress=false"),
            3)
      << task.err;
  std::istringstream csv(readAll(task.dir / "results" / "controls.csv"));
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> head;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) head.push_back(line);
  ASSERT_EQ(head.size(), 18u);  // time + 17 excitations
  const auto col = [&](const std::string& n) {
    return std::find(head.begin(), head.end(), n) - head.begin();
  };
  const long a = col("e/mylohyoid_anterior"), b = col("e/digastric_anterior");
  ASSERT_LT(b, 18);
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    for (std::stringstream ss(line); std::getline(ss, line, ',');) f.push_back(line);
    ASSERT_EQ(f.size(), 18u);
    EXPECT_EQ(f[a], f[b]) << "row " << rows;
    ++rows;
  }
  EXPECT_EQ(rows, 21);
  const std::string resolved = readAll(task.dir / "results" / "config.resolved.yaml");
  EXPECT_NE(resolved.find("tied_controls"), std::string::npos);
}
