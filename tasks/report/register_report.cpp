/// \file register_report.cpp
#include "tasks/report/register_report.hpp"

#include <cstdio>

#include "engine/study/post_steps.hpp"
#include "tasks/report/report_html.hpp"

namespace dynopt::tasks {

void registerReport(RegistrySet& reg) {
  addPostStep(
      reg, "report",
      "writes report.html (summary, plots, animated skeleton; dynopt report DIR) after runs of "
      "musculoskeletal plants unless output.report is false",
      [](const TaskConfig& t) { return t.output.report && t.plant.type == "musculoskeletal"; },
      [](const PostStepInput& in) {
        const ReportOutcome r = writeReport(in.dir, {}, in.reg);
        for (const auto& w : r.warnings) in.log("dynopt: report: " + w);
        char kb[32];
        std::snprintf(kb, sizeof kb, "%.0f", r.bytes / 1024.0);
        in.log("dynopt: report written to " + r.file.string() + " (" + kb + " kB)");
      });
}

}  // namespace dynopt::tasks
