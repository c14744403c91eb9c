#pragma once
/// \file model_description.hpp
/// `ModelDescription`: the plain-data form of a musculoskeletal model (bodies and joints,
/// muscles with their paths, ground contacts, metabolic settings). Model YAML files and the
/// OpenSim importer produce it; `MusculoskeletalPlant` consumes it. SI units throughout.
#include <optional>
#include <string>
#include <vector>

#include "bodies/contact/ground_contact.hpp"
#include "bodies/muscle/hill_muscle.hpp"
#include "bodies/paths/path_fitting.hpp"
#include "bodies/paths/path_point_spec.hpp"
#include "bodies/paths/path_surrogate.hpp"
#include "bodies/skeleton/skeleton_model.hpp"

namespace dynopt::bodies {

struct MuscleSpec {
  std::string name;
  HillMuscleParameters parameters;
  std::vector<PathPointSpec> path;      ///< at least two points
  double slow_twitch_fraction = 0.5;    ///< dimensionless, [0, 1], for metabolics
  double specific_tension = 0.25e6;     ///< Pa (muscle mass = rho * F0 / sigma * l_opt)
};

struct ContactSpec {
  std::string name;
  std::string body;
  Eigen::Vector3d location = Eigen::Vector3d::Zero();  ///< m, body frame (sphere centre)
  GroundContactParameters parameters;
};

/// Passive joint moment on one coordinate: stiffness/damping about a rest value plus smooth
/// exponential limit springs (Anderson & Pandy 1999 style), N m (or N).
struct CoordinateLimitSpec {
  std::string coordinate;
  double stiffness = 0.0;       ///< N m / rad
  double damping = 0.0;         ///< N m s / rad
  double rest = 0.0;            ///< rad
  double limit_lower = -1e3, limit_upper = 1e3;  ///< rad, where the limit springs start
  double limit_stiffness = 0.0;  ///< N m at 1 rad beyond the limit scale (exp law)
  double limit_scale = 0.1;      ///< rad, e-folding length of the limit spring
};

struct MetabolicSettings {
  std::string model = "bhargava2004";  ///< bhargava2004 | umberger2003
  double basal_rate = 1.2;             ///< W/kg of body mass (whole-body, optional in costs)
  double muscle_density = 1059.7;      ///< kg/m^3
};

struct BodyEntry {
  BodySpec body;
  std::string parent;  ///< "ground" or a body name
  JointSpec joint;
};

/// A named point fixed in a body (e.g. the lower incisor), offered as plant outputs
/// marker/<name>/x|y|z (m, world) and marker_velocity/<name>/x|y|z (m/s).
struct MarkerSpec {
  std::string name;
  std::string body;
  Eigen::Vector3d location = Eigen::Vector3d::Zero();  ///< m, body frame
};

struct ModelDescription {
  std::string name;
  std::string credit;  ///< licence / credit line kept with the model (e.g. CC BY 3.0)
  Eigen::Vector3d gravity{0.0, -9.80665, 0.0};
  std::vector<BodyEntry> bodies;
  std::vector<MuscleSpec> muscles;
  std::vector<ContactSpec> contacts;
  std::vector<CoordinateLimitSpec> coordinate_limits;
  std::vector<MarkerSpec> markers;
  MetabolicSettings metabolics;
  /// Free-text notes kept with the model (provenance, literature sources, estimates); written
  /// as data and repeated in the file header.
  std::vector<std::string> notes;
  /// Settings of the path surrogate fits (tolerance, narrowed coordinate ranges).
  PathFitOptions path_fitting;
  /// Fitted path surrogates (one per muscle, same order) or empty; a cache that is refitted
  /// where its geometry hash no longer matches (see fitPathSurrogates in model_paths.hpp).
  std::vector<PathSurrogateSpec> path_surrogates;

  /// Builds and validates the skeleton. \throws InputError
  SkeletonModel buildSkeleton() const;
};

}  // namespace dynopt::bodies
