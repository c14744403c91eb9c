#pragma once
/// \file muscle_metabolics.hpp
/// Common types of the smooth muscle metabolic energy models (Bhargava et al. 2004, Umberger et
/// al. 2003): per-muscle inputs and parameters, per-muscle rates, muscle mass, basal rate, totals.
///
/// Sign conventions: fibre velocity is positive when lengthening (as in hill_muscle.hpp); every
/// rate is in W, positive when energy is liberated; mechanical work rate is positive when the
/// contractile element shortens under tension.
///
/// Whole-body metabolic rate = basal + sum over muscles of (heat rates + work rate) — the
/// five-term decomposition used by Anderson & Pandy (1999) and Pandy & Anderson (2000).
#include <span>

#include "bodies/muscle/hill_muscle.hpp"
#include "engine/core/scalar.hpp"

namespace dynopt::bodies {

/// Specific tension of mammalian muscle (Pa) used to turn F0 into a physiological cross-section:
/// 0.25 MPa (25 N/cm^2), the value of Umberger et al. (2003) and the default of OpenSim's
/// Bhargava2004 / Umberger2010 metabolics probes. (Per-muscle values, e.g. Uchida et al. 2016,
/// can be passed instead.)
inline constexpr double kDefaultSpecificTension = 0.25e6;
/// Density of mammalian skeletal muscle (kg/m^3): 1059.7 (Mendez & Keys 1960, *Metabolism*
/// 9:184-188), as used by Umberger et al. (2003) and OpenSim.
inline constexpr double kMuscleDensity = 1059.7;

/// Muscle mass (kg) \f$m = (F^M_o/\sigma)\,\rho\, l^M_o\f$: PCSA (m^2) times optimal fibre length
/// (m) times density (kg/m^3). F0 in N, specific tension \f$\sigma\f$ in Pa.
double muscleMass(double max_isometric_force, double optimal_fiber_length,
                  double specific_tension = kDefaultSpecificTension,
                  double density = kMuscleDensity);

/// Per-muscle constants of the metabolic models.
struct MetabolicMuscleParameters {
  double mass = 1.0;                       ///< m (kg)
  double slow_twitch_fraction = 0.5;       ///< r, fraction of slow-twitch fibres in [0, 1]
  double optimal_fiber_length = 0.1;       ///< \f$l^M_o\f$ (m): Umberger's velocity unit
  double max_contraction_velocity = 10.0;  ///< \f$v_{max}\f$ (\f$l^M_o\f$/s): Umberger's FT vmax

  /// From a muscle's parameters: mass by muscleMass(), l_opt and vmax copied.
  static MetabolicMuscleParameters fromMuscle(const HillMuscleParameters& muscle,
                                              double slow_twitch_fraction,
                                              double specific_tension = kDefaultSpecificTension,
                                              double density = kMuscleDensity);
  /// Throws InputError if mass, l_opt or vmax is not positive or r is outside [0, 1].
  void validate() const;
};

/// Instantaneous muscle quantities a metabolic model needs.
template <class T>
struct MetabolicInputs {
  T excitation;                      ///< u (dimensionless)
  T activation;                      ///< a (dimensionless)
  T norm_fiber_length;               ///< \f$\tilde l^M\f$
  T fiber_velocity;                  ///< \f$v^M\f$ (m/s), positive lengthening
  T active_fiber_force;              ///< \f$F_{CE} = F^M_o a f_L f_V\f$ (N)
  T isometric_active_fiber_force;    ///< \f$F_{CE,iso} = F^M_o a f_L\f$ (N)
  T passive_fiber_force;             ///< \f$F_{PE}\f$ (N)
  T active_force_length_multiplier;  ///< \f$f_L(\tilde l^M)\f$ (Umberger's normalised F_iso)
};

/// Inputs from the muscle kernel's outputs plus excitation and activation.
template <class T>
MetabolicInputs<T> metabolicInputs(const T& excitation, const T& activation,
                                   const MuscleOutputs<T>& muscle);

/// Rates of one muscle (W).
template <class T>
struct MetabolicRates {
  T activation_heat;   ///< \f$\dot A\f$ (W); Umberger: combined activation + maintenance
  T maintenance_heat;  ///< \f$\dot M\f$ (W); Umberger: 0 (included in activation_heat)
  T shortening_heat;   ///< \f$\dot S\f$ (W), shortening / lengthening heat
  T mechanical_work;   ///< \f$\dot W\f$ (W)
  T total;             ///< W: heat (after any clamp) + work
};

/// Whole-body basal rate (W): \f$\dot B = c\, m_{body}^{p}\f$, c in W/kg^p, body mass in kg.
/// Default c = 1.2 W/kg, p = 1 (standing, Umberger et al. 2003 p. 105; OpenSim's default).
struct BasalMetabolicRate {
  double coefficient = 1.2;  ///< c (W/kg^p)
  double exponent = 1.0;     ///< p (dimensionless)
  double calc(double body_mass) const;
};

/// Sum of the per-muscle rates (each field summed; W).
template <class T>
MetabolicRates<T> sumMetabolicRates(std::span<const MetabolicRates<T>> rates);

/// Whole-body metabolic rate (W): basal (W) + sum of the muscles' totals.
template <class T>
T totalMetabolicRate(std::span<const MetabolicRates<T>> rates, double basal_rate);

#define DYNOPT_METABOLICS_COMMON_EXTERN(T)                                                \
  extern template MetabolicInputs<T> metabolicInputs<T>(const T&, const T&,              \
                                                        const MuscleOutputs<T>&);        \
  extern template MetabolicRates<T> sumMetabolicRates<T>(std::span<const MetabolicRates<T>>); \
  extern template T totalMetabolicRate<T>(std::span<const MetabolicRates<T>>, double);
DYNOPT_METABOLICS_COMMON_EXTERN(double)
DYNOPT_METABOLICS_COMMON_EXTERN(Dual)
DYNOPT_METABOLICS_COMMON_EXTERN(Dual2)
#undef DYNOPT_METABOLICS_COMMON_EXTERN

}  // namespace dynopt::bodies
