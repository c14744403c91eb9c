#pragma once
/// \file register_all.hpp
/// `registerAll`: every module's registration function, in dependency order (engine, the
/// example plants, the musculoskeletal plant, speech). The application is the one place that
/// knows every module; tests register only the modules they test.
namespace dynopt {
class RegistrySet;
}

namespace dynopt::app {

/// Registers the engine components (engine/components/register_engine.hpp), the example
/// plants (tasks/examples), the musculoskeletal plant (tasks/musculoskeletal) and the speech
/// components (speech/jaw/register_speech.hpp).
void registerAll(RegistrySet& reg);

}  // namespace dynopt::app
