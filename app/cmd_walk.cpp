/// \file cmd_walk.cpp
/// `dynopt walk metrics DIR...` (tasks::writeWalkMetrics, tasks/walk/walk_metrics.hpp; one
/// line per folder) and `dynopt walk template TASK.yaml -o GUESS.sto` (tasks::gaitTemplate,
/// tasks/walk/gait_template.hpp: the generated initial guess of a walk task).
#include <cstdio>
#include <iostream>
#include <sstream>

#include "app/commands.hpp"
#include "app/task_args.hpp"
#include "app/register_all.hpp"
#include "engine/config/registry.hpp"
#include "engine/config/task_config.hpp"
#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/table_io.hpp"
#include "tasks/musculoskeletal/register_musculoskeletal.hpp"
#include "tasks/walk/gait_template.hpp"
#include "tasks/walk/walk_metrics.hpp"

namespace dynopt::app {

namespace {

double number(const std::string& opt, const std::string& v) {
  if (const auto d = parseFiniteNumber(v)) return *d;
  throw InputError("walk template: " + opt + " expects a number, got '" + v + "'");
}

int cmdTemplate(const Args& args) {
  std::string task_file, out;
  std::vector<std::string> sets;
  tasks::GaitTemplateOptions o;
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw InputError("walk template: " + a + " needs a value");
      return args[++i];
    };
    if (a == "-o" || a == "--output") out = value();
    else if (a == "--speed") o.speed = number(a, value());
    else if (a == "--half-cycle") o.half_cycle = number(a, value());
    else if (a == "--rows") o.rows = static_cast<int>(number(a, value()));
    else if (a == "--support") o.support_fraction = number(a, value());
    else if (a == "--set") sets.push_back(value());
    else if (!a.empty() && a[0] == '-')
      throw InputError("walk template: unknown option '" + a + "'" +
                       didYouMean(a, {"-o", "--speed", "--half-cycle", "--rows", "--support",
                                      "--set"}));
    else if (task_file.empty()) task_file = a;
    else throw InputError("walk template: give one task file");
  }
  if (task_file.empty()) throw InputError("walk template: no task file given");
  if (out.empty()) throw InputError("walk template: give the output file with -o FILE.sto");
  RegistrySet reg;
  registerAll(reg);
  const LoadedTask task = loadTask(task_file, sets, reg);
  if (task.config.plant.type != "musculoskeletal")
    task.marks.fail("plant.type", "walk template needs a musculoskeletal plant");
  PlantContext ctx;
  ctx.marks = &task.marks;
  ctx.path = "plant";
  ctx.base_dir = std::filesystem::absolute(task_file).parent_path();
  const auto setup = tasks::buildMusculoskeletalSetup(
      task.config.plant.as<tasks::MusculoskeletalPlantConfig>(), ctx);
  const Trajectory tr = tasks::gaitTemplate(setup, o);
  std::ostringstream sto;
  writeSto(sto, fullTable(tr), task.config.name + "_template");
  writeFileAtomically(out, sto.str());
  std::printf("%s: kinematic template, %d rows over %.3f s at %.2f m/s (%s)\n", out.c_str(),
              o.rows, o.half_cycle, o.speed, task_file.c_str());
  return kExitOk;
}

}  // namespace

int cmdWalk(const Args& args) {
  static const char* usage =
      "usage: dynopt walk metrics [--no-resimulation] DIR...\n\n"
      "Post-processes walk result folders (dynopt run of a symmetric half gait cycle,\n"
      "configs/walk/*.yaml; also done after every walk run): writes DIR/walk_metrics.json\n"
      "(speed, stride length, cadence, stance fraction, metabolic rate with basal, cost of\n"
      "transport, vertical ground-force peaks and valley, knee flexion peaks, pelvis lateral\n"
      "excursion, excitation on/off intervals), DIR/gait_curves.csv (the right leg's stride\n"
      "rebuilt by the symmetry, 0-100 % from heel strike) and DIR/walk_grf.svg,\n"
      "walk_angles.svg, walk_excitations.svg. walk_metrics.json's 'resimulation' block is a\n"
      "CVODES re-simulation of the solution's excitations from its start state (the pelvis\n"
      "path's largest difference, m; --no-resimulation leaves it out).\n"
      "\n"
      "       dynopt walk template TASK.yaml -o GUESS.sto [--speed M_PER_S] [--half-cycle S]\n"
      "                            [--rows N] [--support FRACTION] [--set KEY=VALUE]...\n\n"
      "Writes a kinematic template of the task's half cycle (sinusoidal joint patterns at a\n"
      "nominal speed, default 1.3 m/s and 0.55 s; the pelvis height at which the feet carry\n"
      "FRACTION of the body weight, default 1; 0 = the lowest sphere 1 mm into the ground),\n"
      "the generated initial guess of a walk (tasks/walk/gait_template.hpp).\n"
      "Exit codes: 0 ok, 2 bad input.\n";
  if (args.empty() || args[0] == "-h" || args[0] == "--help") {
    std::cout << usage;
    return args.empty() ? kExitInput : kExitOk;
  }
  if (args[0] == "template") return cmdTemplate(args);
  if (args[0] != "metrics")
    throw InputError("walk: unknown subcommand '" + args[0] + "' (dynopt walk --help)");
  bool resimulate = true;
  std::vector<std::string> dirs;
  for (size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--no-resimulation") {
      resimulate = false;
    } else if (args[i].rfind("--", 0) == 0) {
      throw InputError("walk metrics: unknown option '" + args[i] + "' (dynopt walk --help)");
    } else {
      dirs.push_back(args[i]);
    }
  }
  if (dirs.empty()) throw InputError("walk metrics: no result folder given");
  RegistrySet reg;
  registerAll(reg);
  for (const auto& dir : dirs) {
    const nlohmann::ordered_json j = tasks::writeWalkMetrics(dir, reg, resimulate);
    std::printf("%s: %s\n", dir.c_str(), tasks::walkSummaryLine(j).c_str());
  }
  return kExitOk;
}

}  // namespace dynopt::app
