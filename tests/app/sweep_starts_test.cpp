// Multi-start sweeps (`starts:` in a sweep file, engine/sweep/sweep.hpp): the strict reading of
// the option, and on a small double-integrator sweep that the best start is never worse than
// the single-start sweep, that every start's status and objective are in the table, that the
// outcome does not depend on the number of jobs, and that an interrupted sweep resumes start
// by start. (In tests/app/ because it runs the built dynopt: the engine's tests do not, so the
// sanitized engine-only build of .ci/run needs no executable.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/sweep/sweep.hpp"
#include "tests/support/cli.hpp"
#include "tests/support/test_files.hpp"

namespace fs = std::filesystem;
using dynopt::testing::runDynopt;
using dynopt::testing::slurp;
using dynopt::testing::TempDir;
using nlohmann::json;

namespace {

/// Rows of a table.csv keyed by their first cell; cells split at commas (no quoted commas in
/// these tables).
std::map<std::string, std::map<std::string, std::string>> readTable(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::vector<std::string> head;
  std::map<std::string, std::map<std::string, std::string>> rows;
  auto split = [](const std::string& s) {
    std::vector<std::string> v;
    std::stringstream ss(s);
    std::string c;
    while (std::getline(ss, c, ',')) v.push_back(c);
    if (!s.empty() && s.back() == ',') v.emplace_back();
    return v;
  };
  if (std::getline(in, line)) head = split(line);
  while (std::getline(in, line)) {
    const auto cells = split(line);
    auto& r = rows[cells.at(0)];
    for (size_t k = 0; k < head.size() && k < cells.size(); ++k) r[head[k]] = cells[k];
  }
  return rows;
}

/// table.csv without the timing columns (they differ from run to run).
std::string tableWithoutTimes(const fs::path& p) {
  std::ifstream in(p);
  std::string line, out;
  std::vector<int> skip;
  bool first = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (first)
      for (size_t k = 0; k < cells.size(); ++k)
        if (cells[k] == "wall_seconds") skip.push_back(static_cast<int>(k));
    first = false;
    for (size_t k = 0; k < cells.size(); ++k)
      if (std::find(skip.begin(), skip.end(), static_cast<int>(k)) == skip.end())
        out += cells[k] + ",";
    out += "\n";
  }
  return out;
}

const char* kTask =
    "transcription: { type: trapezoidal, intervals: 12 }\n"
    "solver: { type: ipopt, hessian: exact, tolerance: 1.0e-8, progress: false }\n";

std::string sweepText(const std::string& output, const std::string& starts) {
  return "task: task.yaml\noutput: " + output +
         "\njobs: 2\nreport: false\n"
         "axes:\n"
         "  - {key: problem.final.x, values: [0.5, 1, 1.5, 2], chain_from: 1}\n"
         "  - {key: problem.time.final, values: [1, 2]}\n" +
         starts;
}

}  // namespace

TEST(SweepStarts, BadOptionValuesAreInputErrorsAtTheirLine) {
  TempDir box("sweep_starts_bad");
  box.write("task.yaml", dynopt::testing::doubleIntegratorTask(kTask));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"starts: {chains: three}\n", "starts.chains: unknown value 'three'; expected one of: one, both"},
      {"starts: {perturbed: -1}\n", "starts.perturbed: must be >= 0"},
      {"starts: {perturbed: two}\n", "starts.perturbed: expected an integer"},
      {"starts: {seed: 1.5}\n", "starts.seed: expected an integer"},
      {"starts: {amplitude: 0}\n", "starts.amplitude: must be > 0"},
      {"starts: {guess: maybe}\n", "starts.guess: expected true or false"},
      {"starts: {perturb: 2}\n", "starts.perturb: unknown key 'perturb' (did you mean 'perturbed'?)"},
      {"starts: both\n", "starts: expected a map of keys"},
  };
  for (const auto& [text, what] : cases) {
    const fs::path f = box.write("bad.yaml", sweepText("out", text));
    try {
      dynopt::loadSweepConfig(f.string(), {});
      ADD_FAILURE() << "accepted " << text;
    } catch (const dynopt::InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("bad.yaml:8:"), std::string::npos) << m;
      EXPECT_NE(m.find(what), std::string::npos) << m;
    }
  }
  // from the command line: exit 2, the message, nothing written
  box.write("bad.yaml", sweepText("out", "starts: {chains: three}\n"));
  const auto r = runDynopt(box.path, "sweep bad.yaml");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("bad.yaml:8:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(box.path / "out"));
  // the defaults
  box.write("ok.yaml", sweepText("out", "starts: {}\n"));
  const auto cfg = dynopt::loadSweepConfig((box.path / "ok.yaml").string(), {});
  EXPECT_TRUE(cfg.starts.enabled);
  EXPECT_FALSE(cfg.starts.both);
  EXPECT_FALSE(cfg.starts.guess);
  EXPECT_EQ(cfg.starts.perturbed, 0);
  box.write("none.yaml", sweepText("out", ""));
  EXPECT_FALSE(dynopt::loadSweepConfig((box.path / "none.yaml").string(), {}).starts.enabled);
}

TEST(SweepStarts, BestIsNeverWorseThanTheSingleStartAndEveryStartIsInTheTable) {
  TempDir box("sweep_starts");
  box.write("task.yaml", dynopt::testing::doubleIntegratorTask(kTask));
  const std::string starts =
      "starts: {chains: both, guess: true, perturbed: 2, seed: 3, amplitude: 0.2}\n";
  box.write("single.yaml", sweepText("single", ""));
  box.write("multi.yaml", sweepText("multi", starts));
  const auto single = runDynopt(box.path, "sweep single.yaml");
  ASSERT_EQ(single.code, 0) << single.err;
  const auto multi = runDynopt(box.path, "sweep multi.yaml");
  ASSERT_EQ(multi.code, 0) << multi.err;
  const auto s = readTable(box.path / "single" / "table.csv");
  ASSERT_EQ(s.size(), 4u);  // rows keyed by the first axis (two rows each: the last kept)
  const std::vector<std::string> names = {"chain", "reverse", "guess", "perturbed_1",
                                          "perturbed_2"};
  int points = 0, perturbed_ran = 0, reverse_ran = 0;
  for (const auto& e : fs::directory_iterator(box.path / "multi" / "points")) {
    if (!e.is_directory() || e.path().extension() == ".starts") continue;
    const std::string point = e.path().filename().string();
    ++points;
    const json st = json::parse(slurp(e.path() / "starts.json"));
    const json one = json::parse(slurp(box.path / "single" / "points" / point / "summary.json"));
    const json best = json::parse(slurp(e.path() / "summary.json"));
    ASSERT_TRUE(one.value("converged", false)) << point;
    ASSERT_TRUE(best.value("converged", false)) << point;
    // the chain start is the single-start run itself (same warm starts, same binary)
    EXPECT_EQ(st["starts"]["chain"]["objective"].get<double>(), one["objective"].get<double>())
        << point;
    // the best is never worse, and it is the least converged objective of the starts
    EXPECT_LE(best["objective"].get<double>(), one["objective"].get<double>()) << point;
    EXPECT_EQ(best["objective"].get<double>(), st["best_objective"].get<double>()) << point;
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& n : names) {
      ASSERT_TRUE(st["starts"].contains(n)) << point << " " << n;
      const json& x = st["starts"][n];
      if (x.value("converged", false)) {
        lo = std::min(lo, x["objective"].get<double>());
        hi = std::max(hi, x["objective"].get<double>());
      }
    }
    EXPECT_EQ(lo, st["best_objective"].get<double>()) << point;
    EXPECT_NEAR(st["spread"].get<double>(), (hi - lo) / lo, 1e-15) << point;
    perturbed_ran += st["starts"]["perturbed_1"].value("converged", false);
    reverse_ran += st["starts"]["reverse"].value("converged", false);
  }
  EXPECT_EQ(points, 8);
  EXPECT_EQ(perturbed_ran, 8);
  EXPECT_EQ(reverse_ran, 4);  // every point but the last of each of the 4 chains
  // the spread columns
  const std::string head = slurp(box.path / "multi" / "table.csv").substr(0, 2000);
  for (const char* col : {"starts.json:best", "starts.json:spread",
                          "starts.json:starts.chain.status", "starts.json:starts.chain.objective",
                          "starts.json:starts.reverse.objective",
                          "starts.json:starts.perturbed_2.status"})
    EXPECT_NE(head.find(col), std::string::npos) << col;
  // deterministic: the same table with one job; and the same after an interruption (a
  // point's final folder and one start removed, as if killed before they were written)
  const auto jobs1 = runDynopt(box.path, "sweep multi.yaml --jobs 1 -o multi1");
  ASSERT_EQ(jobs1.code, 0) << jobs1.err;
  const std::string want = tableWithoutTimes(box.path / "multi" / "table.csv");
  std::string got = tableWithoutTimes(box.path / "multi1" / "table.csv");
  for (size_t at; (at = got.find("multi1/")) != std::string::npos;) got.replace(at, 7, "multi/");
  EXPECT_EQ(got, want);
  const fs::path pts = box.path / "multi" / "points";
  fs::path victim;
  for (const auto& e : fs::directory_iterator(pts))
    if (e.is_directory() && e.path().extension() != ".starts" &&
        (victim.empty() || e.path() < victim))
      victim = e.path();
  fs::remove_all(victim);
  fs::remove_all(victim.string() + ".starts/perturbed_2");
  const auto again = runDynopt(box.path, "sweep multi.yaml");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("starts already finished, resuming"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("start perturbed_2"), std::string::npos) << again.err;
  EXPECT_EQ(again.err.find(", start chain:"), std::string::npos) << "a finished start ran again:\n"
                                                             << again.err;
  EXPECT_EQ(tableWithoutTimes(box.path / "multi" / "table.csv"), want);
}

TEST(SweepFinish, RunsOnceAfterTheTableInTheSweepFolder) {
  TempDir box("sweep_finish");
  box.write("task.yaml", dynopt::testing::doubleIntegratorTask(kTask));
  box.write("s.yaml", "task: task.yaml\noutput: out\nreport: false\n"
                      "axes:\n  - {key: problem.time.final, values: [1, 2]}\n"
                      "finish: {command: [sh, -c, "
                      "\"wc -l < {dir}/table.csv > {dir}/rows.txt\"]}\n");
  const auto r = runDynopt(box.path, "sweep s.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("sweep: finish step done"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(box.path / "out" / "rows.txt"), "3\n");  // the header and two points
  // a failing step is reported and leaves the exit code alone
  box.write("f.yaml", "task: task.yaml\noutput: f\nreport: false\n"
                      "axes:\n  - {key: problem.time.final, values: [1]}\n"
                      "finish: {command: [sh, -c, \"exit 1\"]}\n");
  const auto f = runDynopt(box.path, "sweep f.yaml");
  EXPECT_EQ(f.code, 0) << f.err;
  EXPECT_NE(f.err.find("the finish step failed"), std::string::npos) << f.err;
  box.write("b.yaml", "task: task.yaml\noutput: b\n"
                      "axes:\n  - {key: problem.time.final, values: [1]}\n"
                      "finish: {command: x}\n");
  const auto b = runDynopt(box.path, "sweep b.yaml");
  EXPECT_EQ(b.code, 2) << b.err;
  EXPECT_NE(b.err.find("b.yaml:5:"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("finish.command"), std::string::npos) << b.err;
  EXPECT_FALSE(fs::exists(box.path / "b"));
}
