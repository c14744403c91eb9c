/// \file cmd_jump.cpp
/// `dynopt jump guess TASK.yaml -o GUESS.sto` (tasks::makeJumpGuess, tasks/jump/jump_guess.hpp).
#include <cstdio>
#include <iostream>

#include "app/commands.hpp"
#include "app/register_all.hpp"
#include "engine/config/registry.hpp"
#include "engine/core/error.hpp"
#include "tasks/jump/jump_guess.hpp"
#include "tasks/jump/jump_resimulation.hpp"

namespace dynopt::app {

namespace {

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
  size_t pos = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos != s.size()) throw InputError("jump guess: " + a[i - 1] + ": not a number: '" + s + "'");
  return v;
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
      task, reg, opt, [](const std::string& s) { std::cerr << s << "\n"; });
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

int resimulateCommand(const Args& a) {
  if (a.size() != 1 || a[0] == "-h" || a[0] == "--help") {
    std::cout << "usage: dynopt jump resimulate DIR\n\n"
                 "Forward-simulates (CVODES) the controls of a solved jump (a dynopt run folder)\n"
                 "from its initial state to its final time and compares the apex height\n"
                 "com/apex_height(tf) with the solution's (m). Exit codes: 0 done, 2 bad input,\n"
                 "3 the integration failed.\n";
    return a.size() == 1 ? kExitOk : kExitInput;
  }
  RegistrySet reg;
  registerAll(reg);
  const tasks::JumpResimulation r = tasks::resimulateJump(a[0], reg);
  std::printf("%s: tf %.4f s, apex %.4f m (solution) vs %.4f m (re-simulation): difference "
              "%+.4f m; largest coordinate difference %.4g (%s)%s%s\n",
              a[0].c_str(), r.final_time, r.apex_solution, r.apex_resimulated, r.apex_difference,
              r.max_coordinate_difference, r.worst_coordinate.c_str(),
              r.completed ? "" : "; FAILED: ", r.failure.c_str());
  return r.completed ? kExitOk : 3;
}

}  // namespace

int cmdJump(const Args& args) {
  static const char* usage =
      "usage: dynopt jump guess TASK.yaml -o GUESS.sto   (dynopt jump guess --help)\n"
      "       dynopt jump resimulate DIR                  (dynopt jump resimulate --help)\n";
  if (args.empty() || args[0] == "-h" || args[0] == "--help") {
    std::cout << usage;
    return args.empty() ? kExitInput : kExitOk;
  }
  const Args rest(args.begin() + 1, args.end());
  if (args[0] == "guess") return guessCommand(rest);
  if (args[0] == "resimulate") return resimulateCommand(rest);
  throw InputError("jump: unknown subcommand '" + args[0] + "' (dynopt jump --help)");
}

}  // namespace dynopt::app
