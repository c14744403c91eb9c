/// \file main.cpp
/// The `dynopt` command-line tool: run, check and describe YAML tasks; check, import and
/// simulate musculoskeletal models.
///
/// Exit codes: 0 converged; 1 internal error; 2 bad input (message on stderr, nothing
/// written); 3 the solver did not converge (results still written, summary.json says
/// converged = false and why). Ctrl-C stops Ipopt after the current iteration and still writes
/// the results (status "interrupted", exit 3); a second Ctrl-C aborts at once.
#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "engine/config/task_config.hpp"
#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "engine/core/version.hpp"
#include "engine/solver/ipopt_solver.hpp"
#include "engine/study/study.hpp"
#include "engine/sweep/sweep.hpp"
#include "bodies/models/model_file.hpp"
#include "bodies/models/model_summary.hpp"
#include "bodies/models/osim_import.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"
#include "tasks/musculoskeletal/simulate.hpp"
#include "speech/jaw/speech_metrics.hpp"
#include "tasks/register/register_all.hpp"
#include "app/model_command.hpp"
#include "app/report_command.hpp"

namespace {

using dynopt::InputError;

constexpr int kExitOk = 0;
constexpr int kExitInternal = 1;
constexpr int kExitInput = 2;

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
    "  report DIR          write DIR/report.html: summary, plots, animation (run or sweep folder)\n"
    "\n"
    "options:\n"
    "  -h, --help          help (also after a command: dynopt run --help)\n"
    "  --version           print the version\n"
    "\n"
    "exit codes: 0 converged, 1 internal error, 2 bad input, 3 solver did not converge\n";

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

const char* const kDescribeUsage =
    "usage: dynopt describe [NAME]\n"
    "\n"
    "Without NAME: the task file layout and every registered component with its fields (key,\n"
    "type, unit, default, meaning). NAME may be 'task', a kind (plant, cost, path_constraint,\n"
    "endpoint_constraint, point_constraint, transcription, solver) or a type name (e.g.\n"
    "control_effort).\n";

extern "C" void onInterrupt(int) {
  if (dynopt::stopRequested().exchange(true)) {
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
    return;
  }
  static const char msg[] =
      "\ndynopt: interrupted: stopping after the current iteration (Ctrl-C again aborts)\n";
  const ssize_t ignored = ::write(2, msg, sizeof msg - 1);
  (void)ignored;
}

void installInterruptHandler() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = onInterrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
}

struct TaskArgs {
  std::string file;
  std::string output;
  std::vector<std::string> sets;
  bool force = false;
  bool check_derivatives = false;
  bool help = false;
};

/// Parses the options of run / check; throws InputError on misuse.
TaskArgs parseTaskArgs(const std::vector<std::string>& a, bool allow_run_options) {
  TaskArgs t;
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string& s = a[i];
    auto value = [&](const std::string& opt) -> std::string {
      if (i + 1 >= a.size()) throw InputError("option " + opt + " needs a value");
      return a[++i];
    };
    if (s == "-h" || s == "--help") {
      t.help = true;
    } else if (s == "--set") {
      t.sets.push_back(value(s));
    } else if (s.rfind("--set=", 0) == 0) {
      t.sets.push_back(s.substr(6));
    } else if (s == "--check-derivatives") {
      t.check_derivatives = true;
    } else if (allow_run_options && (s == "-o" || s == "--output")) {
      t.output = value(s);
    } else if (allow_run_options && s.rfind("--output=", 0) == 0) {
      t.output = s.substr(9);
    } else if (allow_run_options && s == "--force") {
      t.force = true;
    } else if (!s.empty() && s[0] == '-' && s != "-") {
      std::vector<std::string> opts = {"--set", "--check-derivatives", "--help"};
      if (allow_run_options) opts.insert(opts.end(), {"--output", "--force"});
      throw InputError("unknown option '" + s + "'" + dynopt::didYouMean(s, opts));
    } else if (t.file.empty()) {
      t.file = s;
    } else {
      throw InputError("unexpected argument '" + s + "' (one task file only)");
    }
  }
  if (!t.help && t.file.empty()) throw InputError("missing the task file (TASK.yaml)");
  return t;
}

int cmdRun(const std::vector<std::string>& args) {
  const TaskArgs t = parseTaskArgs(args, true);
  if (t.help) {
    std::cout << kRunUsage;
    return kExitOk;
  }
  dynopt::RegistrySet reg;
  dynopt::registerAll(reg);
  dynopt::LoadedTask task = dynopt::loadTask(t.file, t.sets, reg);
  if (!t.output.empty()) {
    task.config.output.dir = t.output;
    task.marks.record("output.dir", "output", dynopt::SourceMark{"-o", 1, 1},
                      dynopt::SourceMark{"-o", 1, 1});
  }
  installInterruptHandler();
  dynopt::RunOptions ro;
  ro.force = t.force;
  ro.check_derivatives = t.check_derivatives;
  const dynopt::RunOutcome out = dynopt::runTask(task, reg, ro);
  return out.exit_code;
}

/// `dynopt check MODEL.yaml`: strict read (no path fitting) and the model summary.
int checkModel(const TaskArgs& t) {
  if (!t.sets.empty() || t.check_derivatives)
    throw InputError(t.file + " is a model file: --set and --check-derivatives apply to tasks");
  dynopt::bodies::ModelLoadOptions lo;
  lo.fit_paths = false;
  const dynopt::bodies::ModelDescription model = dynopt::bodies::loadModelFile(t.file, lo);
  std::cout << dynopt::bodies::modelSummary(model);
  const std::string regions = dynopt::tasks::muscleRegionSummary(model);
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
  const dynopt::SweepConfig cfg = dynopt::loadSweepConfig(t.file, t.sets);
  dynopt::RegistrySet reg;
  dynopt::registerAll(reg);
  const size_t na = cfg.axes.size();
  size_t points = 1;
  for (const auto& a : cfg.axes) points *= a.values.size();
  std::cout << "sweep: " << t.file << "\n  task: " << cfg.task << "\n  points: " << points
            << " (" << na << " axes)\n";
  for (const auto& a : cfg.axes)
    std::cout << "  axis " << a.key << (a.reciprocal ? " (reciprocal)" : "") << ": "
              << a.values.size() << " values, " << a.values.front() << " .. " << a.values.back()
              << "\n";
  int checked = 0;
  for (size_t corner = 0; corner < (size_t{1} << na); ++corner) {
    std::vector<int> index(na);
    bool duplicate = false;
    for (size_t a = 0; a < na; ++a) {
      const bool last = (corner >> a) & 1u;
      if (last && cfg.axes[a].values.size() == 1) duplicate = true;
      index[a] = last ? static_cast<int>(cfg.axes[a].values.size()) - 1 : 0;
    }
    if (duplicate) continue;
    const dynopt::LoadedTask task = dynopt::loadTask(cfg.task, pointOverrides(cfg, index), reg);
    dynopt::Study study(task, reg);  // builds plant, problem and transcription
    ++checked;
  }
  std::cout << "  task checked at " << checked << " corner point(s) of the grid\n";
  std::cout << "ok: " << t.file << " is a valid sweep\n";
  return kExitOk;
}

int cmdCheck(const std::vector<std::string>& args) {
  const TaskArgs t = parseTaskArgs(args, false);
  if (t.help) {
    std::cout << kCheckUsage;
    return kExitOk;
  }
  if (dynopt::tasks::isModelFile(t.file)) return checkModel(t);
  if (isSweepFile(t.file)) return checkSweep(t);
  dynopt::RegistrySet reg;
  dynopt::registerAll(reg);
  const dynopt::LoadedTask task = dynopt::loadTask(t.file, t.sets, reg);
  dynopt::Study study(task, reg);
  std::cout << study.describe();
  std::cout << study.guessViolations();
  if (t.check_derivatives) {
    const auto r = study.checkDerivatives();
    std::cout << "derivative check: max relative error " << r.max_error << " ("
              << (r.ok(1e-6) ? "ok" : "exceeds 1e-6") << ")\n";
  }
  std::cout << "ok: " << t.file << " is a valid task\n";
  return kExitOk;
}

void describeRegistry(const dynopt::RegistryBase& r, const dynopt::RegistrySet& reg,
                      const std::string& only = "") {
  for (const auto& type : r.types()) {
    if (!only.empty() && type != only) continue;
    std::cout << "  " << r.kind() << " " << type;
    const auto al = r.aliases(type);
    if (!al.empty()) {
      std::cout << " (alias";
      for (const auto& a : al) std::cout << " " << a;
      std::cout << ")";
    }
    std::cout << ": " << r.summary(type) << "\n";
    const auto rows = r.schema(type, &reg);
    if (rows.empty())
      std::cout << "      (no fields besides type)\n";
    else
      std::cout << dynopt::renderSchema(rows, 6);
  }
}

int cmdDescribe(const std::vector<std::string>& args) {
  std::string name;
  for (const auto& a : args) {
    if (a == "-h" || a == "--help") {
      std::cout << kDescribeUsage;
      return kExitOk;
    }
    if (!a.empty() && a[0] == '-') throw InputError("unknown option '" + a + "'");
    if (!name.empty()) throw InputError("describe takes at most one name");
    name = a;
  }
  dynopt::RegistrySet reg;
  dynopt::registerAll(reg);
  const std::string header = "(columns: key, type, unit, default, meaning, checks)\n";
  if (name.empty() || name == "task") {
    std::cout << "Task file layout " << header;
    std::cout << dynopt::renderSchema(dynopt::taskSchema(reg), 2);
    if (name == "task") return kExitOk;
    std::cout << "\nRegistered components " << header;
    for (const auto* r : reg.all()) {
      std::cout << "\n" << r->kind() << " types:\n";
      describeRegistry(*r, reg);
    }
    return kExitOk;
  }
  if (const auto* r = reg.findKind(name)) {
    std::cout << r->kind() << " types " << header;
    describeRegistry(*r, reg);
    return kExitOk;
  }
  bool found = false;
  std::vector<std::string> all = {"task"};
  for (const auto* r : reg.all()) {
    all.push_back(r->kind());
    for (const auto& t : r->types()) all.push_back(t);
    const std::string c = r->canonical(name);
    if (c.empty()) continue;
    if (!found) std::cout << header;
    found = true;
    describeRegistry(*r, reg, c);
  }
  if (!found)
    throw InputError("nothing registered under the name '" + name + "'" +
                     dynopt::didYouMean(name, all) + " (dynopt describe lists everything)");
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty()) {
      std::cerr << kUsage;
      return kExitInput;
    }
    const std::string cmd = args.front();
    const std::vector<std::string> rest(args.begin() + 1, args.end());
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
    if (cmd == "report") return dynopt::app::reportMain(rest);
    if (cmd == "model") return dynopt::app::modelMain(rest);
    if (cmd == "import-osim") return dynopt::bodies::importOsimMain(argc, argv);
    if (cmd == "speech") {
      dynopt::RegistrySet reg;
      dynopt::registerAll(reg);
      return dynopt::speech::speechMain(rest, reg);
    }
    if (cmd == "simulate") {
      installInterruptHandler();
      return dynopt::tasks::simulateMain(rest);
    }
    if (cmd == "sweep") {
      std::error_code ec;
      const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
      return dynopt::sweepMain(argc - 2, argv + 2, ec ? std::string(argv[0]) : self.string());
    }
    throw InputError("unknown command '" + cmd + "'" +
                     dynopt::didYouMean(cmd, {"run", "check", "describe", "sweep", "simulate",
                                              "import-osim", "speech", "report", "model"}) +
                     " (dynopt --help lists the commands)");
  } catch (const dynopt::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return kExitInput;
  } catch (const InputError& e) {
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
