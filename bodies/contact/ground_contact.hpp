#pragma once
/// \file ground_contact.hpp
/// Smooth spring-damper contact of a point (or a sphere) against the ground plane y = h (world
/// frame, y up), with regularised Coulomb-Stribeck-viscous friction. Templated on the scalar.
///
/// **Normal force** (Hunt & Crossley 1975, *J Appl Mech* 42:440-445, with a smooth onset):
/// with penetration \f$\delta = h + r - p_y\f$ (m; positive inside the ground; r the sphere
/// radius, 0 for a point) and penetration rate \f$\dot\delta = -v_y\f$ (m/s),
/// \f[ F_N = k\, \delta_w^{\,n}\; D\!\left(1 + c\,\dot\delta\right), \qquad
///     \delta_w = w \ln\!\left(1 + e^{\delta/w}\right), \qquad
///     D(x) = \epsilon \ln\!\left(1 + e^{x/\epsilon}\right), \f]
/// k stiffness (N/m^n), n >= 1 exponent (1: linear spring, k in N/m; 1.5: Hertz-like), c
/// dissipation (s/m), w the penetration smoothing width (m) and \f$\epsilon\f$ (default 0.01) a
/// dimensionless width that keeps the damping factor positive during fast separation
/// (\f$\dot\delta < -1/c\f$), so the ground never pulls; D(x) = x to a relative
/// \f$e^{-x/\epsilon}\f$ (4e-44 at x = 1). Properties: \f$F_N\f$ is C-infinity in position and velocity;
/// \f$F_N(\delta = 0) = k (w\ln 2)^n\f$; for \f$\delta \gg w\f$ it equals the Hunt-Crossley
/// force \f$k\delta^n(1 + c\dot\delta)\f$ to a relative \f$n\,(w/\delta) e^{-\delta/w}\f$; above
/// the ground (\f$\delta = -d < 0\f$) it decays as \f$k (w e^{-d/w})^n\f$ — with the defaults
/// (k = 1e6 N/m, w = 1e-5 m) 0.067 N at 50 µm and 4.5e-4 N at 0.1 mm above the ground. The
/// width should stay well below the working penetration (k w must be small against the loads),
/// otherwise the smooth onset, not the spring, sets the contact stiffness.
///
/// **Friction** (tangential, opposing the slip velocity \f$\mathbf v_t = (v_x, 0, v_z)\f$):
/// continuous velocity-based model of Brown & McPhee (2016), "A continuous velocity-based
/// friction model for dynamics and control with physically meaningful parameters",
/// *J Comput Nonlinear Dyn* 11:054502:
/// \f[ \mu(s) = \mu_d \tanh\!\left(\frac{4 s}{v_t}\right)
///     + (\mu_s - \mu_d)\frac{s/v_t}{\left(\tfrac14 (s/v_t)^2 + \tfrac34\right)^2} + \mu_v s,
///     \qquad \mathbf F_t = -F_N\, \mu(s)\, \frac{\mathbf v_t}{s}, \f]
/// \f$s = \sqrt{v_x^2 + v_z^2 + \eta^2}\f$ the slip speed regularised by \f$\eta\f$ (m/s),
/// \f$v_t\f$ the transition velocity (m/s), \f$\mu_s\f$, \f$\mu_d\f$ static and dynamic
/// coefficients, \f$\mu_v\f$ viscous coefficient (s/m). The tanh regularises Coulomb friction
/// (99.93 % of \f$\mu_d\f$ at \f$s = v_t\f$), the rational term is the Stribeck peak
/// (\f$\mu(v_t) \approx \mu_s + \mu_v v_t\f$). Since \f$\mu(s)/s\f$ is smooth at s = 0 the force
/// is C-infinity through zero slip and vanishes there.
///
/// **Defaults** follow the Jumper model's OpenSim HuntCrossleyForce where they carry over
/// (models.md §3: \f$\mu_s = \mu_d = 0.9\f$, \f$\mu_v = 0.6\f$ s/m, \f$v_t = 0.1\f$ m/s, sphere
/// radius 0.01 m). OpenSim's stiffness 1e8 and dissipation 0.5 belong to a Hertzian sphere law
/// \f$\tfrac43 E\sqrt{R}\,\delta^{3/2}(1 + \tfrac32 c\dot\delta)\f$ (E = 1e8/2^{3/2} Pa for two
/// equal materials): with R = 0.01 m that is \f$k \approx 4.7\times10^6\f$ N/m^{1.5} for n = 1.5
/// and \f$c \approx 0.75\f$ s/m here. The linear default k = 1e6 N/m, c = 1 s/m matches the
/// architecture's example configuration; a 75-kg body standing on 10 points sinks about 74 µm.
///
/// Output force is in the world frame, applied to the body at the contact point
/// \f$\mathbf p - r\hat{\mathbf y}\f$ (the caller forms the moment about the body origin).
#include "engine/core/scalar.hpp"

namespace dynopt::bodies {

/// Typed parameters of one contact point / sphere (SI units).
struct GroundContactParameters {
  double stiffness = 1.0e6;              ///< k (N/m^n)
  double exponent = 1.0;                 ///< n (dimensionless, >= 1)
  double dissipation = 1.0;              ///< c (s/m)
  double penetration_smoothing = 1.0e-5; ///< w (m)
  double damping_smoothing = 0.01;       ///< \f$\epsilon\f$ (dimensionless)
  double static_friction = 0.9;          ///< \f$\mu_s\f$ (dimensionless)
  double dynamic_friction = 0.9;         ///< \f$\mu_d\f$ (dimensionless)
  double viscous_friction = 0.6;         ///< \f$\mu_v\f$ (s/m)
  double transition_velocity = 0.1;      ///< \f$v_t\f$ (m/s)
  double slip_regularisation = 1.0e-6;   ///< \f$\eta\f$ (m/s)
  double radius = 0.0;                   ///< r (m): 0 for a point
  double ground_height = 0.0;            ///< h (m): the plane y = h
};

/// Everything the contact law computes (world frame, SI units).
template <class T>
struct ContactOutputs {
  T penetration;           ///< \f$\delta\f$ (m), signed, positive inside the ground
  T smoothed_penetration;  ///< \f$\delta_w\f$ (m), > 0
  T penetration_rate;      ///< \f$\dot\delta\f$ (m/s)
  T normal_force;          ///< \f$F_N\f$ (N), >= 0
  T slip_speed;            ///< s (m/s), regularised
  T friction_coefficient;  ///< \f$\mu(s)\f$ (dimensionless)
  Vector3<T> contact_point;  ///< \f$\mathbf p - r\hat{\mathbf y}\f$ (m)
  Vector3<T> force;          ///< \f$(F_{t,x}, F_N, F_{t,z})\f$ (N), on the body
};

/// Smooth Hunt-Crossley ground contact with Brown-McPhee friction (see file comment).
class GroundContact {
 public:
  /// Validates (InputError on non-positive stiffness, widths or transition velocity, negative
  /// coefficients, exponent < 1).
  explicit GroundContact(const GroundContactParameters& parameters = {});
  const GroundContactParameters& parameters() const { return parameters_; }

  /// All outputs for the sphere centre (or point) position p_W (m) and the velocity v_W (m/s)
  /// of the body point in contact, both in the world frame.
  template <class T>
  ContactOutputs<T> calc(const Vector3<T>& p_W, const Vector3<T>& v_W) const;

  /// World-frame force (N) only.
  template <class T>
  Vector3<T> calcForce(const Vector3<T>& p_W, const Vector3<T>& v_W) const;

  /// Friction coefficient \f$\mu(s)\f$ at slip speed s (m/s).
  template <class T>
  T frictionCoefficient(const T& slip_speed) const;

 private:
  GroundContactParameters parameters_;
};

#define DYNOPT_GROUND_CONTACT_EXTERN(T)                                                        \
  extern template ContactOutputs<T> GroundContact::calc<T>(const Vector3<T>&, const Vector3<T>&) \
      const;                                                                                   \
  extern template Vector3<T> GroundContact::calcForce<T>(const Vector3<T>&, const Vector3<T>&)  \
      const;                                                                                   \
  extern template T GroundContact::frictionCoefficient<T>(const T&) const;
DYNOPT_GROUND_CONTACT_EXTERN(double)
DYNOPT_GROUND_CONTACT_EXTERN(Dual)
DYNOPT_GROUND_CONTACT_EXTERN(Dual2)
#undef DYNOPT_GROUND_CONTACT_EXTERN

}  // namespace dynopt::bodies
