/// \file cmd_simulate.cpp
/// `dynopt simulate MODEL.yaml (--controls FILE | --constant VALUE) --duration T [-o DIR]
/// [--initial FILE] [--on-ground] [--step DT] [--rtol R] [--atol A] [--force]`: the options of
/// tasks::simulateModelFile (tasks/musculoskeletal/simulate.hpp). Exit 0 done, 3 the integration
/// failed or was interrupted (the rows up to there are written); bad input throws InputError
/// (nothing written).
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/commands.hpp"
#include "app/task_args.hpp"
#include "engine/config/config_io.hpp"
#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "tasks/musculoskeletal/simulate.hpp"

namespace dynopt::app {

namespace {

const char* const kUsage =
    "usage: dynopt simulate MODEL.yaml (--controls FILE.csv|.sto | --constant VALUE)\n"
    "                       --duration T [-o DIR] [--initial FILE] [--on-ground]\n"
    "                       [--step DT] [--rtol R] [--atol A] [--force]\n"
    "\n"
    "Forward simulation of the musculoskeletal model with CVODES (BDF, analytic Jacobian).\n"
    "Excitations are constant (--constant, in [0, 1]) or read from a CSV / .sto file with a\n"
    "time column and one column per muscle (e/<muscle>, <muscle> or /forceset/<muscle>),\n"
    "interpolated linearly and held at the file's ends. The motion starts from the model's\n"
    "default pose at rest, activations equal to the first excitations, tendon forces at\n"
    "their isometric equilibrium; --initial FILE overrides the states named in its first\n"
    "row (columns q/<coordinate>, v/..., a/<muscle>, ft/...).\n"
    "\n"
    "  --duration T       simulated time, s\n"
    "  --on-ground        move the starting pose (the default, or --initial's) along its\n"
    "                     vertical coordinate (e.g. pelvis_ty) until the contacts carry\n"
    "                     the body weight, and say how far it moved\n"
    "  --step DT          output interval, s (default 0.005)\n"
    "  --rtol, --atol     CVODES tolerances (default 1e-6, 1e-8 in state units)\n"
    "  -o, --output DIR   results folder (default results/simulate_<model file name>)\n"
    "  --force            replace an existing results folder (atomically)\n"
    "\n"
    "Writes states.csv, controls.csv, solution.sto, grf.csv (N), muscle_forces.csv (N),\n"
    "summary.json and config.resolved.yaml (the settings). Progress goes to stderr.\n"
    "Exit codes: 0 done, 2 bad input (nothing written), 3 the integration failed (the rows\n"
    "up to the failure are written).\n";

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

double number(const std::string& opt, const std::string& text) {
  if (const auto v = parseFiniteNumber(text)) return *v;
  throw InputError("option " + opt + ": '" + text + "' is not a number");
}

}  // namespace

int cmdSimulate(const Args& a) {
  installInterruptHandler();
  tasks::SimulationRequest q;
  std::optional<double> duration;
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string& s = a[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= a.size()) throw InputError("option " + s + " needs a value");
      return a[++i];
    };
    if (s == "-h" || s == "--help") {
      std::cout << kUsage;
      return kExitOk;
    } else if (s == "--controls") {
      q.controls_file = value();
    } else if (s == "--constant") {
      q.constant = number(s, value());
    } else if (s == "--duration") {
      duration = number(s, value());
    } else if (s == "-o" || s == "--output") {
      q.out_dir = value();
    } else if (s == "--initial") {
      q.initial_file = value();
    } else if (s == "--step") {
      q.output_step = number(s, value());
    } else if (s == "--rtol") {
      q.cvodes.rtol = number(s, value());
    } else if (s == "--atol") {
      q.cvodes.atol = number(s, value());
    } else if (s == "--force") {
      q.force = true;
    } else if (s == "--on-ground") {
      q.on_ground = true;
    } else if (!s.empty() && s[0] == '-') {
      throw InputError("unknown option '" + s + "'" +
                       didYouMean(s, {"--controls", "--constant", "--duration", "--output",
                                      "--initial", "--step", "--rtol", "--atol", "--force",
                                      "--on-ground", "--help"}) +
                       " (dynopt simulate --help)");
    } else if (q.model_file.empty()) {
      q.model_file = s;
    } else {
      throw InputError("unexpected argument '" + s + "' (one model file only)");
    }
  }
  if (q.model_file.empty()) throw InputError("missing the model file (MODEL.yaml)");
  if (q.controls_file.empty() == !q.constant.has_value())
    throw InputError(q.constant ? "give either --controls or --constant, not both"
                                : "give the excitations: --controls FILE or --constant VALUE");
  if (!duration) throw InputError("missing --duration T (s)");
  if (!(*duration > 0.0)) throw InputError("--duration must be positive");
  if (!(q.output_step > 0.0)) throw InputError("--step must be positive");
  if (!(q.cvodes.rtol > 0.0) || !(q.cvodes.atol > 0.0))
    throw InputError("--rtol and --atol must be positive");
  if (q.constant && !(*q.constant >= 0.0 && *q.constant <= 1.0))
    throw InputError("--constant " + formatNumber(*q.constant) + " is outside [0, 1]");
  q.duration = *duration;

  const tasks::SimulationRun run =
      tasks::simulateModelFile(q, [](const std::string& l) { std::cerr << l << "\n"; });
  const tasks::SimulationResult& r = run.result;
  if (r.interrupted) {
    std::cerr << "dynopt: simulation interrupted at t = " << formatNumber(r.failed_at)
              << " s; wrote the rows up to there to " << run.dir << "\n";
    return 3;
  }
  if (!r.completed) {
    std::cerr << "dynopt: simulation failed at t = " << formatNumber(r.failed_at)
              << " s: " << r.failure << "\nwrote the rows up to there to " << run.dir << "\n";
    return 3;
  }
  std::cerr << "simulate: done in " << fmt("%.2f", r.seconds) << " s (" << r.steps
            << " steps); wrote " << run.dir << "\n";
  return kExitOk;
}

}  // namespace dynopt::app
