#pragma once
/// \file task_fixture.hpp
/// A fixture that reads tasks with `--set` overrides, builds them and solves them with the
/// engine's components and the example plants registered, and the double-integrator task
/// (test_files.hpp) with Hermite-Simpson.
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
#include "tests/support/test_files.hpp"

namespace dynopt::testing {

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

}  // namespace dynopt::testing
