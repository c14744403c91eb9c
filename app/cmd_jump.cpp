/// \file cmd_jump.cpp
/// `dynopt jump SUBCOMMAND ...`: a dispatch over the jump subcommands (a table, so that more
/// can be added beside `metrics`). `dynopt jump metrics [--no-resimulation] DIR...` writes
/// jump_metrics.json, grf.csv and jump_*.svg into each run or simulate folder
/// (tasks::writeJumpMetrics, tasks/jump/jump_metrics.hpp) and prints one line per folder.
/// Every folder is read and evaluated before anything is written, so a bad folder (exit 2)
/// leaves all of them untouched.
#include <iostream>
#include <map>

#include "app/commands.hpp"
#include "app/register_all.hpp"
#include "engine/config/registry.hpp"
#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "tasks/jump/jump_metrics.hpp"

namespace dynopt::app {

namespace {

const char* const kMetricsUsage =
    "usage: dynopt jump metrics [--no-resimulation] DIR...\n\n"
    "Measures jumps in result folders: runs of a task whose cost names com/apex_height\n"
    "(done automatically after such runs) and dynopt simulate folders. Writes\n"
    "DIR/jump_metrics.json (jump height above upright standing and above the squat,\n"
    "take-off velocity, lift-off time, peak vertical and fore-aft ground forces, peak COM\n"
    "acceleration, muscle onsets and the order of the back / hip / knee / ankle extensors,\n"
    "the paper's values and, for runs, a CVODES re-simulation of the controls with its\n"
    "apex difference), DIR/grf.csv (N; a simulate folder keeps its own) and\n"
    "DIR/jump_grf.svg, jump_angles.svg (deg), jump_excitations.svg. Definitions:\n"
    "tasks/jump/jump_metrics.hpp.\n\n"
    "  --no-resimulation  skip the re-simulation\n\n"
    "Exit codes: 0 ok, 2 bad input (nothing written).\n";

int jumpMetrics(const Args& a) {
  tasks::JumpMetricsOptions o;
  std::vector<std::string> dirs;
  for (const auto& s : a) {
    if (s == "-h" || s == "--help") {
      std::cout << kMetricsUsage;
      return kExitOk;
    }
    if (s == "--no-resimulation") {
      o.resimulate = false;
    } else if (!s.empty() && s[0] == '-') {
      throw InputError("jump metrics: unknown option '" + s + "'" +
                       didYouMean(s, {"--no-resimulation", "--help"}) +
                       " (dynopt jump metrics --help)");
    } else {
      dirs.push_back(s);
    }
  }
  if (dirs.empty()) throw InputError("jump metrics: no result folder given");
  RegistrySet reg;
  registerAll(reg);
  std::vector<tasks::JumpMetricsFiles> files;
  for (const auto& d : dirs) files.push_back(tasks::computeJumpMetrics(d, reg, o));
  for (size_t i = 0; i < dirs.size(); ++i) {
    tasks::writeJumpMetricsFiles(dirs[i], files[i]);
    std::cout << dirs[i] << ": " << tasks::jumpSummaryLine(files[i].metrics) << "\n";
  }
  return kExitOk;
}

}  // namespace

int cmdJump(const Args& args) {
  static const std::map<std::string, int (*)(const Args&)> kSubcommands = {
      {"metrics", jumpMetrics},
  };
  static const char* usage =
      "usage: dynopt jump SUBCOMMAND ...\n\n"
      "  metrics DIR...   jump metrics of result folders (dynopt jump metrics --help)\n";
  if (args.empty() || args[0] == "-h" || args[0] == "--help") {
    std::cout << usage;
    return args.empty() ? kExitInput : kExitOk;
  }
  const auto it = kSubcommands.find(args[0]);
  if (it == kSubcommands.end()) {
    std::vector<std::string> names;
    for (const auto& [n, f] : kSubcommands) names.push_back(n);
    throw InputError("jump: unknown subcommand '" + args[0] + "'" + didYouMean(args[0], names) +
                     " (dynopt jump --help)");
  }
  return it->second(Args(args.begin() + 1, args.end()));
}

}  // namespace dynopt::app
