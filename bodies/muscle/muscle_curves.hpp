#pragma once
/// \file muscle_curves.hpp
/// Smooth Hill-type muscle and tendon characteristic curves of De Groote et al. (2016).
///
/// Source: F. De Groote, A. L. Kinney, A. V. Rao, B. J. Fregly (2016), "Evaluation of direct
/// collocation optimal control problem formulations for solving the muscle redundancy problem",
/// *Ann Biomed Eng* 44(10):2922-2936, doi:10.1007/s10439-016-1591-9, supplementary material
/// (curve coefficients below, printed there to three decimals). The musculotendon architecture
/// (Hill contractile element + parallel elastic element in series with an elastic tendon) is
/// that of F. E. Zajac (1989), *Crit Rev Biomed Eng* 17:359-411.
///
/// All quantities are normalised (dimensionless):
///  - \f$\tilde l^M = l^M / l^M_o\f$: fibre length over optimal fibre length;
///  - \f$\tilde v^M = v^M / (v_{max} l^M_o)\f$: fibre velocity over maximum contraction velocity,
///    **positive when lengthening**, so \f$\tilde v^M = -1\f$ is maximal shortening;
///  - \f$\tilde l^T = l^T / l^T_s\f$: tendon length over tendon slack length;
///  - forces are multiples of the maximum isometric force \f$F^M_o\f$.
///
/// Fit tolerance of the published curves at their defining points (not a smoothing error, the
/// coefficients are rounded fits): \f$f_L(1) = 0.99933\f$ (its maximum, 1.00047, lies at
/// \f$\tilde l^M = 1.014\f$), \f$f_V(0) = 1.00232\f$, \f$f_V(-1) = 0.01208\f$, so an
/// isometric, fully active fibre at optimal length develops \f$1.00165 F^M_o\f$.
#include "engine/core/scalar.hpp"

namespace dynopt::bodies {

/// Coefficients of the De Groote et al. (2016) curves (supplementary material, Eqs. S1-S4).
struct DeGroote2016Coefficients {
  /// Active force-length: three Gaussian-like terms
  /// \f$b_{1i}\exp\!\left(-\tfrac12 (\tilde l - b_{2i})^2 / (b_{3i} + b_{4i}\tilde l)^2\right)\f$.
  static constexpr double b[3][4] = {{0.815, 1.055, 0.162, 0.063},
                                     {0.433, 0.717, -0.030, 0.200},
                                     {0.100, 1.000, 0.354, 0.000}};
  /// Passive force-length: \f$k^{PE} = 4\f$, \f$e_0 = 0.6\f$ (passive strain at \f$F^M_o\f$).
  static constexpr double kpe = 4.0;
  static constexpr double e0 = 0.6;
  /// Force-velocity: \f$f_V = d_1 \operatorname{asinh}(d_2 \tilde v + d_3) + d_4\f$.
  static constexpr double d1 = -0.318;
  static constexpr double d2 = -8.149;
  static constexpr double d3 = -0.374;
  static constexpr double d4 = 0.886;
  /// Tendon force-length: \f$f_T = c_1 \exp(k_T(\tilde l^T - c_2)) - c_3\f$ (+ shift).
  static constexpr double c1 = 0.200;
  static constexpr double c2 = 0.995;
  static constexpr double c3 = 0.250;
  /// Stiffness used in the paper (kT = 35 gives a 4.74 % tendon strain at F0).
  static constexpr double kt_reference = 35.0;
};

/// Active force-length multiplier \f$f_L(\tilde l^M)\f$ (sum of three Gaussians; De Groote 2016
/// Eq. S2). Dimensionless; \f$f_L(1) = 0.99933\f$.
template <class T>
T activeForceLengthMultiplier(const T& norm_fiber_length);

/// Passive force-length multiplier (De Groote 2016 Eq. S3):
/// \f$f_{PE}(\tilde l^M) = \dfrac{e^{k^{PE}(\tilde l^M - 1)/e_0} - 1}{e^{k^{PE}} - 1}\f$.
/// Zero at \f$\tilde l^M = 1\f$, 1 at \f$\tilde l^M = 1 + e_0\f$; below optimal length it is
/// slightly negative, bounded by \f$-1/(e^{k^{PE}} - 1) = -0.0187\f$. This is the paper's form;
/// later De Groote lab code and OpenSim subtract the value at \f$\tilde l^M = 0.2\f$ instead,
/// which makes the curve vanish there but gives 0.018 at optimal length.
template <class T>
T passiveForceLengthMultiplier(const T& norm_fiber_length);

/// The passive force-length curve of one muscle: De Groote 2016 Eq. S3 with the strain at
/// maximum isometric force \f$e_0\f$ and an overall force scale \f$s\f$ as parameters,
/// \f$f_{PE}(\tilde l^M) = s\,\dfrac{e^{k^{PE}(\tilde l^M - 1)/e_0} - 1}{e^{k^{PE}} - 1}\f$
/// (\f$k^{PE} = 4\f$ fixed). Zero at \f$\tilde l^M = 1\f$ and \f$s\f$ at
/// \f$\tilde l^M = 1 + e_0\f$; the slope at optimal length is
/// \f$s\,k^{PE} / (e_0 (e^{k^{PE}} - 1)) = 0.124\,s/e_0\f$. A larger \f$e_0\f$ makes the fibre
/// more compliant (the curve is stretched along the length axis), \f$s\f$ scales the passive
/// force and its stiffness at every length. The defaults (\f$e_0 = 0.6\f$, \f$s = 1\f$) give
/// passiveForceLengthMultiplier bit for bit.
struct PassiveForceLengthCurve {
  double strain_at_max_force = DeGroote2016Coefficients::e0;  ///< \f$e_0\f$ (dimensionless)
  double scale = 1.0;                                         ///< \f$s\f$ (dimensionless)

  /// Curve with the given \f$e_0\f$ (> 0) and \f$s\f$ (>= 0).
  /// \throws InputError outside those ranges.
  static PassiveForceLengthCurve make(double strain_at_max_force, double scale);

  /// \f$f_{PE}(\tilde l^M)\f$ (dimensionless, in \f$F^M_o\f$).
  template <class T>
  T force(const T& norm_fiber_length) const;

 private:
  double k_ = DeGroote2016Coefficients::kpe / DeGroote2016Coefficients::e0;  ///< kPE / e0
};

/// Force-velocity multiplier (De Groote 2016 Eq. S4):
/// \f$f_V(\tilde v^M) = d_1 \ln\!\left(d_2\tilde v^M + d_3 + \sqrt{(d_2\tilde v^M + d_3)^2 + 1}
/// \right) + d_4\f$. Strictly increasing; \f$\tilde v^M > 0\f$ is lengthening.
template <class T>
T forceVelocityMultiplier(const T& norm_fiber_velocity);

/// Derivative \f$df_V/d\tilde v^M = d_1 d_2 / \sqrt{(d_2 \tilde v^M + d_3)^2 + 1}\f$ (> 0).
template <class T>
T forceVelocityMultiplierDerivative(const T& norm_fiber_velocity);

/// Closed-form inverse of \f$f_V\f$:
/// \f$\tilde v^M = \left(\sinh((f_V - d_4)/d_1) - d_3\right)/d_2\f$.
template <class T>
T forceVelocityMultiplierInverse(const T& force_velocity_multiplier);

/// Exponential tendon force-length curve of De Groote et al. (2016), Eq. S1, with the stiffness
/// set from a tendon strain at maximum isometric force and an optional shift.
///
/// \f$f_T(\tilde l^T) = c_1 e^{k_T (\tilde l^T - c_2)} - c_3 + \Delta\f$ with
/// \f$k_T = \ln\!\big((1 + c_3)/c_1\big) / (1 + \varepsilon_0 - c_2)\f$, so that the unshifted
/// curve reaches 1 at strain \f$\varepsilon_0\f$ (\f$\varepsilon_0 = 0.0474\f$ gives the paper's
/// kT = 35). The shift follows the De Groote lab's MuscleRedundancySolver (`getShift`): for a
/// stiffness other than 35 the curve is moved by
/// \f$\Delta = f_{T,35}(1) - f_{T,k_T}(1) = c_1(e^{35(1-c_2)} - e^{k_T(1 - c_2)})\f$ so that
/// \f$f_T(1) = -0.01175\f$ (the value of the paper's curve at slack length) for every stiffness.
/// For \f$\varepsilon_0 = 0.049\f$: kT = 33.94, \f$\Delta = 1.26\times10^{-3}\f$,
/// \f$f_T(1.049) = 1.00126\f$.
struct TendonForceLengthCurve {
  double stiffness = DeGroote2016Coefficients::kt_reference;  ///< kT (dimensionless)
  double shift = 0.0;                                         ///< \f$\Delta\f$ (dimensionless)

  /// Curve for a given strain at F0 (dimensionless, e.g. 0.049), optionally shifted.
  static TendonForceLengthCurve fromStrainAtMaxForce(double strain_at_max_force, bool shifted);

  /// Normalised tendon force \f$f_T(\tilde l^T)\f$.
  template <class T>
  T force(const T& norm_tendon_length) const;
  /// Inverse: \f$\tilde l^T = c_2 + \ln\!\big((\tilde F^T + c_3 - \Delta)/c_1\big)/k_T\f$,
  /// defined for \f$\tilde F^T > \Delta - c_3\f$ (about -0.25).
  template <class T>
  T normLength(const T& norm_tendon_force) const;
  /// Stiffness as a function of force, \f$df_T/d\tilde l^T = k_T(\tilde F^T + c_3 - \Delta)\f$.
  template <class T>
  T stiffnessAtForce(const T& norm_tendon_force) const;
  /// Smallest normalised force for which normLength is defined: \f$\Delta - c_3\f$.
  double minNormForce() const { return shift - DeGroote2016Coefficients::c3; }
};

#define DYNOPT_MUSCLE_CURVES_EXTERN(T)                                              \
  extern template T activeForceLengthMultiplier<T>(const T&);                      \
  extern template T passiveForceLengthMultiplier<T>(const T&);                     \
  extern template T PassiveForceLengthCurve::force<T>(const T&) const;             \
  extern template T forceVelocityMultiplier<T>(const T&);                          \
  extern template T forceVelocityMultiplierDerivative<T>(const T&);                \
  extern template T forceVelocityMultiplierInverse<T>(const T&);                   \
  extern template T TendonForceLengthCurve::force<T>(const T&) const;              \
  extern template T TendonForceLengthCurve::normLength<T>(const T&) const;         \
  extern template T TendonForceLengthCurve::stiffnessAtForce<T>(const T&) const;
DYNOPT_MUSCLE_CURVES_EXTERN(double)
DYNOPT_MUSCLE_CURVES_EXTERN(Dual)
DYNOPT_MUSCLE_CURVES_EXTERN(Dual2)
#undef DYNOPT_MUSCLE_CURVES_EXTERN

}  // namespace dynopt::bodies
