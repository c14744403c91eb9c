/// \file main.cpp
/// The `dynopt` command-line tool: run, check and describe YAML tasks; sweep a task over a
/// grid; check, import, fit and simulate musculoskeletal models; write HTML reports;
/// post-process speech results. Each
/// command is its own file (app/cmd_*.cpp, commands.hpp); this file dispatches and turns
/// errors into exit codes.
///
/// Exit codes: 0 converged; 1 internal error; 2 bad input (message on stderr, nothing
/// written); 3 the solver did not converge (results still written, summary.json says
/// converged = false and why). Ctrl-C stops Ipopt after the current iteration and still writes
/// the results (status "interrupted", exit 3); a second Ctrl-C aborts at once.
#include <csignal>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "engine/config/config_node.hpp"
#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "engine/core/version.hpp"

namespace {

const char* const kUsage =
    "usage: dynopt <command> [options]\n"
    "\n"
    "commands:\n"
    "  run TASK.yaml       solve a task and write a results folder\n"
    "  check TASK.yaml     validate a task and print the problem size and variable layout\n"
    "  check MODEL.yaml    read a model file and print its summary (counts, mass, path fits)\n"
    "  describe [NAME]     list registered components and their fields (NAME: a type such as\n"
    "                      control_effort, a kind such as cost, or 'task' for the file layout)\n"
    "  sweep SWEEP.yaml    solve a task over a grid of --set values in parallel processes\n"
    "  simulate MODEL.yaml forward-simulate a model with given excitations (CVODES)\n"
    "  import-osim IN.osim convert an OpenSim model to a dynopt model file\n"
    "  model fit-paths M   fit a model file's stale path surrogates and store them in it\n"
    "  model equilibrium M static start state of a pose (minimal activations), a task fragment\n"
    "  speech metrics DIR  post-process jaw-cycle results (speech_metrics.json, speech/README.md)\n"
    "  jump guess TASK     first guess of a jump task by forward simulation (.sto)\n"
    "  jump metrics DIR    jump height, take-off, ground forces, onsets (jump_metrics.json)\n"
    "  walk metrics DIR    post-process walk results (walk_metrics.json, gait_curves.csv)\n"
    "  walk template TASK  kinematic template of a walk's half cycle (its initial guess)\n"
    "  report DIR          write DIR/report.html: summary, plots, animation (run or sweep folder)\n"
    "\n"
    "options:\n"
    "  -h, --help          help (also after a command: dynopt run --help)\n"
    "  --version           print the version\n"
    "\n"
    "exit codes: 0 converged, 1 internal error, 2 bad input, 3 solver did not converge\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace dynopt::app;
  // A file-size limit (ulimit -f) or quota then makes write(2) fail with EFBIG, which the
  // writers report and clean up after (no half-written temporary folder), instead of SIGXFSZ
  // killing the process mid-write.
  std::signal(SIGXFSZ, SIG_IGN);
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty()) {
      std::cerr << kUsage;
      return kExitInput;
    }
    const std::string cmd = args.front();
    const Args rest(args.begin() + 1, args.end());
    if (cmd == "-h" || cmd == "--help" || cmd == "help") {
      std::cout << kUsage;
      return kExitOk;
    }
    if (cmd == "--version" || cmd == "-V") {
      std::cout << "dynopt " << dynopt::dynoptVersion() << "\n";
      return kExitOk;
    }
    if (cmd == "run") return cmdRun(rest);
    if (cmd == "check") return cmdCheck(rest);
    if (cmd == "describe") return cmdDescribe(rest);
    if (cmd == "report") return cmdReport(rest);
    if (cmd == "model") return cmdModel(rest);
    if (cmd == "import-osim") return cmdImportOsim(rest);
    if (cmd == "speech") return cmdSpeech(rest);
    if (cmd == "jump") return cmdJump(rest);
    if (cmd == "walk") return cmdWalk(rest);
    if (cmd == "simulate") return cmdSimulate(rest);
    if (cmd == "sweep") return cmdSweep(argc - 2, argv + 2, argv[0]);
    throw dynopt::InputError("unknown command '" + cmd + "'" +
                             dynopt::didYouMean(cmd, {"run", "check", "describe", "sweep",
                                                      "simulate", "import-osim", "speech",
                                                      "jump", "report", "model", "walk"}) +
                             " (dynopt --help lists the commands)");
  } catch (const dynopt::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return kExitInput;
  } catch (const dynopt::InputError& e) {
    std::cerr << "dynopt: error: " << e.what() << "\n";
    return kExitInput;
  } catch (const std::exception& e) {
    std::cerr << "dynopt: internal error: " << e.what() << "\n";
    return kExitInternal;
  } catch (...) {
    std::cerr << "dynopt: internal error (unknown exception)\n";
    return kExitInternal;
  }
}
