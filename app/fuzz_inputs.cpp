#include "app/fuzz_inputs.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include "app/register_all.hpp"
#include "bodies/models/model_file.hpp"
#include "bodies/models/model_summary.hpp"
#include "bodies/models/osim_import.hpp"
#include "engine/config/registry.hpp"
#include "engine/config/task_config.hpp"
#include "engine/core/error.hpp"
#include "engine/io/read_root.hpp"
#include "engine/io/table_io.hpp"
#include "engine/study/study.hpp"
#include "engine/sweep/sweep.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"

namespace dynopt::app {

namespace fs = std::filesystem;

namespace {

/// Empties `dir` (creating it when missing).
void resetDir(const fs::path& dir) {
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
}

fs::path writeFile(const fs::path& dir, const std::string& name, std::string_view text) {
  const fs::path p = dir / name;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  std::ofstream out(p, std::ios::binary);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  return p;
}

/// A relative name below the folder: letters, digits, `_`, `-`, `.` and `/`, no empty, `.` or
/// `..` segment, at most 3 levels and 80 characters.
bool safeRelativeName(std::string_view n) {
  if (n.empty() || n.size() > 80) return false;
  for (const char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
          c == '/'))
      return false;
  int levels = 0;
  size_t pos = 0;
  while (pos <= n.size()) {
    size_t end = n.find('/', pos);
    if (end == std::string_view::npos) end = n.size();
    const std::string_view seg = n.substr(pos, end - pos);
    if (seg.empty() || seg == "." || seg == ".." || ++levels > 3) return false;
    pos = end + 1;
  }
  return true;
}

/// The registries of every module, built once (registration is pure and costs ~ms).
const RegistrySet& registries() {
  static const RegistrySet* const reg = [] {
    auto* r = new RegistrySet;  // lives as long as the process (no destruction order issue)
    registerAll(*r);
    return r;
  }();
  return *reg;
}

/// The largest mesh a fuzzed task is built with (5 times the largest shipped task's 100).
/// Building the transcription and evaluating the guess on it is work in proportion to the mesh
/// asked for, not a hang: the Goddard rocket at 3 937 Hermite-Simpson intervals (a fuzzed input)
/// took 2.3 s under the fuzz build's ASan at -O1 and 0.08 s of CPU in the Release `dynopt check`.
constexpr double kMaxBuiltIntervals = 500;

/// `task`: the task text, `%%file NAME` fragments and `%%set` overrides (fuzz_inputs.hpp).
void feedTask(std::string_view data, const fs::path& dir) {
  std::string current = "task.yaml";
  std::string text;
  std::vector<std::string> sets;
  std::vector<std::string> written;
  auto flush = [&] {
    // a repeated name keeps its first text (the task file itself cannot be replaced)
    for (const auto& w : written)
      if (w == current) return;
    writeFile(dir, current, text);
    written.push_back(current);
  };
  size_t pos = 0;
  while (pos <= data.size()) {
    size_t end = data.find('\n', pos);
    if (end == std::string_view::npos) end = data.size();
    const std::string_view line = data.substr(pos, end - pos);
    if (line.starts_with("%%file ")) {
      flush();
      text.clear();
      const std::string_view name = line.substr(7);
      current = safeRelativeName(name) ? std::string(name) : std::string("fragment.yaml");
    } else if (line.starts_with("%%set ")) {
      sets.emplace_back(line.substr(6));
    } else {
      text.append(line);
      if (end < data.size()) text.push_back('\n');
    }
    if (end == data.size()) break;
    pos = end + 1;
  }
  flush();
  const LoadedTask task = loadTask(dir / "task.yaml", sets, registries());
  // building is linear in the mesh: a task asking for more intervals than kMaxBuiltIntervals is
  // read and checked, not built (fuzz_inputs.hpp)
  const ConfigNode transcription = ComponentIo::write(task.config.transcription);
  if (const ConfigNode* n = transcription.find("intervals"); n && n->isScalar()) {
    char* end = nullptr;
    const double intervals = std::strtod(n->scalar().c_str(), &end);
    if (end != n->scalar().c_str() && intervals > kMaxBuiltIntervals) return;
  }
  Study study(task, registries());
  (void)study.describe();
  (void)study.guessViolations();
}

void feedModel(std::string_view data, const fs::path& dir) {
  const fs::path file = writeFile(dir, "model.yaml", data);
  bodies::ModelLoadOptions lo;
  lo.fit_paths = false;
  const bodies::ModelDescription model = bodies::loadModelFile(file.string(), lo);
  (void)bodies::modelSummary(model);
  (void)tasks::muscleRegionSummary(model);
}

void feedOsim(std::string_view data, const fs::path& dir) {
  const fs::path file = writeFile(dir, "model.osim", data);
  const bodies::OsimImportResult r = bodies::importOsimWithWarnings(file.string());
  (void)bodies::modelSummary(r.model);
}

void feedGuess(std::string_view data, const fs::path& dir) {
  // the name decides nothing (readTable detects .sto by its endheader line); keep both kinds
  const bool sto = data.find("endheader") != std::string_view::npos;
  const fs::path file = writeFile(dir, sto ? "guess.sto" : "guess.csv", data);
  const Table t = readTable(file);
  std::vector<std::string> states, controls;
  for (size_t c = 1; c < t.columns.size(); ++c) (c % 2 ? states : controls).push_back(t.columns[c]);
  const Trajectory tr = trajectoryFromTables({t}, states, controls);
  if (tr.size() == 0) return;
  const double t0 = tr.time.front(), t1 = tr.time.back();
  for (int k = 0; k <= 8; ++k) {
    const double at = t0 + (t1 - t0) * (k - 1) / 6.0;  // also just outside [t0, t1]
    for (int i = 0; i < static_cast<int>(tr.state_names.size()); ++i) (void)tr.stateAt(i, at);
    for (int j = 0; j < static_cast<int>(tr.control_names.size()); ++j)
      (void)tr.controlAt(j, at);
  }
}

/// The task a fuzzed sweep file may name (`task: task.yaml`).
const char* const kSweepTask =
    "name: di\n"
    "plant: { type: double_integrator }\n"
    "problem:\n"
    "  time: { initial: 0.0, final: 1.0 }\n"
    "  initial: { x: 0, v: 0 }\n"
    "  final: { x: 1, v: 0 }\n"
    "  costs: [{ type: control_effort }]\n"
    "transcription: { type: trapezoidal, intervals: 10 }\n";

void feedSweep(std::string_view data, const fs::path& dir) {
  writeFile(dir, "task.yaml", kSweepTask);
  const fs::path file = writeFile(dir, "sweep.yaml", data);
  const SweepConfig cfg = loadSweepConfig(file.string(), {});
  (void)sweepChains(cfg);
  // the corners of the grid, as `dynopt check` visits them, at most 16 (check visits all; the
  // reading of the task is the same for each)
  int visited = 0;
  for (const std::vector<int>& index : sweepCorners(cfg)) {
    if (++visited > 16) break;
    (void)loadTask(cfg.task.path, pointOverrides(cfg, index), registries());
  }
}

}  // namespace

const std::vector<std::string>& fuzzTargets() {
  static const std::vector<std::string> t = {"task", "model", "osim", "guess", "sweep"};
  return t;
}

int fuzzOne(std::string_view target, std::string_view data, const fs::path& dir,
            std::string* message) {
  if (target != "task" && target != "model" && target != "osim" && target != "guess" &&
      target != "sweep")
    throw InputError("unknown fuzz target '" + std::string(target) + "'");
  resetDir(dir);
  // every file the task, sweep, table, NLP-point and model readers open must lie in `dir`
  // (read_root.hpp)
  const ScopedReadRoot confine(dir);
  try {
    if (target == "task") feedTask(data, dir);
    if (target == "model") feedModel(data, dir);
    if (target == "osim") feedOsim(data, dir);
    if (target == "guess") feedGuess(data, dir);
    if (target == "sweep") feedSweep(data, dir);
  } catch (const InputError& e) {
    if (message) *message = e.what();
    return 2;
  }
  return 0;
}

}  // namespace dynopt::app
