#pragma once
/// \file bhargava2004_metabolics.hpp
/// Smooth version of the muscle energy model of L. J. Bhargava, M. G. Pandy, F. C. Anderson
/// (2004), "A phenomenological model for estimating metabolic energy consumption in muscle
/// contraction", *J Biomech* 37:81-88 — the default metabolic model of dynopt.
///
/// Per muscle of mass m (kg), slow-twitch fraction r, excitation u, with
/// \f$u_{ST} = \sin(\tfrac{\pi}{2}u)\f$ and \f$u_{FT} = 1 - \cos(\tfrac{\pi}{2}u)\f$ (orderly
/// recruitment: slow fibres first):
///  - activation heat: \f$\dot A = \phi\, m\,[A_{ST}\, r\, u_{ST} + A_{FT}(1-r)\, u_{FT}]\f$,
///    \f$A_{ST} = 40\f$, \f$A_{FT} = 133\f$ W/kg; the decay factor \f$\phi\f$ (a function of the
///    time since stimulation onset in the paper) is taken as 1, as in Anderson & Pandy (1999)
///    and OpenSim's probe — a stateless kernel has no stimulation clock;
///  - maintenance heat: \f$\dot M = m\, L(\tilde l^M)\,[M_{ST}\, r\, u_{ST} + M_{FT}(1-r)\,
///    u_{FT}]\f$, \f$M_{ST} = 74\f$, \f$M_{FT} = 111\f$ W/kg, with the piecewise-linear length
///    dependence L through (0, 0.5), (0.5, 0.5), (1, 1), (1.5, 0), constant outside;
///  - shortening heat: \f$\dot S = -\alpha\, v^M\f$ with
///    \f$\alpha = 0.16\,F_{CE,iso} + 0.18\,F_{CE}\f$ when shortening (\f$v^M \le 0\f$) and
///    \f$\alpha = 0.157\,F_{CE}\f$ when lengthening (so lengthening gives negative shortening
///    heat); F in N, v in m/s, \f$\alpha\f$ in N (the paper's force-dependent form). OpenSim's
///    probe uses the total fibre force (active + passive) for \f$F_{CE}\f$ here; this kernel uses
///    the contractile-element force, as in the paper. The alternative
///    `force_dependent_shortening = false` is OpenSim's \f$\alpha = 0.25(F_{CE} + F_{PE})\f$
///    when shortening, 0 when lengthening;
///  - mechanical work rate: \f$\dot W = -F_{CE}\, v^M\f$ (negative work included by default);
///  - if `forbid_negative_total_power`, \f$\dot S\f$ is raised so that
///    \f$\dot A + \dot M + \dot S + \dot W \ge 0\f$ (OpenSim; Constable et al. 1997);
///  - optionally the heat rate \f$\dot A + \dot M + \dot S\f$ is kept above 1 W/kg (Umberger et
///    al. 2003 p. 104; OpenSim enables this by default, Bhargava et al. do not have it).
///
/// **Smoothing** (all C-infinity, widths documented and configurable):
///  - the shortening/lengthening switch of \f$\alpha\f$ and the positive-work switch use
///    \f$H_w(v^M) = \tfrac12(1 + \tanh(v^M/w_v))\f$ with \f$w_v\f$ = `velocity_smoothing`
///    (default 1e-3 m/s). Since \f$\dot S = -\alpha v^M\f$ the blend changes \f$\dot S\f$ only for
///    \f$|v^M| \lesssim 3 w_v\f$ and \f$\dot S(0) = 0\f$ exactly;
///  - L uses softplus corners of width \f$w_l\f$ = `length_smoothing` (default 0.005, in
///    normalised length): it equals the piecewise-linear curve to below 1e-8 farther than
///    \f$0.1\f$ from a knot; at the knots the corner is rounded by at most
///    \f$|\Delta\text{slope}|\, w_l \ln 2\f$ (1.04 % of L at \f$\tilde l^M = 1\f$, where L = 1);
///  - the clamps use softplus of width `power_smoothing` (default 0.01 W per kg of muscle):
///    \f$\max(x, 0) \approx x + w\ln(1 + e^{-x/w})\f$, exact to \f$w e^{-x/w}\f$.
#include "bodies/metabolics/muscle_metabolics.hpp"
#include "engine/core/scalar.hpp"

namespace dynopt::bodies {

/// Model constants and options (defaults from Bhargava et al. 2004 where the paper has them).
struct Bhargava2004Parameters {
  double activation_constant_slow_twitch = 40.0;    ///< \f$A_{ST}\f$ (W/kg)
  double activation_constant_fast_twitch = 133.0;   ///< \f$A_{FT}\f$ (W/kg)
  double maintenance_constant_slow_twitch = 74.0;   ///< \f$M_{ST}\f$ (W/kg)
  double maintenance_constant_fast_twitch = 111.0;  ///< \f$M_{FT}\f$ (W/kg)
  bool force_dependent_shortening = true;     ///< paper's alpha (else OpenSim's 0.25 F)
  bool include_negative_work = true;          ///< keep \f$\dot W < 0\f$ when lengthening
  bool forbid_negative_total_power = true;    ///< raise \f$\dot S\f$ so the total is >= 0
  bool enforce_minimum_heat_rate = false;     ///< heat >= 1 W/kg (Umberger 2003)
  double velocity_smoothing = 1e-3;           ///< \f$w_v\f$ (m/s)
  double length_smoothing = 0.005;            ///< \f$w_l\f$ (normalised fibre length)
  double power_smoothing = 0.01;              ///< clamp width (W per kg of muscle)

  /// Throws InputError on non-positive smoothing widths or negative constants.
  void validate() const;
};

/// Smooth Bhargava et al. (2004) model (see file comment). Stateless, const, thread-safe.
class Bhargava2004Metabolics {
 public:
  explicit Bhargava2004Metabolics(const Bhargava2004Parameters& parameters = {});
  const Bhargava2004Parameters& parameters() const { return parameters_; }

  /// Rates (W) of one muscle.
  template <class T>
  MetabolicRates<T> calcRates(const MetabolicMuscleParameters& muscle,
                              const MetabolicInputs<T>& in) const;

  /// The maintenance length factor \f$L(\tilde l^M)\f$ as evaluated (smoothed).
  template <class T>
  T maintenanceLengthFactor(const T& norm_fiber_length) const;

 private:
  Bhargava2004Parameters parameters_;
};

#define DYNOPT_BHARGAVA_EXTERN(T)                                                          \
  extern template MetabolicRates<T> Bhargava2004Metabolics::calcRates<T>(                 \
      const MetabolicMuscleParameters&, const MetabolicInputs<T>&) const;                 \
  extern template T Bhargava2004Metabolics::maintenanceLengthFactor<T>(const T&) const;
DYNOPT_BHARGAVA_EXTERN(double)
DYNOPT_BHARGAVA_EXTERN(Dual)
DYNOPT_BHARGAVA_EXTERN(Dual2)
#undef DYNOPT_BHARGAVA_EXTERN

}  // namespace dynopt::bodies
