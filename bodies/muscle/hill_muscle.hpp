#pragma once
/// \file hill_muscle.hpp
/// Three-element Hill-type muscle in series with an elastic tendon, in the smooth formulation of
/// De Groote et al. (2016), with the normalised tendon force as the contraction state.
///
/// **Sources.** Architecture: F. E. Zajac (1989), "Muscle and tendon: properties, models,
/// scaling, and application to biomechanics and motor control", *Crit Rev Biomed Eng*
/// 17:359-411 (contractile element CE with force-length and force-velocity properties, a
/// parallel elastic element PE, pennation, an elastic tendon in series). Curves, tendon-force
/// state and the explicit / implicit forms: F. De Groote, A. L. Kinney, A. V. Rao,
/// B. J. Fregly (2016), *Ann Biomed Eng* 44:2922-2936 (formulations with \f$\tilde F^T\f$ as a
/// state; see muscle_curves.hpp for the curves).
///
/// **Symbols and units.** \f$F^M_o\f$ maximum isometric force (N); \f$l^M_o\f$ optimal fibre
/// length (m); \f$l^T_s\f$ tendon slack length (m); \f$\alpha_o\f$ pennation at optimal fibre
/// length (rad); \f$v_{max}\f$ maximum contraction velocity (\f$l^M_o\f$/s); \f$l^{MT}\f$,
/// \f$v^{MT}\f$ musculotendon length (m) and lengthening velocity (m/s); a activation;
/// \f$\tilde F^T = F^T / F^M_o\f$ normalised tendon force (the state). Velocities are positive
/// when lengthening.
///
/// **Equations** (for given a, \f$\tilde F^T\f$, \f$l^{MT}\f$, \f$v^{MT}\f$):
///  1. tendon length from the inverse tendon curve, \f$l^T = l^T_s f_T^{-1}(\tilde F^T)\f$;
///  2. constant-thickness pennation (height \f$h = l^M_o \sin\alpha_o\f$):
///     \f$l^M = \sqrt{h^2 + (l^{MT} - l^T)^2}\f$, \f$\cos\alpha = (l^{MT} - l^T)/l^M\f$;
///  3. fibre force
///     \f$F^M = F^M_o\,(a f_L(\tilde l^M) f_V(\tilde v^M) + f_{PE}(\tilde l^M) + \beta\tilde v^M)\f$
///     with fibre damping \f$\beta\f$ (dimensionless, in \f$F^M_o\f$ per unit normalised
///     velocity), and equilibrium \f$F^M \cos\alpha = F^T\f$;
///  4. kinematics: \f$v^M = (v^{MT} - v^T)\cos\alpha\f$ and
///     \f$\dot{\tilde F}{}^T = f_T'(\tilde l^T)\, v^T / l^T_s\f$ with
///     \f$f_T' = k_T(\tilde F^T + c_3 - \Delta)\f$.
///
/// *Explicit form* (calcExplicit): solve the equilibrium 3 for \f$\tilde v^M\f$ (a scalar,
/// strictly increasing equation when \f$\beta > 0\f$ or \f$a f_L > 0\f$; safeguarded Newton in
/// double, then one Newton step in `Dual` or two in `Dual2` so that first and second
/// derivatives follow the implicit function theorem exactly), then
/// \f$\dot{\tilde F}{}^T = k_T(\tilde F^T + c_3 - \Delta)\,(v^{MT} - v^M/\cos\alpha)/l^T_s\f$.
/// This is an ODE \f$\dot{\tilde F}{}^T = f(a, \tilde F^T, l^{MT}, v^{MT})\f$ usable by CVODES and
/// by explicit collocation.
///
/// *Implicit form* (calcImplicit): \f$\dot{\tilde F}{}^T\f$ is an extra control; fibre velocity
/// follows from 4 in closed form and the equilibrium residual
/// \f$r = (a f_L f_V + f_{PE} + \beta\tilde v^M)\cos\alpha - \tilde F^T\f$ (dimensionless) is
/// imposed as a path constraint r = 0 (De Groote 2016's fastest formulation).
///
/// **Domain.** \f$\tilde F^T > \Delta - c_3 \approx -0.25\f$ (inverse tendon curve) and
/// \f$l^{MT} > l^T\f$ (positive projected fibre length); plants should bound \f$\tilde F^T\f$ to
/// about [0, 5]. Outside, results are NaN or meaningless. With \f$\beta = 0\f$ the explicit form
/// needs \f$a f_L > 0\f$ (De Groote 2016 use a minimum activation); the default
/// \f$\beta = 0.01\f$ makes the force-velocity inversion well posed at zero activation.
#include "bodies/muscle/activation_dynamics.hpp"
#include "bodies/muscle/muscle_curves.hpp"
#include "engine/core/scalar.hpp"

namespace dynopt::bodies {

/// Typed parameters of one musculotendon unit (SI units; defaults are placeholders except the
/// shape parameters, which follow De Groote et al. 2016).
struct HillMuscleParameters {
  double max_isometric_force = 1000.0;        ///< \f$F^M_o\f$ (N)
  double optimal_fiber_length = 0.10;         ///< \f$l^M_o\f$ (m)
  double tendon_slack_length = 0.20;          ///< \f$l^T_s\f$ (m)
  double pennation_at_optimal = 0.0;          ///< \f$\alpha_o\f$ (rad), in [0, pi/2)
  double max_contraction_velocity = 10.0;     ///< \f$v_{max}\f$ (\f$l^M_o\f$ per s)
  double tendon_strain_at_max_force = 0.049;  ///< \f$\varepsilon_0\f$ (dimensionless)
  bool shift_tendon_curve = true;             ///< apply the MRS shift (muscle_curves.hpp)
  /// Passive fibre strain at which the passive force reaches \f$s F^M_o\f$, \f$e_0\f$
  /// (dimensionless; De Groote 2016: 0.6), PassiveForceLengthCurve.
  double passive_strain_at_max_force = 0.6;
  /// Scale \f$s\f$ of the passive fibre force (dimensionless, >= 0; 1 = De Groote 2016).
  double passive_force_scale = 1.0;
  double fiber_damping = 0.01;                ///< \f$\beta\f$ (dimensionless), >= 0
  double activation_time_constant = 0.015;    ///< \f$\tau_a\f$ (s)
  double deactivation_time_constant = 0.060;  ///< \f$\tau_d\f$ (s)
  double activation_smoothing = 10.0;         ///< tanh switch sharpness b (dimensionless)
};

/// Everything the muscle computes at one instant. Forces in N, lengths in m, velocities in m/s
/// (positive = lengthening), powers in W (positive = the element delivers work, i.e. shortening
/// under tension), normalised quantities dimensionless (velocity in \f$v_{max} l^M_o\f$).
template <class T>
struct MuscleOutputs {
  // tendon
  T norm_tendon_force;             ///< \f$\tilde F^T\f$ (input state, copied)
  T tendon_force;                  ///< \f$F^T = F^M_o \tilde F^T\f$ (N)
  T norm_tendon_length;            ///< \f$\tilde l^T\f$
  T tendon_length;                 ///< \f$l^T\f$ (m)
  T tendon_velocity;               ///< \f$v^T\f$ (m/s)
  T norm_tendon_force_derivative;  ///< \f$\dot{\tilde F}{}^T\f$ (1/s): result (explicit) or input
  // fibre
  T fiber_length;         ///< \f$l^M\f$ (m)
  T norm_fiber_length;    ///< \f$\tilde l^M\f$
  T fiber_velocity;       ///< \f$v^M\f$ (m/s)
  T norm_fiber_velocity;  ///< \f$\tilde v^M = v^M/(v_{max} l^M_o)\f$
  T cos_pennation;        ///< \f$\cos\alpha\f$
  T pennation_angle;      ///< \f$\alpha\f$ (rad)
  // curve values
  T active_force_length_multiplier;  ///< \f$f_L\f$
  T force_velocity_multiplier;       ///< \f$f_V\f$
  T passive_force_multiplier;        ///< \f$f_{PE}\f$
  // forces (along the fibre unless stated)
  T active_fiber_force;            ///< \f$F^M_o a f_L f_V\f$ (N): contractile element
  T isometric_active_fiber_force;  ///< \f$F^M_o a f_L\f$ (N): CE force at this a, l, v = 0
  T passive_fiber_force;           ///< \f$F^M_o f_{PE}\f$ (N)
  T damping_force;                 ///< \f$F^M_o \beta \tilde v^M\f$ (N)
  T fiber_force;                   ///< \f$F^M\f$ = active + passive + damping (N)
  T fiber_force_along_tendon;      ///< \f$F^M\cos\alpha\f$ (N)
  T equilibrium_residual;          ///< \f$(F^M\cos\alpha - F^T)/F^M_o\f$ (~0 in explicit form)
  // powers
  T active_fiber_power;   ///< \f$-F_{CE} v^M\f$ (W): contractile element
  T fiber_power;          ///< \f$-F^M v^M\f$ (W)
  T tendon_power;         ///< \f$-F^T v^T\f$ (W) (minus the rate of tendon strain energy)
  T musculotendon_power;  ///< \f$-F^T v^{MT}\f$ (W): power delivered to the skeleton
};

/// Smooth De Groote 2016 musculotendon unit with tendon-force state (see file comment).
/// Immutable after construction; all evaluations are const, allocation-free and thread-safe.
class HillMuscle {
 public:
  /// Validates (InputError on non-positive F0, lengths, vmax, strain, time constants, negative
  /// damping, or pennation outside [0, pi/2)) and precomputes derived constants.
  explicit HillMuscle(const HillMuscleParameters& parameters = {});

  const HillMuscleParameters& parameters() const { return parameters_; }
  const TendonForceLengthCurve& tendonCurve() const { return tendon_; }
  const PassiveForceLengthCurve& passiveCurve() const { return passive_; }
  const ActivationDynamics& activationDynamics() const { return activation_; }
  /// Constant fibre "height" \f$h = l^M_o\sin\alpha_o\f$ (m).
  double fiberHeight() const { return height_; }
  /// Maximum contraction velocity in m/s, \f$v_{max} l^M_o\f$.
  double maxContractionVelocity() const { return vmax_; }

  /// Explicit contraction dynamics: all outputs, including
  /// `norm_tendon_force_derivative` = \f$\dot{\tilde F}{}^T\f$ (1/s).
  /// \param activation a (dimensionless)
  /// \param norm_tendon_force \f$\tilde F^T\f$ (dimensionless)
  /// \param mt_length \f$l^{MT}\f$ (m)
  /// \param mt_velocity \f$v^{MT}\f$ (m/s)
  template <class T>
  MuscleOutputs<T> calcExplicit(const T& activation, const T& norm_tendon_force,
                                const T& mt_length, const T& mt_velocity) const;

  /// Implicit contraction dynamics: \f$\dot{\tilde F}{}^T\f$ (1/s) is given; the outputs hold
  /// the fibre state it implies and `equilibrium_residual` (to be driven to zero).
  template <class T>
  MuscleOutputs<T> calcImplicit(const T& activation, const T& norm_tendon_force,
                                const T& norm_tendon_force_derivative, const T& mt_length,
                                const T& mt_velocity) const;

  /// \f$\dot{\tilde F}{}^T\f$ only (1/s); same as calcExplicit(...).norm_tendon_force_derivative.
  template <class T>
  T calcNormTendonForceDerivative(const T& activation, const T& norm_tendon_force,
                                  const T& mt_length, const T& mt_velocity) const;

  /// Equilibrium residual only (dimensionless); same as calcImplicit(...).equilibrium_residual.
  template <class T>
  T calcImplicitResidual(const T& activation, const T& norm_tendon_force,
                         const T& norm_tendon_force_derivative, const T& mt_length,
                         const T& mt_velocity) const;

  /// Rigid-tendon form (Zajac 1989; an option for muscles whose tendon is short next to the
  /// fibre, \f$l^T_s / l^M_o \lesssim 1\f$): the tendon keeps its slack length, so
  /// \f$l^M\cos\alpha = l^{MT} - l^T_s\f$, \f$v^M = v^{MT}\cos\alpha\f$, and the tendon force
  /// is the fibre force along the tendon, \f$F^T = F^M\cos\alpha\f$ (`tendon_force`,
  /// `norm_tendon_force`); no contraction state and no velocity inversion. Tendon velocity,
  /// tendon power, `norm_tendon_force_derivative` and `equilibrium_residual` are zero. The
  /// pennation angle (an acos) is computed only if `with_angle`.
  /// \param activation a (dimensionless)
  /// \param mt_length \f$l^{MT}\f$ (m), must exceed \f$l^T_s\f$ when \f$\alpha_o = 0\f$
  /// \param mt_velocity \f$v^{MT}\f$ (m/s)
  template <class T>
  MuscleOutputs<T> calcRigid(const T& activation, const T& mt_length, const T& mt_velocity,
                             bool with_angle = true) const;

  /// \f$F^T\f$ (N) of the rigid-tendon form only; same as calcRigid(...).tendon_force.
  template <class T>
  T calcRigidTendonForce(const T& activation, const T& mt_length, const T& mt_velocity) const;

  /// Activation rate \f$\dot a\f$ (1/s), see ActivationDynamics.
  template <class T>
  T calcActivationRate(const T& excitation, const T& activation) const {
    return activation_.calcActivationRate(excitation, activation);
  }

  /// Normalised tendon force of the isometric equilibrium (fibre velocity zero, e.g. for initial
  /// states): the root of \f$(a f_L f_V(0) + f_{PE})\cos\alpha = \tilde F^T\f$ at musculotendon
  /// length \f$l^{MT}\f$ (m), by bisection to 1e-14. Double only. Throws InputError if
  /// \f$l^{MT}\f$ is too short for any equilibrium.
  double calcIsometricEquilibriumNormTendonForce(double activation, double mt_length) const;

 private:
  /// Lengths, pennation and force-length multipliers; the pennation angle itself (an acos)
  /// only if `with_angle` (the rates need just its cosine).
  template <class T>
  void calcLengths(const T& norm_tendon_force, const T& mt_length, MuscleOutputs<T>& out,
                   bool with_angle = true) const;
  /// Fibre length, pennation and force-length multipliers from the projected fibre length
  /// \f$l^M\cos\alpha\f$ (m).
  template <class T>
  void calcFiberGeometry(const T& projected, MuscleOutputs<T>& out, bool with_angle) const;
  /// Explicit form after calcLengths: solves for the normalised fibre velocity (returned) and
  /// sets out.tendon_velocity and out.norm_tendon_force_derivative.
  template <class T>
  T calcExplicitRate(const T& activation, const T& norm_tendon_force, const T& mt_velocity,
                     MuscleOutputs<T>& out) const;
  template <class T>
  void calcForces(const T& activation, const T& norm_fiber_velocity, const T& mt_velocity,
                  MuscleOutputs<T>& out) const;

  HillMuscleParameters parameters_;
  TendonForceLengthCurve tendon_;
  PassiveForceLengthCurve passive_;
  ActivationDynamics activation_;
  double height_ = 0.0;  ///< m
  double vmax_ = 1.0;    ///< m/s
};

#define DYNOPT_HILL_MUSCLE_EXTERN(T)                                                        \
  extern template MuscleOutputs<T> HillMuscle::calcExplicit<T>(const T&, const T&, const T&, \
                                                               const T&) const;             \
  extern template MuscleOutputs<T> HillMuscle::calcImplicit<T>(                             \
      const T&, const T&, const T&, const T&, const T&) const;                              \
  extern template T HillMuscle::calcNormTendonForceDerivative<T>(const T&, const T&,        \
                                                                 const T&, const T&) const; \
  extern template T HillMuscle::calcImplicitResidual<T>(const T&, const T&, const T&,       \
                                                        const T&, const T&) const;      \
  extern template MuscleOutputs<T> HillMuscle::calcRigid<T>(const T&, const T&, const T&,   \
                                                            bool) const;                  \
  extern template T HillMuscle::calcRigidTendonForce<T>(const T&, const T&, const T&) const;
DYNOPT_HILL_MUSCLE_EXTERN(double)
DYNOPT_HILL_MUSCLE_EXTERN(Dual)
DYNOPT_HILL_MUSCLE_EXTERN(Dual2)
#undef DYNOPT_HILL_MUSCLE_EXTERN

}  // namespace dynopt::bodies
