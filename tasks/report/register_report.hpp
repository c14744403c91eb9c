#pragma once
/// \file register_report.hpp
/// `registerReport`: the `report` post step (engine/study/post_steps.hpp): after every
/// `dynopt run` of a `musculoskeletal` plant with `output.report: true` (the default),
/// report.html is written into the results folder (report_html.hpp). Registered last in
/// registerAll, so the report includes the metrics files that earlier post steps wrote.
namespace dynopt {
class RegistrySet;
}

namespace dynopt::tasks {

void registerReport(RegistrySet& reg);

}  // namespace dynopt::tasks
