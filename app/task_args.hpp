#pragma once
/// \file task_args.hpp
/// The options shared by `dynopt run` and `dynopt check` (task_args.cpp).
#include <string>
#include <vector>

namespace dynopt::app {

struct TaskArgs {
  std::string file;
  std::string output;
  std::vector<std::string> sets;
  bool force = false;
  bool check_derivatives = false;
  bool help = false;
};

/// Parses the options of run (`allow_run_options`: also -o/--output and --force) or check.
/// \throws InputError on misuse (unknown option with a suggestion, a missing value or file)
TaskArgs parseTaskArgs(const std::vector<std::string>& args, bool allow_run_options);

}  // namespace dynopt::app
