#pragma once
/// \file fibre_types.hpp
/// Slow-twitch fibre fractions of the lower-limb and trunk muscles (dimensionless, for the
/// metabolic models), by muscle name: Johnson, Polgar, Weightman & Appleton 1973 (J Neurol Sci
/// 18:111-129) as tabulated by Uchida, Hicks, Dembia & Delp 2016 (PLoS ONE 11:e0150378);
/// lumped OpenSim actuators get the unweighted mean of the muscles they stand for, muscles
/// without data 0.5 (each entry says which).
#include <string>

namespace dynopt::bodies {

/// A slow-twitch fraction and a short source text ("Johnson et al. 1973 via Uchida et al.
/// 2016", "estimate: ...").
struct SlowTwitchEntry {
  double fraction = 0.5;
  std::string source;
};
/// The entry of a muscle name (side suffix _r/_l ignored); unknown names get 0.5, "estimate".
SlowTwitchEntry slowTwitchFraction(const std::string& muscle_name);

}  // namespace dynopt::bodies
