#pragma once
/// \file commands.hpp
/// The subcommands of the `dynopt` tool, one file each (app/cmd_<name>.cpp), called by main.cpp
/// with the arguments after the command name. They parse their options, call the libraries'
/// typed functions and print; each returns the exit code (0 done, 3 the solver or the
/// integration did not finish) or throws InputError / ConfigError, which main turns into one
/// message and exit 2.
#include <string>
#include <vector>

namespace dynopt::app {

constexpr int kExitOk = 0;
constexpr int kExitInternal = 1;
constexpr int kExitInput = 2;

using Args = std::vector<std::string>;

int cmdRun(const Args& args);        ///< `dynopt run TASK.yaml ...` (cmd_run.cpp)
int cmdCheck(const Args& args);      ///< `dynopt check TASK|MODEL|SWEEP.yaml ...` (cmd_check.cpp)
int cmdDescribe(const Args& args);   ///< `dynopt describe [NAME]` (cmd_describe.cpp)
/// `dynopt sweep SWEEP.yaml ...` (cmd_sweep.cpp); `argv` after the command, `program` = argv[0]
int cmdSweep(int argc, char** argv, const char* program);
int cmdSimulate(const Args& args);   ///< `dynopt simulate MODEL.yaml ...` (cmd_simulate.cpp)
int cmdImportOsim(const Args& args); ///< `dynopt import-osim IN.osim ...` (cmd_import_osim.cpp)
int cmdSpeech(const Args& args);     ///< `dynopt speech metrics|cache-paths ...` (cmd_speech.cpp)
int cmdReport(const Args& args);     ///< `dynopt report DIR [-o FILE]` (cmd_report.cpp)
int cmdJump(const Args& args);       ///< `dynopt jump guess|metrics ...` (cmd_jump.cpp)
int cmdModel(const Args& args);      ///< `dynopt model fit-paths MODEL.yaml...` (cmd_model.cpp)
/// `dynopt model equilibrium MODEL.yaml ...` (cmd_model_equilibrium.cpp); args after the word
int cmdModelEquilibrium(const Args& args);
int cmdWalk(const Args& args);       ///< `dynopt walk metrics|template ...` (cmd_walk.cpp)

/// Ctrl-C: the first stops the solver (or the simulation) after the current iteration (step),
/// the second aborts at once (interrupt.cpp).
void installInterruptHandler();

}  // namespace dynopt::app
