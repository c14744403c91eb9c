#pragma once
/// \file task_args.hpp
/// The options shared by `dynopt run` and `dynopt check`, and the number parsing of the other
/// commands' options (task_args.cpp).
#include <optional>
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

/// The whole of `text` read as a finite number, or nullopt (each command words its own error).
std::optional<double> parseFiniteNumber(const std::string& text);

}  // namespace dynopt::app
