#pragma once
/// \file register_walk.hpp
/// The walk module's registrations: the `walk_metrics` post step (walk_metrics.hpp), run after
/// every walk task (isWalkTask) before the report.
namespace dynopt {
class RegistrySet;
}

namespace dynopt::tasks {

void registerWalk(RegistrySet& reg);

}  // namespace dynopt::tasks
