#pragma once
/// \file task_fixture.hpp
/// The minimum-effort double integrator as a task file (rest to rest over 1 m in 1 s,
/// J* = 12), and a fixture that reads tasks with `--set` overrides, builds them and solves
/// them with the engine's components and the example plants registered.
#include <gtest/gtest.h>

#include <exception>
#include <string>
#include <vector>

#include "engine/components/register_engine.hpp"
#include "engine/config/config_loader.hpp"
#include "engine/config/registry.hpp"
#include "engine/config/task_config.hpp"
#include "engine/study/study.hpp"
#include "tasks/examples/register_examples.hpp"

namespace dynopt::test_support {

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

/// Hermite-Simpson with 10 intervals (exact for the cubic optimum) and tight tolerances.
inline const std::string& doubleIntegratorHs() {
  static const std::string t = doubleIntegratorTask(
      "transcription: { type: hermite_simpson, intervals: 10 }\n"
      "solver: { type: ipopt, tolerance: 1.0e-10, progress: false, bound_relax_factor: 0 }\n");
  return t;
}

class TaskFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    registerEngine(reg);
    tasks::registerExamples(reg);
  }
  /// The task `text` ("t.yaml") with the overrides applied in order (as --set[1], [2], ...).
  LoadedTask task(const std::string& text, const std::vector<std::string>& sets = {}) {
    ConfigNode root = parseYaml(text, "t.yaml");
    for (size_t i = 0; i < sets.size(); ++i) applyOverride(root, sets[i], static_cast<int>(i) + 1);
    return readTask(root, reg, "t.yaml");
  }
  /// The ConfigError of reading or building the task ("" when there is none).
  std::string buildError(const std::string& text, const std::vector<std::string>& sets = {}) {
    try {
      Study s(task(text, sets), reg, [](const std::string&) {});
    } catch (const ConfigError& e) {
      return e.what();
    } catch (const std::exception& e) {
      return std::string("WRONG EXCEPTION: ") + e.what();
    }
    return "";
  }
  Solution solve(const std::string& text, const std::vector<std::string>& sets = {}) {
    Study s(task(text, sets), reg, [](const std::string&) {});
    return s.solve();
  }
  RegistrySet reg;
};

}  // namespace dynopt::test_support
