#pragma once
/// \file register_engine.hpp
/// `registerEngine`: registers every task-agnostic component of the engine (costs, path and
/// endpoint constraints, transcriptions, the Ipopt solver). Called from `main` (through
/// `registerAll`) and from the tests; nothing registers itself.
namespace dynopt {

class RegistrySet;

void registerEngine(RegistrySet& reg);

}  // namespace dynopt
