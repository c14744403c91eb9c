/// \file cmd_model_equilibrium.cpp
/// `dynopt model equilibrium MODEL.yaml [options]`: the options of the static start state
/// (tasks/musculoskeletal/equilibrium.hpp), the file written atomically and only on success.
#include <filesystem>
#include <iostream>

#include "app/commands.hpp"
#include "app/task_args.hpp"
#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "engine/io/atomic_file.hpp"
#include "tasks/musculoskeletal/equilibrium.hpp"

namespace dynopt::app {

namespace {

constexpr const char* kUsage =
    "usage: dynopt model equilibrium MODEL.yaml [--pose FILE] [--q NAME=VALUE]... [--free GLOB]...\n"
    "                                [--min-activation A] [--hold-weight W] [--reserve GLOB]...\n"
    "                                [--reserve-force F] [--reserve-weight W] [--free-weight W]\n"
    "                                [--start-activation A] [-o FRAGMENT.yaml] [--force]\n"
    "\n"
    "The static start state of a musculoskeletal task. The pose (the first row of a CSV / .sto\n"
    "file with coordinate columns, named with or without q/, and/or --q values; other\n"
    "coordinates keep the model's default) is lowered until the contacts carry the body\n"
    "weight, then the static equilibrium with free activations is solved: velocities zero,\n"
    "every generalised force balanced, every elastic tendon at its isometric equilibrium,\n"
    "minimising sum a^2 + sum_j w_j (q_j - pose_j)^2 with the activations (= excitations) in\n"
    "[A, 1].\n"
    "\n"
    "  --pose FILE          coordinate values (rad or m), first row\n"
    "  --q NAME=VALUE       one coordinate value (rad or m); overrides the file\n"
    "  --free GLOB          coordinates that may move freely (weight 1e-2 per rad^2 or m^2);\n"
    "                       default: the root joint's coordinates\n"
    "  --hold-weight W      weight of the other coordinates (per rad^2 or m^2); default 0:\n"
    "                       they are held exactly at the pose\n"
    "  --free-weight W      weight of the free coordinates (per rad^2 or m^2, default 1e-2)\n"
    "  --min-activation A   lower bound of activations and excitations (default 0.01)\n"
    "  --start-activation A activations the solve starts from (default: the lower bound)\n"
    "  --reserve GLOB       coordinates with an ideal moment actuator tau/<coordinate> (the\n"
    "                       task's plant must have the same, e.g. a trunk without muscles);\n"
    "                       cost W sum tau^2 in units of --reserve-force (N m or N, default\n"
    "                       100); --reserve-weight W (default 1)\n"
    "  -o FILE              write the fragment there (default: standard output); an existing\n"
    "                       file is kept unless --force\n"
    "\n"
    "The solve has two stages: first with a reserve on every coordinate (weight 1e5, always\n"
    "feasible), then as asked from that point.\n"
    "\n"
    "The fragment is a map {initial: {q/..., v/..., a/..., ft/...}} to include under a task's\n"
    "problem: map (problem: {include: FRAGMENT.yaml}); its header records the command and the\n"
    "ground force. Exit codes: 0 done, 2 bad input, 3 no equilibrium found.\n";

double number(const std::string& text, const std::string& option) {
  const auto v = parseFiniteNumber(text);
  if (!v) throw InputError(option + ": '" + text + "' is not a finite number");
  return *v;
}

}  // namespace

int cmdModelEquilibrium(const Args& args) {
  tasks::EquilibriumRequest req;
  std::string out_file;
  bool force = false;
  req.command_line = "dynopt model equilibrium";
  for (const auto& a : args) req.command_line += " " + a;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw InputError("equilibrium: " + a + " needs a value");
      return args[++i];
    };
    auto atLeastZero = [&](const char* option) {
      const double v = number(value(), option);
      if (v < 0.0) throw InputError(std::string("equilibrium: ") + option + " must be >= 0");
      return v;
    };
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return kExitOk;
    } else if (a == "--pose") {
      req.pose_file = value();
    } else if (a == "--q") {
      const std::string& kv = value();
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw InputError("equilibrium: --q expects NAME=VALUE, got '" + kv + "'");
      req.q.emplace_back(kv.substr(0, eq), number(kv.substr(eq + 1), "--q " + kv));
    } else if (a == "--free") {
      req.free.push_back(value());
    } else if (a == "--min-activation") {
      req.min_activation = number(value(), "--min-activation");
      if (req.min_activation < 0.0 || req.min_activation >= 1.0)
        throw InputError("equilibrium: --min-activation must be in [0, 1)");
    } else if (a == "--hold-weight") {
      req.hold_weight = atLeastZero("--hold-weight");
    } else if (a == "--reserve-weight") {
      req.reserve_weight = atLeastZero("--reserve-weight");
    } else if (a == "--free-weight") {
      req.free_weight = atLeastZero("--free-weight");
    } else if (a == "--start-activation") {
      req.start_activation = number(value(), "--start-activation");
    } else if (a == "--reserve") {
      req.reserves.push_back(value());
    } else if (a == "--reserve-force") {
      req.reserve_force = number(value(), "--reserve-force");
      if (req.reserve_force <= 0.0) throw InputError("equilibrium: --reserve-force must be > 0");
    } else if (a == "-o" || a == "--output") {
      out_file = value();
    } else if (a == "--force") {
      force = true;
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("equilibrium: unknown option '" + a + "'" +
                       didYouMean(a, {"--pose", "--q", "--free", "--min-activation",
                                      "--hold-weight", "--reserve", "--reserve-force",
                                      "--reserve-weight", "--free-weight", "--start-activation",
                                      "--output", "--force"}));
    } else if (req.model_file.empty()) {
      req.model_file = a;
    } else {
      throw InputError("equilibrium: give one model file (got '" + req.model_file + "' and '" +
                       a + "')");
    }
  }
  if (req.model_file.empty()) {
    std::cerr << kUsage;
    return kExitInput;
  }
  if (!out_file.empty() && !force && std::filesystem::exists(out_file))
    throw InputError("equilibrium: '" + out_file + "' exists (use --force to replace it)");

  const tasks::EquilibriumFragment f = tasks::solveEquilibriumFragment(req);
  std::cerr << "equilibrium: " << f.stage1 << "\n";
  if (out_file.empty()) {
    std::cout << f.text;
  } else if (f.converged) {
    writeFileAtomically(out_file, f.text);
  } else {
    // a failed solve never replaces a file (an earlier good fragment stays as it was)
    std::cerr << "equilibrium: nothing written to '" << out_file
              << "' (no equilibrium found; without -o the closest point is printed)\n";
  }
  std::cerr << "equilibrium: " << f.summary << "\n";
  return f.converged ? kExitOk : 3;
}

}  // namespace dynopt::app
