#pragma once
/// \file register_speech.hpp
/// `registerSpeech`: the speech-specific task components (the `incisor_opening` point
/// constraint, jaw_cycle_constraints.hpp). The jaw model itself is a plain model file
/// (configs/models/jaw_hyoid.yaml) used through the `musculoskeletal` plant.
namespace dynopt {
class RegistrySet;
}

namespace dynopt::speech {

void registerSpeech(RegistrySet& reg);

}  // namespace dynopt::speech
