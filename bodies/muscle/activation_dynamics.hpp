#pragma once
/// \file activation_dynamics.hpp
/// First-order excitation-activation dynamics with a smooth activation/deactivation switch.
///
/// Source: De Groote et al. (2016), *Ann Biomed Eng* 44:2922-2936, Eqs. 1-2, after the
/// first-order model of Zajac (1989) with the activation-dependent time constants of
/// Winters (1995) / Thelen (2003):
/// \f[
///   \dot a = \left[\frac{f + \tfrac12}{\tau_a (0.5 + 1.5 a)}
///          + \frac{(0.5 + 1.5 a)(\tfrac12 - f)}{\tau_d}\right](e - a),
///   \qquad f = \tfrac12 \tanh\!\big(b (e - a)\big),
/// \f]
/// e = excitation, a = activation (both dimensionless, nominally in [0, 1]), \f$\tau_a\f$,
/// \f$\tau_d\f$ activation / deactivation time constants (s), b the switch sharpness
/// (dimensionless, per unit of e - a).
///
/// Defaults: \f$\tau_a = 15\f$ ms, \f$\tau_d = 60\f$ ms (De Groote et al. 2016). The paper and
/// the De Groote lab code use b = 0.1, for which \f$f \in [-0.05, 0.05]\f$ and the switch hardly
/// acts (both time constants are nearly averaged); OpenSim's DeGrooteFregly2016Muscle keeps 0.1
/// as its default for compatibility but recommends 10, which is the default here
/// (\f$f = \pm 0.38\f$ at |e - a| = 0.1, \f$\pm 0.5\f$ to 1e-4 at |e - a| = 0.5).
#include "engine/core/scalar.hpp"

namespace dynopt::bodies {

/// Smooth first-order activation dynamics \f$\dot a = f(e, a)\f$ (see file comment).
struct ActivationDynamics {
  double activation_time_constant = 0.015;    ///< \f$\tau_a\f$ (s)
  double deactivation_time_constant = 0.060;  ///< \f$\tau_d\f$ (s)
  double smoothing = 10.0;                    ///< b (dimensionless); paper value 0.1

  /// Throws InputError when a time constant or the smoothing is not positive.
  void validate() const;

  /// \f$\dot a\f$ (1/s) for excitation e and activation a (dimensionless).
  template <class T>
  T calcActivationRate(const T& excitation, const T& activation) const;
};

extern template double ActivationDynamics::calcActivationRate<double>(const double&,
                                                                      const double&) const;
extern template Dual ActivationDynamics::calcActivationRate<Dual>(const Dual&, const Dual&) const;
extern template Dual2 ActivationDynamics::calcActivationRate<Dual2>(const Dual2&,
                                                                    const Dual2&) const;

}  // namespace dynopt::bodies
