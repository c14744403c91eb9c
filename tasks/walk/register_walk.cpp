/// \file register_walk.cpp
#include "tasks/walk/register_walk.hpp"

#include "engine/study/post_steps.hpp"
#include "tasks/walk/walk_metrics.hpp"

namespace dynopt::tasks {

void registerWalk(RegistrySet& reg) {
  addPostStep(
      reg, "walk_metrics",
      "writes walk_metrics.json (speed, stride, cadence, stance, metabolic rate, cost of "
      "transport, ground-force peaks, knee flexion peaks, excitation intervals), gait_curves.csv "
      "and walk_*.svg after runs of musculoskeletal plants with a symmetric periodic map "
      "(dynopt walk metrics DIR)",
      [](const TaskConfig& t) { return isWalkTask(t); },
      [](const PostStepInput& in) {
        const nlohmann::ordered_json j = writeWalkMetrics(in.dir, in.reg);
        in.log("dynopt: walk metrics: " + walkSummaryLine(j));
      });
}

}  // namespace dynopt::tasks
