/// \file cmd_check.cpp
/// `dynopt check FILE`: a task (built, described, optionally derivative-checked), a model file
/// (read strictly and summarised) or a sweep file (its task built at every corner of the grid).
/// Writes nothing.
#include <cstddef>
#include <fstream>
#include <iostream>

#include "app/commands.hpp"
#include "app/register_all.hpp"
#include "app/task_args.hpp"
#include "bodies/models/model_file.hpp"
#include "bodies/models/model_summary.hpp"
#include "engine/config/registry.hpp"
#include "engine/config/task_config.hpp"
#include "engine/core/error.hpp"
#include "engine/study/study.hpp"
#include "engine/sweep/sweep.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"

namespace dynopt::app {

namespace {

const char* const kCheckUsage =
    "usage: dynopt check TASK.yaml [--set KEY.PATH=VALUE]... [--check-derivatives]\n"
    "       dynopt check MODEL.yaml\n"
    "       dynopt check SWEEP.yaml [--set KEY.PATH=VALUE]...\n"
    "\n"
    "Reads the task strictly, builds plant, problem, transcription and initial guess, and prints\n"
    "the variables with their bounds, the costs and constraints and the NLP size. Writes nothing.\n"
    "A model file (top-level key 'bodies') is read strictly instead and summarised: bodies,\n"
    "coordinates, muscles (per side and region), contacts, total mass and the path surrogates'\n"
    "fit errors (without refitting them).\n"
    "A sweep file (top-level key 'task' or 'axes') is read strictly and its task is built at\n"
    "every corner of the grid with the overrides those points would get (--set adds overrides\n"
    "for every point, as with dynopt sweep).\n"
    "Exit codes: 0 valid, 2 bad input.\n";

/// `dynopt check MODEL.yaml`: strict read (no path fitting) and the model summary.
int checkModel(const TaskArgs& t) {
  if (!t.sets.empty() || t.check_derivatives)
    throw InputError(t.file + " is a model file: --set and --check-derivatives apply to tasks");
  bodies::ModelLoadOptions lo;
  lo.fit_paths = false;
  const bodies::ModelDescription model = bodies::loadModelFile(t.file, lo);
  std::cout << bodies::modelSummary(model);
  const std::string regions = tasks::muscleRegionSummary(model);
  if (!regions.empty()) std::cout << "  muscle regions: " << regions << "\n";
  std::cout << "ok: " << t.file << " is a valid model file\n";
  return kExitOk;
}

/// True when the file's top level has a `task:` or `axes:` key (a sweep file,
/// engine/sweep/sweep.hpp; task files have neither).
bool isSweepFile(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("axes:", 0) == 0 || line.rfind("task:", 0) == 0) return true;
  return false;
}

/// `dynopt check SWEEP.yaml`: the sweep file strictly, then the task at every corner of the
/// grid (first and last value of each axis) with the overrides that point's run would get.
int checkSweep(const TaskArgs& t) {
  if (t.check_derivatives)
    throw InputError(t.file + " is a sweep file: --check-derivatives applies to tasks");
  const SweepConfig cfg = loadSweepConfig(t.file, t.sets);
  RegistrySet reg;
  registerAll(reg);
  const size_t na = cfg.axes.size();
  size_t points = 1;
  for (const auto& a : cfg.axes) points *= a.values.size();
  std::cout << "sweep: " << t.file << "\n  task: " << cfg.task.path << "\n  points: " << points
            << " (" << na << " axes)\n";
  for (const auto& a : cfg.axes)
    std::cout << "  axis " << a.key << (a.reciprocal ? " (reciprocal)" : "") << ": "
              << a.values.size() << " values, " << a.values.front() << " .. " << a.values.back()
              << "\n";
  int checked = 0;
  for (const std::vector<int>& index : sweepCorners(cfg)) {
    const LoadedTask task = loadTask(cfg.task.path, pointOverrides(cfg, index), reg);
    Study study(task, reg);  // builds plant, problem and transcription
    ++checked;
  }
  std::cout << "  task checked at " << checked << " corner point(s) of the grid\n";
  std::cout << "ok: " << t.file << " is a valid sweep\n";
  return kExitOk;
}

}  // namespace

int cmdCheck(const Args& args) {
  const TaskArgs t = parseTaskArgs(args, false);
  if (t.help) {
    std::cout << kCheckUsage;
    return kExitOk;
  }
  if (tasks::isModelFile(t.file)) return checkModel(t);
  if (isSweepFile(t.file)) return checkSweep(t);
  RegistrySet reg;
  registerAll(reg);
  const LoadedTask task = loadTask(t.file, t.sets, reg);
  Study study(task, reg);
  std::cout << study.describe();
  std::cout << study.guessViolations();
  if (t.check_derivatives) {
    const auto r = study.checkDerivatives();
    std::cout << "derivative check: max relative error " << r.max_error << " over "
              << r.checked << " entries (" << (r.ok(1e-6) ? "ok" : "exceeds 1e-6: ")
              << (r.ok(1e-6) ? "" : r.verdict(1e-6)) << ")\n";
  }
  std::cout << "ok: " << t.file << " is a valid task\n";
  return kExitOk;
}

}  // namespace dynopt::app
