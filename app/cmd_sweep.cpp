/// \file cmd_sweep.cpp
/// `dynopt sweep SWEEP.yaml`: the options of the engine's sweep driver (engine/sweep/sweep.hpp),
/// given the path of this executable for the child processes it starts.
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "app/commands.hpp"
#include "app/task_args.hpp"
#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "engine/sweep/sweep.hpp"

namespace dynopt::app {

namespace {

constexpr const char* kUsage =
    "usage: dynopt sweep SWEEP.yaml [-o DIR] [--jobs N] [--set key=value]...\n\n"
    "Solves the sweep file's task over the grid of its axes (first axis = warm-start\n"
    "chain), in parallel processes, resuming finished points. Under mpirun each rank\n"
    "takes a share of the chains and rank 0 writes the table.\n"
    "Writes DIR/table.csv, DIR/table.json, one SVG per plot, one result folder per point.\n"
    "--set overrides apply to every point. --jobs N: parallel processes (0 = number of cores,\n"
    "default: the sweep file's jobs). Exit: 0 all converged, 3 some did not, 2 bad input.\n"
    "Multi-start per point: `starts: {chains: one|both, guess: BOOL, perturbed: K, seed: S,\n"
    "amplitude: A}` in the sweep file (engine/sweep/sweep.hpp; dynopt describe sweep).\n";

}  // namespace

int cmdSweep(int argc, char** argv, const char* program) {
  std::string file;
  std::vector<std::string> sets;
  std::string out;
  int jobs = -1;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::printf("%s", kUsage);
      return kExitOk;
    }
    if ((a == "-o" || a == "--output") && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--jobs" && i + 1 < argc) {
      const std::string text = argv[++i];
      const auto v = parseFiniteNumber(text);
      if (!v || *v < 0.0 || *v != static_cast<double>(static_cast<int>(*v)) || *v > 4096.0)
        throw InputError("sweep: --jobs '" + text + "' is not a whole number in [0, 4096]");
      jobs = static_cast<int>(*v);
    } else if (a == "--set" && i + 1 < argc) {
      sets.push_back(argv[++i]);
    } else if (a.rfind("--set=", 0) == 0) {
      sets.push_back(a.substr(6));
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("sweep: unknown option '" + a + "'" +
                       didYouMean(a, {"--output", "--jobs", "--set", "--help"}) +
                       " (see dynopt sweep --help)");
    } else if (file.empty()) {
      file = a;
    } else {
      throw InputError("sweep: more than one sweep file given");
    }
  }
  if (file.empty()) throw InputError("sweep: no sweep file given (see dynopt sweep --help)");
  SweepConfig cfg = loadSweepConfig(file, sets);
  if (!out.empty()) cfg.output = out;
  if (jobs >= 0) cfg.jobs = jobs;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return runSweep(cfg, ec ? std::string(program) : self.string());
}

}  // namespace dynopt::app
