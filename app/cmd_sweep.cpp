/// \file cmd_sweep.cpp
/// `dynopt sweep SWEEP.yaml`: the engine's sweep driver (engine/sweep/sweep.hpp), given the path
/// of this executable for the child processes it starts.
#include <filesystem>
#include <string>
#include <system_error>

#include "app/commands.hpp"
#include "engine/sweep/sweep.hpp"

namespace dynopt::app {

int cmdSweep(int argc, char** argv, const char* program) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return sweepMain(argc, argv, ec ? std::string(program) : self.string());
}

}  // namespace dynopt::app
