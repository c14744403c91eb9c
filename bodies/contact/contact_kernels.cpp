/// \file contact_kernels.cpp
/// Validation of the contact parameters and explicit instantiations of the contact kernels for
/// double, Dual and Dual2 (the only translation unit that includes the _impl headers here).
#include <string>

#include "bodies/contact/ground_contact_impl.hpp"
#include "engine/core/error.hpp"

namespace dynopt::bodies {

namespace {

void require(bool ok, const std::string& what, double got) {
  if (!ok) throw InputError("contact: " + what + " (got " + std::to_string(got) + ")");
}

}  // namespace

GroundContact::GroundContact(const GroundContactParameters& p) : parameters_(p) {
  require(p.stiffness > 0.0, "stiffness must be > 0 N/m^n", p.stiffness);
  require(p.exponent >= 1.0, "exponent must be >= 1", p.exponent);
  require(p.dissipation >= 0.0, "dissipation must be >= 0 s/m", p.dissipation);
  require(p.penetration_smoothing > 0.0, "penetration_smoothing must be > 0 m",
          p.penetration_smoothing);
  require(p.damping_smoothing > 0.0, "damping_smoothing must be > 0", p.damping_smoothing);
  require(p.static_friction >= 0.0, "static_friction must be >= 0", p.static_friction);
  require(p.dynamic_friction >= 0.0, "dynamic_friction must be >= 0", p.dynamic_friction);
  require(p.viscous_friction >= 0.0, "viscous_friction must be >= 0 s/m", p.viscous_friction);
  require(p.transition_velocity > 0.0, "transition_velocity must be > 0 m/s",
          p.transition_velocity);
  require(p.slip_regularisation > 0.0, "slip_regularisation must be > 0 m/s",
          p.slip_regularisation);
  require(p.radius >= 0.0, "radius must be >= 0 m", p.radius);
}

#define DYNOPT_GROUND_CONTACT_INSTANTIATE(T)                                                  \
  template ContactOutputs<T> GroundContact::calc<T>(const Vector3<T>&, const Vector3<T>&) const; \
  template Vector3<T> GroundContact::calcForce<T>(const Vector3<T>&, const Vector3<T>&) const;  \
  template T GroundContact::frictionCoefficient<T>(const T&) const;
DYNOPT_GROUND_CONTACT_INSTANTIATE(double)
DYNOPT_GROUND_CONTACT_INSTANTIATE(Dual)
DYNOPT_GROUND_CONTACT_INSTANTIATE(Dual2)
#undef DYNOPT_GROUND_CONTACT_INSTANTIATE

}  // namespace dynopt::bodies
