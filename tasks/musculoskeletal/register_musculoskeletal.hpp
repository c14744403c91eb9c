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
/// (see musculoskeletal_plant.hpp for its states, controls and outputs). The keys besides
/// `model` are `bodies::MusculoskeletalPlantOptions` (musculoskeletal_options.hpp), read
/// through its own `visit`.
#include <string>
#include <vector>

#include "bodies/models/musculoskeletal_plant.hpp"
#include "engine/config/config_io.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"

namespace dynopt {
class RegistrySet;
struct PlantContext;
}  // namespace dynopt

namespace dynopt::tasks {

/// `plant: { type: musculoskeletal, model: FILE, <MusculoskeletalPlantOptions> }`.
struct MusculoskeletalPlantConfig : bodies::MusculoskeletalPlantOptions {
  FilePath model;

  template <class V>
  void visit(V& v) {
    v("model", model, "-",
      "model YAML file (dynopt import-osim writes one), relative to the task file",
      {.required = true});
    bodies::MusculoskeletalPlantOptions::visit(v);
  }
  bool operator==(const MusculoskeletalPlantConfig&) const = default;

  const bodies::MusculoskeletalPlantOptions& options() const { return *this; }
};

/// Builds the plant; a missing model file fails at the `model` key (file:line of the task).
PlantPtr buildMusculoskeletalPlant(const MusculoskeletalPlantConfig& c, const PlantContext& ctx);
/// The same, returning the model description and path models with the plant (for readers of
/// result folders that need the model's geometry, tasks/results/run_folder.hpp).
MusculoskeletalSetup buildMusculoskeletalSetup(const MusculoskeletalPlantConfig& c,
                                               const PlantContext& ctx);

void registerMusculoskeletal(RegistrySet& reg);

}  // namespace dynopt::tasks
