/// \file cmd_run.cpp
/// `dynopt run TASK.yaml`: solve a task and write its results folder (engine/study/study.hpp).
#include <iostream>

#include "app/commands.hpp"
#include "app/register_all.hpp"
#include "app/task_args.hpp"
#include "engine/config/registry.hpp"
#include "engine/config/task_config.hpp"
#include "engine/study/study.hpp"

namespace dynopt::app {

namespace {

const char* const kRunUsage =
    "usage: dynopt run TASK.yaml [-o DIR] [--set KEY.PATH=VALUE]... [--force]\n"
    "                  [--check-derivatives]\n"
    "\n"
    "Solves the task and writes DIR (default: output.dir of the task, else results/<name>):\n"
    "summary.json, states.csv, controls.csv, solution.sto, iterations.csv, config.resolved.yaml,\n"
    "and report.html for musculoskeletal plants (output.report: false skips it).\n"
    "\n"
    "  -o, --output DIR       results folder (must not exist unless --force)\n"
    "  --set KEY.PATH=VALUE   override a value after includes, e.g. --set "
    "solver.max_iterations=50\n"
    "                         or --set 'problem.bounds[\"u\"]=[-1, 1]' (VALUE is YAML)\n"
    "  --force                replace an existing results folder (atomically)\n"
    "  --check-derivatives    compare NLP derivatives with finite differences at the start point\n"
    "\n"
    "Ctrl-C stops after the current iteration and writes the results (status interrupted);\n"
    "a second Ctrl-C aborts. Exit codes: 0 converged, 1 internal error, 2 bad input,\n"
    "3 not converged.\n";

}  // namespace

int cmdRun(const Args& args) {
  const TaskArgs t = parseTaskArgs(args, true);
  if (t.help) {
    std::cout << kRunUsage;
    return kExitOk;
  }
  RegistrySet reg;
  registerAll(reg);
  LoadedTask task = loadTask(t.file, t.sets, reg);
  if (!t.output.empty()) {
    task.config.output.dir = t.output;
    task.marks.record("output.dir", "output", SourceMark{"-o", 1, 1}, SourceMark{"-o", 1, 1});
  }
  installInterruptHandler();
  RunOptions ro;
  ro.force = t.force;
  ro.check_derivatives = t.check_derivatives;
  const RunOutcome out = runTask(task, reg, ro);
  return out.exit_code;
}

}  // namespace dynopt::app
