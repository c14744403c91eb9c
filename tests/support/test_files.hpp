#pragma once
/// \file test_files.hpp
/// Temporary folders, file reading and small task runs shared by the tests: a fresh folder per
/// test (removed afterwards unless the test failed, so that its files can be looked at), the
/// minimum-effort double integrator as a task file (rest to rest over 1 m in 1 s, J* = 12),
/// and a `dynopt run` of task text.
#include <gtest/gtest.h>
#include <stdlib.h>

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

/// A fresh folder under the system's temporary directory.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "dynopt_test") {
    std::string t = (std::filesystem::temp_directory_path() / (prefix + "_XXXXXX")).string();
    path = mkdtemp(t.data());
  }
  ~TempDir() {
    std::error_code ec;
    if (!::testing::Test::HasFailure()) std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  /// Writes `text` to `name` below the folder (creating sub-folders); returns its path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = path / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }
  std::filesystem::path path;
};

/// The whole content of a file ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The double-integrator task: name, plant and problem (lines 1-8), then `tail` (the
/// transcription, solver and output lines of the caller).
inline std::string doubleIntegratorTask(const std::string& tail) {
  return "name: di\n"
         "plant: { type: double_integrator }\n"
         "problem:\n"
         "  time: { initial: 0.0, final: 1.0 }\n"
         "  initial: { x: 0.0, v: 0.0 }\n"
         "  final: { x: 1.0, v: 0.0 }\n"
         "  costs:\n"
         "    - { type: control_effort, weight: 1.0 }\n" +
         tail;
}

/// Trapezoidal with 8 intervals: a run of a fraction of a second.
inline const std::string kDoubleIntegratorTask =
    doubleIntegratorTask("transcription: { type: trapezoidal, intervals: 8 }\n"
                         "solver: { type: ipopt, hessian: exact, tolerance: 1.0e-8 }\n");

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
