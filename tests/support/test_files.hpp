#pragma once
// Temporary folders, file reading and small task runs shared by the tests.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "engine/config/config_loader.hpp"
#include "engine/config/config_node.hpp"
#include "engine/study/study.hpp"

namespace dynopt::testing {

/// A fresh folder under the system's temporary directory, removed with everything in it.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& prefix = "dynopt_test") {
    std::string t = (std::filesystem::temp_directory_path() / (prefix + "_XXXXXX")).string();
    path = mkdtemp(t.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Minimum-effort double integrator (J* = 12), trapezoidal: a run of a fraction of a second.
inline const char* kDoubleIntegratorTask = R"(name: di
plant: { type: double_integrator }
problem:
  time: { initial: 0.0, final: 1.0 }
  initial: { x: 0.0, v: 0.0 }
  final: { x: 1.0, v: 0.0 }
  costs:
    - { type: control_effort, weight: 1.0 }
transcription: { type: trapezoidal, intervals: 8 }
solver: { type: ipopt, hessian: exact, tolerance: 1.0e-8 }
)";

/// `dynopt run` of task text (as if written in dir's parent folder) into `dir`, with
/// KEY=VALUE overrides; progress lines go to `log` (dropped when null).
inline RunOutcome runTaskText(const RegistrySet& reg, const std::string& text,
                              const std::filesystem::path& dir,
                              const std::vector<std::string>& sets = {},
                              std::function<void(const std::string&)> log = nullptr) {
  const std::filesystem::path file = dir.parent_path() / "task.yaml";
  ConfigNode root = parseYaml(text, file.string());
  applyOverride(root, "output.dir=" + dir.string(), 1);
  for (size_t i = 0; i < sets.size(); ++i) applyOverride(root, sets[i], static_cast<int>(i) + 2);
  RunOptions ro;
  ro.log = log ? std::move(log) : [](const std::string&) {};
  return runTask(readTask(root, reg, file), reg, ro);
}

}  // namespace dynopt::testing
