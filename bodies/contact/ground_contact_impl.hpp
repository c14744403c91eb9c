#pragma once
/// \file ground_contact_impl.hpp
/// Template bodies of GroundContact; included only by contact_kernels.cpp.
#include <cmath>

#include "bodies/contact/ground_contact.hpp"
#include "bodies/muscle/smooth_math.hpp"

namespace dynopt::bodies {

template <class T>
T GroundContact::frictionCoefficient(const T& s) const {
  using std::tanh;
  const GroundContactParameters& p = parameters_;
  const T x = s / p.transition_velocity;
  const T q = 0.25 * x * x + 0.75;
  return T(p.dynamic_friction * tanh(4.0 * x) +
           (p.static_friction - p.dynamic_friction) * x / (q * q) + p.viscous_friction * s);
}

template <class T>
ContactOutputs<T> GroundContact::calc(const Vector3<T>& p_W, const Vector3<T>& v_W) const {
  using std::exp;
  using std::log;
  using std::sqrt;
  const GroundContactParameters& p = parameters_;
  ContactOutputs<T> o;
  o.contact_point = p_W;
  o.contact_point(1) -= p.radius;

  // normal: smooth Hunt-Crossley
  o.penetration = (p.ground_height + p.radius) - p_W(1);
  o.penetration_rate = -v_W(1);
  o.smoothed_penetration = softplus(o.penetration, p.penetration_smoothing);
  T spring;
  if (p.exponent == 1.0) {
    spring = p.stiffness * o.smoothed_penetration;
  } else if (value(o.smoothed_penetration) > 1e-300) {
    // Hunt-Crossley's usual 3/2 power: one sqrt instead of exp(1.5 log(.))
    if (p.exponent == 1.5)
      spring = p.stiffness * (o.smoothed_penetration * sqrt(o.smoothed_penetration));
    else
      spring = p.stiffness * exp(p.exponent * log(o.smoothed_penetration));
  } else {
    spring = T(0.0);  // underflow far above the ground: force and derivatives vanish
  }
  const T damping = 1.0 + p.dissipation * o.penetration_rate;
  const T damping_pos = softplus(damping, p.damping_smoothing);
  o.normal_force = spring * damping_pos;

  // friction: Brown & McPhee (2016), regularised slip speed
  const T vx = v_W(0);
  const T vz = v_W(2);
  o.slip_speed = sqrt(vx * vx + vz * vz + p.slip_regularisation * p.slip_regularisation);
  o.friction_coefficient = frictionCoefficient(o.slip_speed);
  const T scale = -o.normal_force * o.friction_coefficient / o.slip_speed;
  o.force(0) = scale * vx;
  o.force(1) = o.normal_force;
  o.force(2) = scale * vz;
  return o;
}

template <class T>
Vector3<T> GroundContact::calcForce(const Vector3<T>& p_W, const Vector3<T>& v_W) const {
  return calc(p_W, v_W).force;
}

}  // namespace dynopt::bodies
