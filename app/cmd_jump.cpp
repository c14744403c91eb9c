/// \file cmd_jump.cpp
/// `dynopt jump SUBCOMMAND ...`: a dispatch over the jump subcommands (a table). `dynopt jump
/// guess TASK.yaml -o GUESS.sto` writes a forward-simulated first guess (tasks::makeJumpGuess,
/// tasks/jump/jump_guess.hpp). `dynopt jump metrics [--no-resimulation] DIR...` writes
/// jump_metrics.json, grf.csv and jump_*.svg into each run or simulate folder
/// (tasks::writeJumpMetrics, tasks/jump/jump_metrics.hpp) and prints one line per folder.
/// Every folder is read and evaluated before anything is written, so a bad folder (exit 2)
/// leaves all of them untouched.
#include <iostream>
#include <map>

#include "app/commands.hpp"
#include "app/register_all.hpp"
#include "app/task_args.hpp"
#include "engine/config/registry.hpp"
#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "tasks/jump/jump_guess.hpp"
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

constexpr const char* kGuessUsage =
    "usage: dynopt jump guess TASK.yaml -o GUESS.sto [--set KEY=VALUE]... [--ramp T]\n"
    "                         [--max-duration T] [--step DT] [--force]\n"
    "\n"
    "A first guess of a jump task by forward simulation (CVODES): from the task's start state\n"
    "(problem.initial), the muscles whose net moment arm extends the hips, knees, ankles and\n"
    "lumbar joint at the start pose ramp to full excitation, the others stay at the minimum;\n"
    "reserves keep problem.guess.values. The rollout stops at lift-off (every contact sphere\n"
    "above the ground) and is written as an OpenSim .sto with time, states, controls and\n"
    "qdd/<coordinate> (the accelerations, for implicit tasks).\n"
    "\n"
    "  -o FILE            the .sto to write (an existing file is kept unless --force)\n"
    "  --set KEY=VALUE    task override, as for dynopt run\n"
    "  --ramp T           extensor excitation ramp, s (default 0.1)\n"
    "  --max-duration T   give up without lift-off after T s (default 1.5)\n"
    "  --step DT          row spacing, s (default 0.005)\n"
    "\n"
    "Exit codes: 0 written, 2 bad input (nothing written), 3 no lift-off (nothing written).\n";

double number(const Args& a, size_t& i) {
  if (i + 1 >= a.size()) throw InputError("jump guess: " + a[i] + " needs a value");
  const std::string& s = a[++i];
  if (const auto v = parseFiniteNumber(s)) return *v;
  throw InputError("jump guess: " + a[i - 1] + ": not a number: '" + s + "'");
}

int guessCommand(const Args& a) {
  std::string task_file, out;
  std::vector<std::string> sets;
  tasks::JumpGuessOptions opt;
  bool force = false;
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string& k = a[i];
    if (k == "-h" || k == "--help") {
      std::cout << kGuessUsage;
      return kExitOk;
    } else if (k == "-o" || k == "--output") {
      if (i + 1 >= a.size()) throw InputError("jump guess: -o needs a file");
      out = a[++i];
    } else if (k == "--set") {
      if (i + 1 >= a.size()) throw InputError("jump guess: --set needs KEY=VALUE");
      sets.push_back(a[++i]);
    } else if (k == "--ramp") {
      opt.ramp_s = number(a, i);
    } else if (k == "--max-duration") {
      opt.max_duration = number(a, i);
    } else if (k == "--step") {
      opt.output_step = number(a, i);
    } else if (k == "--force") {
      force = true;
    } else if (!k.empty() && k[0] == '-') {
      throw InputError("jump guess: unknown option '" + k + "' (dynopt jump guess --help)");
    } else if (task_file.empty()) {
      task_file = k;
    } else {
      throw InputError("jump guess: one task file only ('" + k + "')");
    }
  }
  if (task_file.empty()) {
    std::cerr << kGuessUsage;
    return kExitInput;
  }
  if (out.empty()) throw InputError("jump guess: give the output file with -o GUESS.sto");
  std::error_code ec;
  if (!force && std::filesystem::exists(out, ec))
    throw InputError("jump guess: '" + out + "' exists (use --force to replace it)");
  RegistrySet reg;
  registerAll(reg);
  const LoadedTask task = loadTask(task_file, sets, reg);
  const tasks::JumpGuess g = tasks::makeJumpGuess(
      task, opt, [](const std::string& s) { std::cerr << s << "\n"; });
  if (!g.lifted_off) {
    std::cerr << "dynopt: jump guess: no lift-off within " << opt.max_duration
              << " s; nothing written\n";
    return 3;
  }
  tasks::writeJumpGuess(g, out, task.config.name, force);
  std::printf("%s: %d rows, lift-off at %.3f s, take-off velocity %.3f m/s\n", out.c_str(),
              g.table.rows(), g.liftoff_time, g.com_velocity_liftoff);
  return kExitOk;
}

}  // namespace

int cmdJump(const Args& args) {
  static const std::map<std::string, int (*)(const Args&)> kSubcommands = {
      {"guess", guessCommand},
      {"metrics", jumpMetrics},
  };
  static const char* usage =
      "usage: dynopt jump SUBCOMMAND ...\n\n"
      "  guess TASK.yaml  first guess by forward simulation (dynopt jump guess --help)\n"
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
