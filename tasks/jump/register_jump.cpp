/// \file register_jump.cpp
#include "tasks/jump/register_jump.hpp"

#include "engine/study/post_steps.hpp"
#include "tasks/jump/jump_metrics.hpp"

namespace dynopt::tasks {

void registerJump(RegistrySet& reg) {
  addPostStep(
      reg, "jump_metrics",
      "writes jump_metrics.json (jump height, take-off velocity, lift-off, peak ground forces, "
      "muscle onsets, CVODES re-simulation), grf.csv and jump_*.svg after runs of "
      "musculoskeletal plants whose cost names com/apex_height (dynopt jump metrics DIR)",
      [](const TaskConfig& t) { return isJumpTask(t); },
      [](const PostStepInput& in) {
        const nlohmann::ordered_json j = writeJumpMetrics(in.dir, in.reg);
        in.log("dynopt: jump metrics: " + jumpSummaryLine(j));
      });
}

}  // namespace dynopt::tasks
