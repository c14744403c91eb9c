#pragma once
/// \file musculoskeletal_options.hpp
/// `MusculoskeletalPlantOptions`: the options of a `MusculoskeletalPlant`, written once. Their
/// `visit` (units, meaning, checks) is what the task file's `plant: {type: musculoskeletal}`
/// map reads and writes (tasks::MusculoskeletalPlantConfig adds only the model file), so a new
/// plant option is one member and one `v(...)` line here.
#include <string>
#include <vector>

#include "engine/config/config_io.hpp"

namespace dynopt::bodies {

/// Muscle energy model of the metabolic outputs.
enum class MetabolicModel {
  ModelFile,     ///< the model file's `metabolics.model`
  Bhargava2004,  ///< Bhargava et al. 2004 (bhargava2004_metabolics.hpp)
  Umberger2003,  ///< Umberger et al. 2003 (umberger2003_metabolics.hpp)
};

}  // namespace dynopt::bodies

namespace dynopt {

template <>
struct EnumNames<bodies::MetabolicModel> {
  static constexpr std::array<std::pair<bodies::MetabolicModel, std::string_view>, 3> names{
      {{bodies::MetabolicModel::ModelFile, ""},
       {bodies::MetabolicModel::Bhargava2004, "bhargava2004"},
       {bodies::MetabolicModel::Umberger2003, "umberger2003"}}};
};

/// `metabolic_model` reads as a named enum, with its own message (at the key, as a string field
/// that `validate` checked): "unknown model 'x' (did you mean ...); expected bhargava2004,
/// umberger2003 or "" (the model's)".
template <>
struct ConfigTraits<bodies::MetabolicModel> {
  static void read(const ConfigNode& n, bodies::MetabolicModel& v, const std::string& path,
                   ReadContext& ctx);
  static ConfigNode write(const bodies::MetabolicModel& v) {
    return stringNode(std::string(enumName(v)));
  }
  static std::string typeName() { return "bhargava2004|umberger2003|\"\""; }
};

}  // namespace dynopt

namespace dynopt::bodies {

/// The energy model named "bhargava2004" or "umberger2003" (a model file's `metabolics.model`).
/// \throws InputError "metabolic model 'NAME': expected bhargava2004 or umberger2003"
MetabolicModel metabolicModelNamed(const std::string& name);

/// `passive_scaling`: the passive fibre force of some muscles scaled by one factor, on top of
/// the model file's `passive_force_scale` (so a task or a sweep can vary, e.g., the closers'
/// passive stiffness without a copy of the model).
struct PassiveScalingOptions {
  std::vector<std::string> muscles;  ///< muscle names or globs
  double factor = 1.0;               ///< multiplies their passive force (-)

  template <class V>
  void visit(V& v) {
    v("muscles", muscles, "-", "muscle names or globs whose passive fibre force is scaled");
    v("factor", factor, "-",
      "multiplier of their passive fibre force and passive stiffness at every fibre length "
      "(dimensionless, >= 0; multiplies the model file's passive_force_scale)",
      {.min = 0.0});
  }
  bool operator==(const PassiveScalingOptions&) const = default;
};

struct MusculoskeletalPlantOptions {
  /// Coordinates (globs) that get a reserve actuator control tau/<coordinate>.
  std::vector<std::string> reserve_coordinates;
  double reserve_optimal_force = 1.0;  ///< N m (or N) per unit reserve control
  double reserve_bound = 1.0;          ///< |reserve control| bound (-)
  double min_excitation = 0.0;         ///< excitation and activation lower bound (-)
  /// Override of the model file's energy model (ModelFile = the model's).
  MetabolicModel metabolic_model = MetabolicModel::ModelFile;
  bool implicit_multibody = false;     ///< accelerations as controls + ID residual
  double acceleration_bound = 1000.0;  ///< |qdd| bound in the implicit form (rad/s^2 or m/s^2)
  /// The implicit form's residual rows are (ID - tau) / implicit_residual_scale (N m or N).
  double implicit_residual_scale = 1.0;
  /// Muscles (names or globs) modelled with a rigid tendon (no ft/ state); the others keep the
  /// elastic tendon and its tendon-force state.
  std::vector<std::string> rigid_tendons;
  /// Passive fibre force of the matched muscles scaled (default: none).
  PassiveScalingOptions passive_scaling;
  /// Penetration smoothing width of every contact (m); 0 keeps the model file's values.
  double contact_smoothing = 0.0;
  /// Bhargava 2004 smoothing widths: shortening/lengthening switch (m/s) and the clamp of
  /// negative total power (W per kg of muscle); 0 keeps bhargava2004_metabolics.hpp's.
  double metabolic_velocity_smoothing = 0.0;
  double metabolic_power_smoothing = 0.0;

  template <class V>
  void visit(V& v) {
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
    v("implicit_residual_scale", implicit_residual_scale, "N m or N",
      "the inverse-dynamics residual path constraint is imposed as (ID - tau) / scale = 0, so "
      "Ipopt's absolute constraint tolerances (solver.constraint_tolerance, its "
      "acceptable_constr_viol_tol 1e-2) hold in units of scale N m (implicit_multibody only; "
      "the solution is the same, the constraint multipliers are scale times larger)",
      {.min = 0.0, .min_exclusive = true});
    v("rigid_tendons", rigid_tendons, "-",
      "muscle names or globs modelled with a rigid tendon (tendon at its slack length, fibre "
      "velocity from the musculotendon velocity, no ft/<muscle> state; for tendons short next to "
      "the fibres); the other muscles keep the elastic tendon");
    v("passive_scaling", passive_scaling, "-",
      "{muscles: [globs], factor: x}: the matched muscles' passive fibre force (De Groote "
      "curve) times x");
    v("contact_smoothing", contact_smoothing, "m",
      "penetration smoothing width w of every ground contact, replacing the model file's "
      "(bodies/contact/ground_contact.hpp: the normal force is k (w ln(1 + e^(delta/w)))^n, so a "
      "wider w reaches a few w above the ground, e.g. a first stage of a walk whose feet must "
      "find the ground); 0 = the model's values",
      {.min = 0.0});
    v("metabolic_velocity_smoothing", metabolic_velocity_smoothing, "m/s",
      "bhargava2004: width of the tanh switch between the shortening and lengthening heat "
      "rates in the fibre velocity (bhargava2004_metabolics.hpp; 0 = its 1e-3 m/s)",
      {.min = 0.0});
    v("metabolic_power_smoothing", metabolic_power_smoothing, "W/kg",
      "bhargava2004: softplus width, per kg of muscle, of the clamp that keeps each muscle's "
      "total rate >= 0 (0 = its 0.01 W/kg)",
      {.min = 0.0});
  }
  /// Cross-field checks: no empty globs; acceleration_bound and implicit_residual_scale (other
  /// than their defaults) only with implicit_multibody.
  void validate(const ConfigChecker& c) const;
  bool operator==(const MusculoskeletalPlantOptions&) const = default;
};

}  // namespace dynopt::bodies
