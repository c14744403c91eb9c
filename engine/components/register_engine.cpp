#include "engine/components/register_engine.hpp"

#include "engine/components/goals.hpp"
#include "engine/components/transcriptions.hpp"
#include "engine/config/task_config.hpp"

namespace dynopt {

void registerEngine(RegistrySet& reg) {
  createTaskRegistries(reg);
  registerGoals(reg);
  registerTranscriptions(reg);
}

}  // namespace dynopt
