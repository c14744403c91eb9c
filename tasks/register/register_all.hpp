#pragma once
/// \file register_all.hpp
/// `registerAll`: every module's registration function, in dependency order. Called once by
/// the `dynopt` tool and by tests that need the full component set.
namespace dynopt {

class RegistrySet;

/// Registers the engine components, the example plants, the musculoskeletal plant and the
/// speech components (speech/jaw/register_speech.hpp).
void registerAll(RegistrySet& reg);

}  // namespace dynopt
