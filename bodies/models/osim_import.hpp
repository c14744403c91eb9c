#pragma once
/// \file osim_import.hpp
/// OpenSim 4 XML (.osim) importer (the whole `dynopt import-osim` conversion:
/// osim_conversion.hpp).
///
/// Supported: bodies (mass, mass centre, inertia), CustomJoint (coordinates and the six
/// TransformAxis with LinearFunction, Constant, SimmSpline or NaturalCubicSpline functions),
/// PinJoint, WeldJoint and SliderJoint with PhysicalOffsetFrame parent / child frames;
/// Thelen2003Muscle, Millard2012EquilibriumMuscle and DeGrooteFregly2016Muscle parameters;
/// PathPoint, ConditionalPathPoint and MovingPathPoint; gravity; ContactSphere (with
/// HuntCrossleyForce parameters when present). Anything else that would change the mechanics
/// (wrap objects, constraints, other joint or muscle types) is an InputError; display-only and
/// unsupported force elements are skipped with a warning.
///
/// **CustomJoint semantics** (Simbody's function-based mobiliser): the joint transform is
/// \f$X_{FM} = (R_1(\theta_1) R_2(\theta_2) R_3(\theta_3),\ \sum_k t_k a_k)\f$, three successive
/// body-fixed rotations and a translation along the three translation axes of F. In dynopt's
/// primitive sequence (joint.hpp) this is translation1..3 first, then rotation1..3.
/// Constant-zero axes are dropped. SimmSpline functions become natural cubic splines through the
/// same knots (identical at the knots, slightly different between them; OpenSim's SimmSpline uses
/// different end conditions).
///
/// **Contacts.** OpenSim's Hunt-Crossley sphere on a half-space with equal stiffness k (Pa)
/// and dissipation c (s/m) on both geometries gives
/// \f$F = \tfrac43 \tfrac{k}{2^{3/2}} \sqrt{R}\, \delta^{3/2} (1 + \tfrac32 c \dot\delta)\f$; it maps to
/// GroundContactParameters exponent 1.5, stiffness \f$\tfrac43 k 2^{-3/2}\sqrt R\f$ (N/m^1.5),
/// dissipation 1.5 c, with the friction coefficients and transition velocity copied.
#include <string>
#include <vector>

#include "bodies/models/model_description.hpp"

namespace dynopt::bodies {

struct OsimImportResult {
  ModelDescription model;
  std::vector<std::string> warnings;  ///< skipped elements and approximations
};

/// Imports an OpenSim 4 model. Slow-twitch fractions come from slowTwitchFraction()
/// (fibre_types.hpp).
/// \throws InputError "FILE:LINE: element: message" for unsupported or malformed content
OsimImportResult importOsimWithWarnings(const std::string& osim_path);
/// Same, model only.
ModelDescription importOsim(const std::string& osim_path);

/// Contact spheres of an OpenSim model (ContactSphere + HuntCrossleyForce parameters).
std::vector<ContactSpec> contactsFromOsim(const std::string& osim_path);

/// GroundContactParameters of an OpenSim Hunt-Crossley sphere (stiffness k in Pa, dissipation
/// c in s/m, radius in m, static / dynamic / viscous friction coefficients, transition velocity
/// in m/s, ground height in m), converted as above (exponent 1.5).
GroundContactParameters huntCrossleyToGround(double k, double c, double radius, double mus,
                                             double mud, double muv, double vt,
                                             double ground_height);

}  // namespace dynopt::bodies
