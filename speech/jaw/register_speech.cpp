#include "speech/jaw/register_speech.hpp"

#include "engine/config/task_config.hpp"
#include "speech/jaw/jaw_cycle_constraints.hpp"

namespace dynopt::speech {

void registerSpeech(RegistrySet& reg) {
  pointConstraintRegistry(reg).add<IncisorOpeningConfig>(
      "incisor_opening",
      "speech: jaw closed within `clearance` of occlusion (mode closed) or opened by "
      "`amplitude` beyond it (mode open) at one normalised time, on marker/<marker>/y",
      buildIncisorOpening);
}

}  // namespace dynopt::speech
