#pragma once
/// \file model_command.hpp
/// `dynopt model fit-paths MODEL.yaml...` (tasks/musculoskeletal/fit_paths.hpp).
#include <string>
#include <vector>

namespace dynopt::app {

/// argv after "model"; returns the exit code (throws InputError for bad input).
int modelMain(const std::vector<std::string>& args);

}  // namespace dynopt::app
