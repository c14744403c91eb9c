/// \file report_command.cpp
#include "app/report_command.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "engine/config/registry.hpp"
#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "tasks/register/register_all.hpp"
#include "tasks/report/report_html.hpp"

namespace dynopt::app {

namespace {

const char* const kReportUsage =
    "usage: dynopt report DIR [-o FILE]\n"
    "\n"
    "Writes a self-contained HTML report (default DIR/report.html; open it in a browser, it\n"
    "needs no network) of a results folder of dynopt run, or of a sweep folder (one with\n"
    "table.json):\n"
    "  run:   summary (status, objective and cost terms, violation, iterations, time split,\n"
    "         problem size, task metrics files), an animated skeleton for musculoskeletal\n"
    "         plants (play, scrub, speed, sagittal and frontal views, drag to orbit) and time\n"
    "         plots (zoom, hover values, toggle series) of coordinates, ground forces,\n"
    "         excitations, activations, muscle forces and metabolic rates;\n"
    "  sweep: every numeric column of the table against the first axis, one line per value of\n"
    "         the other axes, minima marked, each point linked to its own report (written\n"
    "         first when it is missing or older than its folder's files).\n"
    "dynopt run writes report.html itself for musculoskeletal plants (output.report: false\n"
    "turns that off). Exit codes: 0 written, 2 bad input.\n"
    "\n"
    "  -o, --output FILE   where to write the report (default DIR/report.html)\n";

}  // namespace

int reportMain(const std::vector<std::string>& args) {
  std::string dir, out;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      std::cout << kReportUsage;
      return 0;
    }
    if (a == "-o" || a == "--output") {
      if (i + 1 >= args.size()) throw InputError("option " + a + " needs a value");
      out = args[++i];
    } else if (a.rfind("--output=", 0) == 0) {
      out = a.substr(9);
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("unknown option '" + a + "'" + didYouMean(a, {"--output", "--help"}) +
                       " (dynopt report --help)");
    } else if (dir.empty()) {
      dir = a;
    } else {
      throw InputError("unexpected argument '" + a + "' (one folder only)");
    }
  }
  if (dir.empty()) throw InputError("missing the results folder (dynopt report DIR)");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw InputError(dir + ": no such folder");
  if (!out.empty() && std::filesystem::is_directory(out, ec))
    throw InputError(out + ": is a folder; -o names the report file");
  RegistrySet reg;
  registerAll(reg);
  const tasks::ReportOutcome r = tasks::writeReport(dir, out, reg);
  for (const auto& w : r.warnings) std::cerr << "dynopt: report: warning: " << w << "\n";
  std::fprintf(stderr, "dynopt: report written to %s (%.0f kB)\n", r.file.c_str(),
               r.bytes / 1024.0);
  return 0;
}

}  // namespace dynopt::app
