#pragma once
/// \file report_command.hpp
/// `dynopt report DIR [-o FILE]`: the HTML report of a run or sweep folder
/// (tasks/report/report_html.hpp).
#include <string>
#include <vector>

namespace dynopt::app {

/// argv after "report"; returns the exit code (0, or throws InputError for bad input).
int reportMain(const std::vector<std::string>& args);

}  // namespace dynopt::app
