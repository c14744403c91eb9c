#pragma once
/// \file register_jump.hpp
/// `registerJump`: the `jump_metrics` post step (engine/study/post_steps.hpp). After every
/// `dynopt run` of a jump — a `musculoskeletal` plant with a cost term naming the output
/// com/apex_height (isJumpTask, jump_metrics.hpp) — it writes jump_metrics.json, grf.csv and
/// the jump_*.svg plots into the results folder, with the CVODES re-simulation, and logs one
/// line with the height, take-off velocity and peak force. Registered before the report, so
/// report.html shows the metrics.
namespace dynopt {
class RegistrySet;
}

namespace dynopt::tasks {

void registerJump(RegistrySet& reg);

}  // namespace dynopt::tasks
