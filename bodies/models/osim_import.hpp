#pragma once
/// \file osim_import.hpp
/// OpenSim 4 XML (.osim) importer and the `dynopt import-osim` command.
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

/// Imports an OpenSim 4 model. Slow-twitch fractions come from slowTwitchFraction().
/// \throws InputError "FILE:LINE: element: message" for unsupported or malformed content
OsimImportResult importOsimWithWarnings(const std::string& osim_path);
/// Same, model only.
ModelDescription importOsim(const std::string& osim_path);

/// Contact spheres of an OpenSim model (ContactSphere + HuntCrossleyForce parameters).
std::vector<ContactSpec> contactsFromOsim(const std::string& osim_path);

/// The Jumper model's five contact spheres per foot (models.md section 3: heel lateral /
/// medial and lateral / medial metatarsal heads on calcn_r/l, one on toes_r/l; radius 0.01 m;
/// Hunt-Crossley stiffness 1e8 Pa, dissipation 0.5 s/m converted as above).
std::vector<ContactSpec> defaultFootContacts();

/// Adds contacts to a model, checking that their bodies exist. \throws InputError
void addContacts(ModelDescription& model, const std::vector<ContactSpec>& contacts);

/// Slow-twitch fibre fraction of a muscle from its name (side suffix _r/_l ignored), and a
/// short source text ("Johnson et al. 1973 via Uchida et al. 2016", "estimate: ...").
struct SlowTwitchEntry {
  double fraction = 0.5;
  std::string source;
};
SlowTwitchEntry slowTwitchFraction(const std::string& muscle_name);

/// `dynopt import-osim IN.osim -o OUT.yaml [--add-foot-contacts] [--contacts-from OTHER.osim]
/// [--fit-range-deg GLOB=MIN,MAX ...] [--fit-range GLOB=MIN,MAX ...] [--no-fit]`: converts,
/// adds the contacts, narrows the path fitting ranges of the coordinates matching GLOB (deg or
/// rad; a later option overrides an earlier one), fits the path surrogates (unless --no-fit),
/// writes the model YAML (credit line and the command in its header) and prints its summary.
/// argv[0] is the program name; argv[1] "import-osim" is optional.
/// \return 0 on success, 2 on input errors (message on stderr)
int importOsimMain(int argc, char** argv);

}  // namespace dynopt::bodies
