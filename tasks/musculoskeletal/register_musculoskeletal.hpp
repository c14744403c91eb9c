#pragma once
/// \file register_musculoskeletal.hpp
/// `registerMusculoskeletal`: the `musculoskeletal` plant type of task files,
/// ```yaml
/// plant:
///   type: musculoskeletal
///   model: ../models/planar_10dof_18mus.yaml   # relative to the task file
///   reserve_coordinates: ["pelvis_*", "lumbar_*"]
///   reserve_optimal_force: 100.0               # N m (or N) per unit reserve control
///   reserve_bound: 1.0
///   min_excitation: 0.01
///   metabolic_model: ""                        # bhargava2004 | umberger2003 | "" (model's)
///   implicit_multibody: false                  # true: qdd/ controls + ID residual constraint
///   rigid_tendons: []                          # muscles (globs) with a rigid tendon
/// ```
/// building a `bodies::MusculoskeletalPlant` over the model's fitted path surrogates
/// (see musculoskeletal_plant.hpp for its states, controls and outputs).
#include <string>
#include <vector>

#include "bodies/models/musculoskeletal_plant.hpp"
#include "engine/config/config_io.hpp"

namespace dynopt {
class RegistrySet;
struct PlantContext;
}  // namespace dynopt

namespace dynopt::tasks {

/// `plant: { type: musculoskeletal, ... }`.
struct MusculoskeletalPlantConfig {
  FilePath model;
  std::vector<std::string> reserve_coordinates;
  double reserve_optimal_force = 1.0;
  double reserve_bound = 1.0;
  double min_excitation = 0.0;
  std::string metabolic_model;
  bool implicit_multibody = false;
  double acceleration_bound = 1000.0;
  std::vector<std::string> rigid_tendons;

  template <class V>
  void visit(V& v) {
    v("model", model, "-",
      "model YAML file (dynopt import-osim writes one), relative to the task file",
      {.required = true});
    v("reserve_coordinates", reserve_coordinates, "-",
      "coordinate names or globs that get a reserve actuator control tau/<coordinate>");
    v("reserve_optimal_force", reserve_optimal_force, "N m or N",
      "generalised force of a reserve at control value 1 (N m on rotations, N on translations)",
      {.min = 0.0, .min_exclusive = true});
    v("reserve_bound", reserve_bound, "-", "bound of the reserve controls: |tau/*| <= bound",
      {.min = 0.0, .min_exclusive = true});
    v("min_excitation", min_excitation, "-",
      "lower bound of the excitations e/* and activations a/* (upper bound 1)",
      {.min = 0.0, .max = 1.0, .max_exclusive = true});
    v("metabolic_model", metabolic_model, "-",
      "muscle energy model of the metabolic outputs: bhargava2004, umberger2003, or empty for "
      "the model file's setting");
    v("implicit_multibody", implicit_multibody, "-",
      "accelerations as controls qdd/<coordinate> with the inverse-dynamics residual as a path "
      "constraint (Falisse et al. 2019) instead of forward dynamics");
    v("acceleration_bound", acceleration_bound, "rad/s^2 or m/s^2",
      "bound of the acceleration controls: |qdd/*| <= bound (implicit_multibody only)",
      {.min = 0.0, .min_exclusive = true});
    v("rigid_tendons", rigid_tendons, "-",
      "muscle names or globs modelled with a rigid tendon (tendon at its slack length, fibre "
      "velocity from the musculotendon velocity, no ft/<muscle> state; for tendons short next to "
      "the fibres); the other muscles keep the elastic tendon");
  }
  void validate(const ConfigChecker& c) const;
  bool operator==(const MusculoskeletalPlantConfig&) const = default;

  bodies::MusculoskeletalPlantOptions options() const;
};

/// Builds the plant; a missing model file fails at the `model` key (file:line of the task).
PlantPtr buildMusculoskeletalPlant(const MusculoskeletalPlantConfig& c, const PlantContext& ctx);

void registerMusculoskeletal(RegistrySet& reg);

}  // namespace dynopt::tasks
