/// \file metabolics_kernels.cpp
/// Non-template parts of the metabolic models and their explicit instantiations for double,
/// Dual and Dual2 (the only translation unit that includes the _impl headers of this folder).
#include <cmath>
#include <string>

#include "bodies/metabolics/bhargava2004_metabolics_impl.hpp"
#include "bodies/metabolics/muscle_metabolics_impl.hpp"
#include "bodies/metabolics/umberger2003_metabolics_impl.hpp"
#include "engine/core/error.hpp"

namespace dynopt::bodies {

namespace {

void require(bool ok, const std::string& what, double got) {
  if (!ok) throw InputError("metabolics: " + what + " (got " + std::to_string(got) + ")");
}

}  // namespace

double muscleMass(double f0, double lopt, double specific_tension, double density) {
  require(f0 > 0.0, "max_isometric_force must be > 0 N", f0);
  require(lopt > 0.0, "optimal_fiber_length must be > 0 m", lopt);
  require(specific_tension > 0.0, "specific_tension must be > 0 Pa", specific_tension);
  require(density > 0.0, "density must be > 0 kg/m^3", density);
  return f0 / specific_tension * density * lopt;
}

MetabolicMuscleParameters MetabolicMuscleParameters::fromMuscle(const HillMuscleParameters& mp,
                                                                double slow_twitch_fraction,
                                                                double specific_tension,
                                                                double density) {
  MetabolicMuscleParameters p;
  p.mass = muscleMass(mp.max_isometric_force, mp.optimal_fiber_length, specific_tension, density);
  p.slow_twitch_fraction = slow_twitch_fraction;
  p.optimal_fiber_length = mp.optimal_fiber_length;
  p.max_contraction_velocity = mp.max_contraction_velocity;
  p.validate();
  return p;
}

void MetabolicMuscleParameters::validate() const {
  require(mass > 0.0, "muscle mass must be > 0 kg", mass);
  require(slow_twitch_fraction >= 0.0 && slow_twitch_fraction <= 1.0,
          "slow_twitch_fraction must be in [0, 1]", slow_twitch_fraction);
  require(optimal_fiber_length > 0.0, "optimal_fiber_length must be > 0 m", optimal_fiber_length);
  require(max_contraction_velocity > 0.0, "max_contraction_velocity must be > 0 l_opt/s",
          max_contraction_velocity);
}

double BasalMetabolicRate::calc(double body_mass) const {
  require(body_mass > 0.0, "body mass must be > 0 kg", body_mass);
  return coefficient * std::pow(body_mass, exponent);
}

void Bhargava2004Parameters::validate() const {
  require(activation_constant_slow_twitch >= 0.0, "activation_constant_slow_twitch must be >= 0",
          activation_constant_slow_twitch);
  require(activation_constant_fast_twitch >= 0.0, "activation_constant_fast_twitch must be >= 0",
          activation_constant_fast_twitch);
  require(maintenance_constant_slow_twitch >= 0.0,
          "maintenance_constant_slow_twitch must be >= 0", maintenance_constant_slow_twitch);
  require(maintenance_constant_fast_twitch >= 0.0,
          "maintenance_constant_fast_twitch must be >= 0", maintenance_constant_fast_twitch);
  require(velocity_smoothing > 0.0, "velocity_smoothing must be > 0 m/s", velocity_smoothing);
  require(length_smoothing > 0.0, "length_smoothing must be > 0", length_smoothing);
  require(power_smoothing > 0.0, "power_smoothing must be > 0 W/kg", power_smoothing);
}

Bhargava2004Metabolics::Bhargava2004Metabolics(const Bhargava2004Parameters& parameters)
    : parameters_(parameters) {
  parameters_.validate();
}

void Umberger2003Parameters::validate() const {
  require(scaling > 0.0, "scaling must be > 0", scaling);
  require(excitation_smoothing > 0.0, "excitation_smoothing must be > 0", excitation_smoothing);
  require(velocity_smoothing > 0.0, "velocity_smoothing must be > 0 l_opt/s", velocity_smoothing);
  require(length_smoothing > 0.0, "length_smoothing must be > 0", length_smoothing);
  require(activation_floor > 0.0, "activation_floor must be > 0", activation_floor);
  require(power_smoothing > 0.0, "power_smoothing must be > 0 W/kg", power_smoothing);
}

Umberger2003Metabolics::Umberger2003Metabolics(const Umberger2003Parameters& parameters)
    : parameters_(parameters) {
  parameters_.validate();
}

#define DYNOPT_METABOLICS_INSTANTIATE(T)                                                   \
  template MetabolicInputs<T> metabolicInputs<T>(const T&, const T&, const MuscleOutputs<T>&); \
  template MetabolicRates<T> sumMetabolicRates<T>(std::span<const MetabolicRates<T>>);     \
  template T totalMetabolicRate<T>(std::span<const MetabolicRates<T>>, double);            \
  template MetabolicRates<T> Bhargava2004Metabolics::calcRates<T>(                        \
      const MetabolicMuscleParameters&, const MetabolicInputs<T>&) const;                 \
  template T Bhargava2004Metabolics::maintenanceLengthFactor<T>(const T&) const;          \
  template MetabolicRates<T> Umberger2003Metabolics::calcRates<T>(                        \
      const MetabolicMuscleParameters&, const MetabolicInputs<T>&) const;
DYNOPT_METABOLICS_INSTANTIATE(double)
DYNOPT_METABOLICS_INSTANTIATE(Dual)
DYNOPT_METABOLICS_INSTANTIATE(Dual2)
#undef DYNOPT_METABOLICS_INSTANTIATE

}  // namespace dynopt::bodies
