#pragma once
/// \file shipped_runs.hpp
/// A shipped task run as a user runs it from its shipped guess and NLP point (the warm-start
/// tests of the jump and the walk): the run must succeed and say it warm-started.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/cli.hpp"

namespace dynopt::testing {

/// `dynopt run configs/<task> -o <dir>/out` without the report and progress lines; expects exit
/// 0 and a warm start from the shipped point. Returns summary.json (null on failure).
/// `extra` is appended to the command line (e.g. an iteration cap).
inline nlohmann::json runShippedWarmStart(const std::filesystem::path& dir,
                                          const std::string& task,
                                          const std::string& extra = "") {
  const std::filesystem::path file = std::filesystem::path(DYNOPT_SOURCE_DIR) / "configs" / task;
  const auto r = runDynopt(dir, "run '" + file.string() + "' -o out "
                                "--set output.report=false --set solver.progress=false " +
                                    extra);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warm start"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("nlp_point not used"), std::string::npos) << r.err;
  if (r.code != 0) return nullptr;
  return nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
}

}  // namespace dynopt::testing
