#pragma once
/// \file cli.hpp
/// Runs the built `dynopt` tool (DYNOPT_BINARY, set by CMake) as a real process.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/support/test_files.hpp"

namespace dynopt::testing {

struct CliResult {
  int code = -1;  ///< exit code (-1: killed by a signal)
  std::string out, err;
};

/// Runs `dynopt ARGS` in `dir` (ARGS is shell text); stdout and stderr are captured in
/// `dir`/_stdout.txt and _stderr.txt.
inline CliResult runDynopt(const std::filesystem::path& dir, const std::string& args) {
  const std::string cmd = "cd '" + dir.string() + "' && '" + std::string(DYNOPT_BINARY) + "' " +
                          args + " >_stdout.txt 2>_stderr.txt";
  const int st = std::system(cmd.c_str());
  CliResult r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(dir / "_stdout.txt");
  r.err = slurp(dir / "_stderr.txt");
  return r;
}

}  // namespace dynopt::testing
