// `dynopt sweep` on a small 4-point jaw sweep with speech post-processing: killed (SIGTERM)
// once two points have their summary.json, then rerun; the rerun must report the finished
// points, leave their summary.json untouched, and complete the rest (with speech metrics).
#include <gtest/gtest.h>
#include <signal.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>

namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Starts `dynopt sweep FILE --jobs 1 -o OUT` with stderr to `err`; returns the pid.
pid_t startSweep(const fs::path& file, const fs::path& out, const fs::path& err) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 2);
    const int nul = ::open("/dev/null", O_WRONLY);
    dup2(nul, 1);
    execl(DYNOPT_BINARY, DYNOPT_BINARY, "sweep", file.c_str(), "--jobs", "1", "-o", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

std::vector<fs::path> finishedPoints(const fs::path& sweep) {
  std::vector<fs::path> v;
  const fs::path out = sweep / "points";
  if (!fs::exists(out)) return v;
  for (const auto& e : fs::directory_iterator(out))
    if (e.is_directory() && e.path().filename().string().rfind("point_", 0) == 0 &&
        fs::exists(e.path() / "summary.json"))
      v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

TEST(SpeechSweep, KilledSweepResumesWithoutRedoingFinishedPoints) {
  const fs::path tmp = fs::temp_directory_path() / ("speech_sweep_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  const std::string src = DYNOPT_SOURCE_DIR;
  // a quick, coarse version of the rate sweep: 4 frequencies, one amplitude, few iterations
  // (points need not converge: a point is finished once its summary.json exists)
  const fs::path sweep = tmp / "mini_sweep.yaml";
  std::ofstream(sweep) << "task: " << src << "/configs/speech/jaw_cycle.yaml\n"
                       << "axes:\n"
                       << "  - {key: problem.time.final, values: [4, 5, 6, 7], label: \"f (Hz)\", "
                          "transform: reciprocal}\n"
                       << "set:\n"
                       << "  transcription.intervals: 6\n"
                       << "  solver.max_iterations: 8\n"
                       << "post: {command: [\"{dynopt}\", speech, metrics, \"{dir}\"], "
                          "creates: speech_metrics.json}\n"
                       << "metrics: [\"speech_metrics.json:energy.per_cycle_J\"]\n";
  const fs::path out = tmp / "out";

  const pid_t pid = startSweep(sweep, out, tmp / "first.err");
  const auto t0 = std::chrono::steady_clock::now();
  while (finishedPoints(out).size() < 2) {
    int st = 0;
    ASSERT_EQ(waitpid(pid, &st, WNOHANG), 0) << "sweep ended early:\n" << readFile(tmp / "first.err");
    ASSERT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(300));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  int st = 0;
  waitpid(pid, &st, 0);
  const std::vector<fs::path> first = finishedPoints(out);
  ASSERT_GE(first.size(), 2u);
  ASSERT_LT(first.size(), 4u) << "the sweep finished before it was killed";
  std::map<fs::path, fs::file_time_type> mtimes;
  for (const auto& p : first) mtimes[p] = fs::last_write_time(p / "summary.json");
  EXPECT_NE(readFile(tmp / "first.err").find("interrupted"), std::string::npos)
      << readFile(tmp / "first.err");

  // rerun: resumes, reports the finished points, leaves them alone
  const pid_t pid2 = startSweep(sweep, out, tmp / "second.err");
  waitpid(pid2, &st, 0);
  const std::string err = readFile(tmp / "second.err");
  ASSERT_TRUE(WIFEXITED(st)) << err;
  EXPECT_TRUE(WEXITSTATUS(st) == 0 || WEXITSTATUS(st) == 3) << err;
  EXPECT_NE(err.find(std::to_string(first.size()) + " of 4 points already finished"),
            std::string::npos)
      << err;
  for (const auto& [p, t] : mtimes)
    EXPECT_EQ(fs::last_write_time(p / "summary.json"), t) << p << " was redone";
  const std::vector<fs::path> all = finishedPoints(out);
  ASSERT_EQ(all.size(), 4u) << err;
  for (const auto& p : all) EXPECT_TRUE(fs::exists(p / "speech_metrics.json")) << p;
  // the table has the speech metric for every point
  const std::string table = readFile(out / "table.csv");
  EXPECT_NE(table.find("speech_metrics.json:energy.per_cycle_J"), std::string::npos) << table;
  int rows = 0;
  for (char c : table) rows += c == '\n';
  EXPECT_EQ(rows, 5) << table;
  fs::remove_all(tmp);
}

namespace {

/// Start folders (`points/<point>.starts/<start>`) with a summary.json.
std::vector<fs::path> finishedStarts(const fs::path& sweep) {
  std::vector<fs::path> v;
  const fs::path out = sweep / "points";
  if (!fs::exists(out)) return v;
  for (const auto& e : fs::directory_iterator(out))
    if (e.is_directory() && e.path().extension() == ".starts")
      for (const auto& s : fs::directory_iterator(e.path()))
        if (s.is_directory() && fs::exists(s.path() / "summary.json")) v.push_back(s.path());
  std::sort(v.begin(), v.end());
  return v;
}

double objectiveOf(const fs::path& summary) {
  const std::string s = readFile(summary);
  const size_t at = s.find("\"objective\":");
  return at == std::string::npos ? std::nan("") : std::stod(s.substr(at + 12));
}

}  // namespace

// Multi-start on a small, coarse jaw sweep (non-convex: the starts end at different optima):
// killed after three starts and resumed start by start; at every point the best start is at or
// below the single-start sweep, whose result is the chain start itself.
TEST(SpeechSweep, MultiStartIsNeverWorseThanTheSingleStartAndResumes) {
  const fs::path tmp = fs::temp_directory_path() / ("speech_starts_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  const std::string src = DYNOPT_SOURCE_DIR;
  auto write = [&](const fs::path& f, const std::string& starts) {
    std::ofstream(f) << "task: " << src << "/configs/speech/jaw_cycle.yaml\n"
                     << "report: false\n"
                     << "axes:\n"
                     << "  - {key: problem.time.final, values: [4, 5, 6], label: \"f (Hz)\", "
                        "transform: reciprocal, chain_from: 5}\n"
                     << "set:\n"
                     << "  transcription.intervals: 8\n"
                     << "post: {command: [\"{dynopt}\", speech, metrics, \"{dir}\"], "
                        "creates: speech_metrics.json}\n"
                     << "metrics: [\"speech_metrics.json:energy.per_cycle_J\"]\n"
                     << starts;
  };
  write(tmp / "single.yaml", "");
  write(tmp / "multi.yaml", "starts: {chains: both, guess: true, perturbed: 1, seed: 11}\n");
  int st = 0;
  const pid_t ps = startSweep(tmp / "single.yaml", tmp / "single", tmp / "single.err");
  waitpid(ps, &st, 0);
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << readFile(tmp / "single.err");

  const fs::path out = tmp / "multi";
  const pid_t pid = startSweep(tmp / "multi.yaml", out, tmp / "first.err");
  const auto t0 = std::chrono::steady_clock::now();
  while (finishedStarts(out).size() < 3) {
    ASSERT_EQ(waitpid(pid, &st, WNOHANG), 0) << "sweep ended early:\n"
                                             << readFile(tmp / "first.err");
    ASSERT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(300));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  waitpid(pid, &st, 0);
  const std::vector<fs::path> first = finishedStarts(out);
  std::map<fs::path, fs::file_time_type> mtimes;
  for (const auto& p : first) mtimes[p] = fs::last_write_time(p / "summary.json");
  const pid_t pid2 = startSweep(tmp / "multi.yaml", out, tmp / "second.err");
  waitpid(pid2, &st, 0);
  const std::string err = readFile(tmp / "second.err");
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << err;
  EXPECT_NE(err.find("starts already finished, resuming"), std::string::npos) << err;
  for (const auto& [p, t] : mtimes)
    EXPECT_EQ(fs::last_write_time(p / "summary.json"), t) << p << " was redone";

  for (const char* point : {"point_0-4", "point_1-5", "point_2-6"}) {
    const fs::path one = tmp / "single" / "points" / point / "summary.json";
    const fs::path best = out / "points" / point / "summary.json";
    const fs::path chain = out / "points" / (std::string(point) + ".starts") / "chain" /
                           "summary.json";
    ASSERT_TRUE(fs::exists(best)) << point << "\n" << err;
    EXPECT_EQ(objectiveOf(chain), objectiveOf(one)) << point;
    EXPECT_LE(objectiveOf(best), objectiveOf(one)) << point;
    EXPECT_TRUE(fs::exists(out / "points" / point / "speech_metrics.json")) << point;
    EXPECT_TRUE(fs::exists(out / "points" / point / "starts.json")) << point;
  }
  const std::string table = readFile(out / "table.csv");
  for (const char* col : {"starts.json:spread", "starts.json:starts.reverse.objective",
                          "starts.json:starts.perturbed_1.status"})
    EXPECT_NE(table.find(col), std::string::npos) << col;
  fs::remove_all(tmp);
}
