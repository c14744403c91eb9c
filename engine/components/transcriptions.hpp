#pragma once
/// \file transcriptions.hpp
/// Registered transcriptions (`trapezoidal`, `hermite_simpson`, `single_shooting`,
/// `multiple_shooting`) and the `ipopt` solver: configs and builders.
#include <string>

#include "engine/config/task_config.hpp"
#include "engine/transcription/collocation.hpp"
#include "engine/transcription/shooting.hpp"

namespace dynopt {

class RegistrySet;

/// `trapezoidal` and `hermite_simpson`: the collocation options (their keys,
/// engine/transcription/collocation.hpp) with the scheme of the registered type.
template <CollocationScheme S>
struct CollocationConfig : CollocationOptions {
  CollocationConfig() { scheme = S; }
};
using TrapezoidalConfig = CollocationConfig<CollocationScheme::Trapezoidal>;
using HermiteSimpsonConfig = CollocationConfig<CollocationScheme::HermiteSimpson>;

/// `single_shooting`: the shooting options (engine/transcription/shooting.hpp), one interval.
struct SingleShootingConfig : ShootingOptions {};

/// `multiple_shooting`: the shooting options and the number of intervals.
struct MultipleShootingConfig : ShootingOptions {
  MultipleShootingConfig() { intervals = 20; }
  template <class V>
  void visit(V& v) {
    v("intervals", intervals, "-", "shooting intervals K", {.min = 1, .max = 1e5});
    ShootingOptions::visit(v);
  }
};

/// `solver: { type: ipopt, ... }`: the solver's options (their keys,
/// engine/solver/ipopt_solver.hpp) and the checks of the pass-through `ipopt` map.
struct IpoptConfig : IpoptOptions {
  void validate(const ConfigChecker& c) const;
};

TranscriptionPtr buildCollocation(const CollocationOptions& c, const TranscriptionContext& ctx);
TranscriptionPtr buildSingleShooting(const SingleShootingConfig& c,
                                     const TranscriptionContext& ctx);
TranscriptionPtr buildMultipleShooting(const MultipleShootingConfig& c,
                                       const TranscriptionContext& ctx);
/// Checks every pass-through option with Ipopt itself (unknown names and rejected values fail
/// at their key) and returns the options.
IpoptOptions buildIpopt(const IpoptConfig& c, const SolverContext& ctx);

/// Registers the transcriptions and the solver.
void registerTranscriptions(RegistrySet& reg);

}  // namespace dynopt
