// Faults of the machine around `dynopt run` and `dynopt sweep` lose nothing: an output location
// that cannot be written (message, exit 2, before any solving), a file-size limit hit in the
// middle of writing the results (exit 2, the earlier results folder untouched, no temporary
// left), two runs into the same -o at once (one wins, the other fails at once and writes
// nothing), a run killed with SIGKILL while holding its folder (the next run is not blocked and
// removes the leftovers), and a sweep killed with SIGKILL 20 times at random moments, then
// resumed (same table as an uninterrupted sweep; no finished point solved twice).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/cli.hpp"
#include "tests/support/test_files.hpp"

namespace fs = std::filesystem;
using dynopt::testing::runDynopt;
using dynopt::testing::slurp;
using dynopt::testing::TempDir;

namespace {

/// The double integrator with 300 trapezoidal intervals: states.csv is ~20 kB.
const std::string kTask = dynopt::testing::doubleIntegratorTask(
    "transcription: { type: trapezoidal, intervals: 300 }\n"
    "solver: { type: ipopt, hessian: exact, progress: false }\n"
    "output: { report: false }\n");

/// Every file below `dir` (relative path -> content).
std::map<std::string, std::string> files(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) m[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return m;
}

/// Names in `dir` that start with a dot (temporaries, locks).
std::vector<std::string> hidden(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string()[0] == '.') v.push_back(e.path().filename().string());
  return v;
}

/// Starts `dynopt ARGS...` in `cwd` in its own process group (stdout, stderr to files there).
pid_t start(const fs::path& cwd, const std::vector<std::string>& args, const std::string& tag) {
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    if (chdir(cwd.c_str()) != 0) _exit(126);
    const int out = ::open((tag + ".out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open((tag + ".err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, 1);
    dup2(err, 2);
    std::vector<std::string> a = {DYNOPT_BINARY};
    a.insert(a.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : a) argv.push_back(s.data());
    argv.push_back(nullptr);
    execv(DYNOPT_BINARY, argv.data());
    _exit(127);
  }
  setpgid(pid, pid);
  return pid;
}

int waitExit(pid_t pid) {
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

TEST(Faults, UnwritableOutputFailsBeforeSolvingAndWritesNothing) {
  TempDir box;
  box.write("task.yaml", kTask);
  box.write("blocker", "a file where a folder should be\n");
  const auto before = files(box.path);
  // a parent that is a file: no user (not even root) can create the folder
  const auto r = runDynopt(box.path, "run task.yaml -o blocker/out");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("output.dir"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("blocker"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("solving"), std::string::npos) << "failed only after solving:\n" << r.err;
  auto after = files(box.path);
  after.erase("_stdout.txt");
  after.erase("_stderr.txt");
  EXPECT_EQ(after, before);
  // a folder without write permission (root ignores permissions: only for other users)
  if (::geteuid() != 0) {
    fs::create_directory(box.path / "ro");
    ::chmod((box.path / "ro").c_str(), 0555);
    const auto r2 = runDynopt(box.path, "run task.yaml -o ro/out");
    ::chmod((box.path / "ro").c_str(), 0755);
    EXPECT_EQ(r2.code, 2) << r2.err;
    EXPECT_NE(r2.err.find("Permission denied"), std::string::npos) << r2.err;
    EXPECT_TRUE(fs::is_empty(box.path / "ro"));
  }
}

TEST(Faults, FileSizeLimitMidWriteKeepsTheEarlierResults) {
  TempDir box;
  box.write("task.yaml", kTask);
  auto r = runDynopt(box.path, "run task.yaml -o out");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto earlier = files(box.path / "out");
  ASSERT_GT(earlier.at("states.csv").size(), 8u * 1024) << "the write must exceed the limit";
  // 8 kB per file (ulimit -f counts 1024-byte blocks): summary.json fits, states.csv does not,
  // so the limit strikes in the middle of writing the new folder
  const std::string cmd = "cd '" + box.path.string() + "' && ulimit -f 8 && '" +
                          std::string(DYNOPT_BINARY) +
                          "' run task.yaml -o out --force --set problem.final.x=2.0 "
                          ">_stdout.txt 2>_stderr.txt";
  const int st = std::system(cmd.c_str());
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.err = slurp(box.path / "_stderr.txt");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  EXPECT_EQ(files(box.path / "out"), earlier) << "the earlier results were changed";
  EXPECT_TRUE(hidden(box.path).empty()) << "left behind: " << hidden(box.path).front();
}

TEST(Faults, TwoRunsIntoTheSameFolderOneWinsTheOtherFailsAtOnce) {
  TempDir box;
  const std::string jaw = std::string(DYNOPT_SOURCE_DIR) + "/configs/speech/jaw_cycle.yaml";
  const std::vector<std::string> args = {"run",   jaw,     "-o", "out", "--set",
                                         "solver.max_iterations=40", "--set",
                                         "output.report=false"};
  const pid_t a = start(box.path, args, "a");
  // wait until A holds the folder (its pid is in the lock file), then freeze it there
  const auto t0 = std::chrono::steady_clock::now();
  std::error_code ec;
  while (!fs::exists(box.path / ".out.lock") || fs::file_size(box.path / ".out.lock", ec) == 0) {
    int st = 0;
    ASSERT_EQ(waitpid(a, &st, WNOHANG), 0) << "A ended early: " << slurp(box.path / "a.err");
    ASSERT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(60));
  }
  ASSERT_EQ(kill(a, SIGSTOP), 0);
  const pid_t b = start(box.path, args, "b");
  const int code_b = waitExit(b);
  const std::string err_b = slurp(box.path / "b.err");
  EXPECT_EQ(code_b, 2) << err_b;
  EXPECT_NE(err_b.find("another dynopt run (pid " + std::to_string(a) + ")"), std::string::npos)
      << err_b;
  EXPECT_EQ(err_b.find("solving"), std::string::npos) << "B solved before failing:\n" << err_b;
  ASSERT_EQ(kill(a, SIGCONT), 0);
  const int code_a = waitExit(a);
  EXPECT_TRUE(code_a == 0 || code_a == 3) << slurp(box.path / "a.err");
  for (const char* f : {"summary.json", "states.csv", "controls.csv", "config.resolved.yaml"})
    EXPECT_TRUE(fs::exists(box.path / "out" / f)) << f;
  const auto s = nlohmann::json::parse(slurp(box.path / "out" / "summary.json"));
  EXPECT_EQ(s["iterations"].get<int>(), 40);
  EXPECT_TRUE(hidden(box.path).empty()) << "left behind: " << hidden(box.path).front();
}

TEST(Faults, RunKilledWhileHoldingItsFolderDoesNotBlockTheNext) {
  TempDir box;
  const std::string jaw = std::string(DYNOPT_SOURCE_DIR) + "/configs/speech/jaw_cycle.yaml";
  const pid_t a = start(box.path, {"run", jaw, "-o", "out", "--set", "output.report=false"}, "a");
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(box.path / ".out.lock")) {
    int st = 0;
    ASSERT_EQ(waitpid(a, &st, WNOHANG), 0) << "A ended early: " << slurp(box.path / "a.err");
    ASSERT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(60));
  }
  // a leftover temporary as a crash in the middle of writing would leave it
  fs::create_directory(box.path / ".out.tmp-999999-0");
  ASSERT_EQ(kill(a, SIGKILL), 0);
  EXPECT_EQ(waitExit(a), -1);
  EXPECT_FALSE(fs::exists(box.path / "out"));
  const auto r = runDynopt(box.path, "run " + jaw + " -o out --set solver.max_iterations=5 "
                                     "--set output.report=false");
  EXPECT_EQ(r.code, 3) << r.err;  // 5 iterations: not converged, results written
  EXPECT_TRUE(fs::exists(box.path / "out" / "summary.json"));
  EXPECT_TRUE(hidden(box.path).empty()) << "left behind: " << hidden(box.path).front();
}

/// table.csv without the wall-time column (the only one that differs between runs).
std::string tableWithoutTimes(const fs::path& csv) {
  std::stringstream in(slurp(csv)), out;
  std::string line;
  int skip = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    if (skip < 0)
      for (size_t k = 0; k < cells.size(); ++k)
        if (cells[k] == "wall_seconds") skip = static_cast<int>(k);
    for (size_t k = 0; k < cells.size(); ++k)
      if (static_cast<int>(k) != skip) out << cells[k] << ",";
    out << "\n";
  }
  return out.str();
}

TEST(Faults, SweepKilledTwentyTimesThenResumedEqualsAnUninterruptedSweep) {
  TempDir box;
  box.write("task.yaml", dynopt::testing::doubleIntegratorTask(
                             "transcription: { type: trapezoidal, intervals: 20 }\n"
                             "solver: { type: ipopt, hessian: exact, progress: false }\n"));
  box.write("sweep.yaml",
            "task: task.yaml\n"
            "jobs: 2\n"
            "report: false\n"
            "axes:\n"
            "  - {key: problem.final.x, values: [0.5, 1, 1.5, 2, 2.5, 3]}\n"
            "  - {key: transcription.intervals, values: [10, 20]}\n");
  // the reference: one uninterrupted sweep
  const auto ref = runDynopt(box.path, "sweep sweep.yaml -o ref");
  ASSERT_EQ(ref.code, 0) << ref.err;
  const std::string want = tableWithoutTimes(box.path / "ref" / "table.csv");
  ASSERT_NE(want.find("converged"), std::string::npos) << want;

  // the killed one: SIGKILL to the whole process group (sweep and its runs) at random moments
  std::mt19937 rng(20261222);
  std::uniform_int_distribution<int> delay_ms(5, 400);
  std::map<std::string, std::pair<std::string, fs::file_time_type>> finished;  // first seen
  int kills = 0;
  const auto check_finished = [&] {
    if (!fs::exists(box.path / "sw" / "points")) return;
    for (const auto& e : fs::directory_iterator(box.path / "sw" / "points")) {
      const fs::path s = e.path() / "summary.json";
      const std::string key = e.path().filename().string();
      // point folders only (not the hidden temporaries a killed run leaves for the next)
      if (!e.is_directory() || key.rfind("point_", 0) != 0 || !fs::exists(s)) continue;
      const auto now = std::make_pair(slurp(s), fs::last_write_time(s));
      const auto it = finished.find(key);
      if (it == finished.end())
        finished.emplace(key, now);
      else
        EXPECT_TRUE(it->second == now) << key << " was solved again after it had finished";
    }
  };
  for (int round = 0; round < 20; ++round) {
    const pid_t pid = start(box.path, {"sweep", "sweep.yaml", "-o", "sw"}, "sw");
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
    kills += ::kill(-pid, SIGKILL) == 0;
    waitExit(pid);
    check_finished();
  }
  const auto last = runDynopt(box.path, "sweep sweep.yaml -o sw");
  ASSERT_EQ(last.code, 0) << last.err;
  check_finished();
  EXPECT_EQ(finished.size(), 12u);
  EXPECT_EQ(tableWithoutTimes(box.path / "sw" / "table.csv"), want);
  std::cout << kills << " kills; " << last.err.substr(0, last.err.find('\n')) << "\n";
}

}  // namespace
