#pragma once
/// \file musculoskeletal_setup.hpp
/// Loading a model YAML file into a ready `bodies::MusculoskeletalPlant` whose muscle paths are
/// the fitted polynomial surrogates (bodies::SurrogatePathModel), plus the helpers shared by the plant registration, `dynopt simulate`, `dynopt check
/// MODEL.yaml` and the tests: the default initial state (default pose, at rest, activations
/// given, tendon forces at isometric equilibrium) and model-file detection.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "bodies/models/model_description.hpp"
#include "bodies/models/model_paths.hpp"
#include "bodies/models/musculoskeletal_plant.hpp"

namespace dynopt::tasks {

/// A model description with the plant built from it and the path models the plant uses.
struct MusculoskeletalSetup {
  bodies::ModelDescription model;
  bodies::SkeletonModel skeleton;                ///< built from `model` (same as the plant's)
  std::vector<bodies::MusclePathPtr> paths;      ///< one per muscle, model order
  std::shared_ptr<const bodies::MusculoskeletalPlant> plant;
  bodies::PathFitReport fit;                     ///< what loading had to fit (0 fitted = cached)
};

/// Builds the plant of an already loaded model (its surrogates must be current).
/// \throws InputError
MusculoskeletalSetup makeMusculoskeletalSetup(bodies::ModelDescription model,
                                              const bodies::MusculoskeletalPlantOptions& options);

/// Reads a model YAML file (fitting missing or stale path surrogates, with a note on stderr
/// when it had to) and builds the plant.
/// \throws InputError (ConfigError with FILE:LINE:COL for malformed model files)
MusculoskeletalSetup loadMusculoskeletalSetup(const std::string& model_file,
                                              const bodies::MusculoskeletalPlantOptions& options);

/// Musculotendon lengths (m) of all muscles at the coordinates q (size nq).
Eigen::VectorXd musculotendonLengths(const MusculoskeletalSetup& setup, const Eigen::VectorXd& q);

/// The state vector x = [q, v, a, ft] at coordinates q (rad or m), velocities 0, activations
/// `activation` (one per muscle, -) and each elastic tendon's normalised force at its isometric
/// equilibrium (HillMuscle::calcIsometricEquilibriumNormTendonForce at the surrogate path
/// length). \throws InputError when a path is too short for an equilibrium
Eigen::VectorXd restingState(const MusculoskeletalSetup& setup, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& activation);

/// True when `file` is a YAML map with the model key `bodies` and no task key `plant` (a model
/// file rather than a task); false for unreadable or malformed files (the task reader then
/// reports the problem).
bool isModelFile(const std::string& file);

/// Muscles grouped by region from the bodies their path points lie on: a muscle with a point on
/// a body named *_r (or *_l) belongs to the right (left) leg, others to the trunk. Text such as
/// "24 right leg, 24 left leg, 6 trunk"; empty when no muscle lies on a sided body (e.g. a jaw).
std::string muscleRegionSummary(const bodies::ModelDescription& model);

}  // namespace dynopt::tasks
