/// \file model_difference.cpp
/// modelDifference (see model_file.hpp): the first field in which two model descriptions
/// differ.
#include "bodies/models/model_file.hpp"

namespace dynopt::bodies {


namespace {

struct Diff {
  std::string what;
  bool done() const { return !what.empty(); }
  template <class T>
  void eq(const std::string& path, const T& a, const T& b) {
    if (!done() && !(a == b)) what = path + " differs";
  }
  void spline(const std::string& path, const NaturalCubicSpline& a, const NaturalCubicSpline& b) {
    eq(path + ".x", a.knotsX(), b.knotsX());
    eq(path + ".y", a.knotsY(), b.knotsY());
  }
};

}  // namespace

std::string modelDifference(const ModelDescription& a, const ModelDescription& b) {
  Diff D;
  D.eq("name", a.name, b.name);
  D.eq("credit", a.credit, b.credit);
  D.eq("notes", a.notes, b.notes);
  D.eq("gravity", a.gravity, b.gravity);
  D.eq("bodies.size", a.bodies.size(), b.bodies.size());
  for (std::size_t i = 0; i < a.bodies.size() && !D.done(); ++i) {
    const auto &x = a.bodies[i], &y = b.bodies[i];
    const std::string p = "bodies[" + std::to_string(i) + "]";
    D.eq(p + ".name", x.body.name, y.body.name);
    D.eq(p + ".mass", x.body.mass, y.body.mass);
    D.eq(p + ".com", x.body.com, y.body.com);
    D.eq(p + ".inertia", x.body.inertia, y.body.inertia);
    D.eq(p + ".parent", x.parent, y.parent);
    const JointSpec &j = x.joint, &k = y.joint;
    D.eq(p + ".joint.name", j.name, k.name);
    D.eq(p + ".joint.type", j.type, k.type);
    D.eq(p + ".joint.parent_frame.rotation", j.parent_frame.rotation, k.parent_frame.rotation);
    D.eq(p + ".joint.parent_frame.translation", j.parent_frame.translation,
         k.parent_frame.translation);
    D.eq(p + ".joint.child_frame.rotation", j.child_frame.rotation, k.child_frame.rotation);
    D.eq(p + ".joint.child_frame.translation", j.child_frame.translation,
         k.child_frame.translation);
    D.eq(p + ".joint.coordinates.size", j.coordinates.size(), k.coordinates.size());
    for (std::size_t c = 0; c < j.coordinates.size() && !D.done(); ++c) {
      const std::string cp = p + ".joint.coordinates[" + std::to_string(c) + "]";
      D.eq(cp + ".name", j.coordinates[c].name, k.coordinates[c].name);
      D.eq(cp + ".min", j.coordinates[c].min_value, k.coordinates[c].min_value);
      D.eq(cp + ".max", j.coordinates[c].max_value, k.coordinates[c].max_value);
      D.eq(cp + ".default", j.coordinates[c].default_value, k.coordinates[c].default_value);
    }
    D.eq(p + ".joint.axes.size", j.axes.size(), k.axes.size());
    for (std::size_t c = 0; c < j.axes.size() && !D.done(); ++c) {
      const std::string ap = p + ".joint.axes[" + std::to_string(c) + "]";
      const TransformAxis &u = j.axes[c], &v = k.axes[c];
      D.eq(ap + ".motion", u.motion, v.motion);
      D.eq(ap + ".axis", u.axis, v.axis);
      D.eq(ap + ".function.kind", u.function.kind, v.function.kind);
      if (u.function.kind == AxisFunction::Kind::Linear) {
        D.eq(ap + ".function.slope", u.function.slope, v.function.slope);
        D.eq(ap + ".function.offset", u.function.offset, v.function.offset);
      }
      if (u.function.kind == AxisFunction::Kind::Constant)
        D.eq(ap + ".function.value", u.function.offset, v.function.offset);
      if (u.function.kind == AxisFunction::Kind::Spline)
        D.spline(ap + ".function", u.function.spline, v.function.spline);
      if (u.function.kind != AxisFunction::Kind::Constant)
        D.eq(ap + ".coordinate", u.coordinate, v.coordinate);
    }
  }
  D.eq("muscles.size", a.muscles.size(), b.muscles.size());
  for (std::size_t i = 0; i < a.muscles.size() && !D.done(); ++i) {
    const MuscleSpec &x = a.muscles[i], &y = b.muscles[i];
    const std::string p = "muscles[" + std::to_string(i) + "]";
    D.eq(p + ".name", x.name, y.name);
    const HillMuscleParameters &u = x.parameters, &v = y.parameters;
    D.eq(p + ".max_isometric_force", u.max_isometric_force, v.max_isometric_force);
    D.eq(p + ".optimal_fiber_length", u.optimal_fiber_length, v.optimal_fiber_length);
    D.eq(p + ".tendon_slack_length", u.tendon_slack_length, v.tendon_slack_length);
    D.eq(p + ".pennation_at_optimal", u.pennation_at_optimal, v.pennation_at_optimal);
    D.eq(p + ".max_contraction_velocity", u.max_contraction_velocity, v.max_contraction_velocity);
    D.eq(p + ".tendon_strain_at_max_force", u.tendon_strain_at_max_force,
         v.tendon_strain_at_max_force);
    D.eq(p + ".shift_tendon_curve", u.shift_tendon_curve, v.shift_tendon_curve);
    D.eq(p + ".passive_strain_at_max_force", u.passive_strain_at_max_force,
         v.passive_strain_at_max_force);
    D.eq(p + ".passive_force_scale", u.passive_force_scale, v.passive_force_scale);
    D.eq(p + ".fiber_damping", u.fiber_damping, v.fiber_damping);
    D.eq(p + ".activation_time_constant", u.activation_time_constant, v.activation_time_constant);
    D.eq(p + ".deactivation_time_constant", u.deactivation_time_constant,
         v.deactivation_time_constant);
    D.eq(p + ".activation_smoothing", u.activation_smoothing, v.activation_smoothing);
    D.eq(p + ".slow_twitch_fraction", x.slow_twitch_fraction, y.slow_twitch_fraction);
    D.eq(p + ".specific_tension", x.specific_tension, y.specific_tension);
    D.eq(p + ".path.size", x.path.size(), y.path.size());
    for (std::size_t k = 0; k < x.path.size() && !D.done(); ++k) {
      const PathPointSpec &s = x.path[k], &t = y.path[k];
      const std::string pp = p + ".path[" + std::to_string(k) + "]";
      D.eq(pp + ".body", s.body, t.body);
      D.eq(pp + ".location", s.location, t.location);
      D.eq(pp + ".conditional", s.conditional, t.conditional);
      D.eq(pp + ".moving", s.moving, t.moving);
      if (s.conditional || s.moving) D.eq(pp + ".coordinate", s.coordinate, t.coordinate);
      if (s.conditional) {
        D.eq(pp + ".range_min", s.range_min, t.range_min);
        D.eq(pp + ".range_max", s.range_max, t.range_max);
      }
      for (int c = 0; c < 3 && !D.done(); ++c) {
        D.eq(pp + ".moving_location.has", s.moving_location[c].has_value(),
             t.moving_location[c].has_value());
        if (s.moving_location[c] && t.moving_location[c])
          D.spline(pp + ".moving_location", *s.moving_location[c], *t.moving_location[c]);
      }
    }
  }
  D.eq("contacts.size", a.contacts.size(), b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size() && !D.done(); ++i) {
    const ContactSpec &x = a.contacts[i], &y = b.contacts[i];
    const std::string p = "contacts[" + std::to_string(i) + "]";
    D.eq(p + ".name", x.name, y.name);
    D.eq(p + ".body", x.body, y.body);
    D.eq(p + ".location", x.location, y.location);
    const GroundContactParameters &u = x.parameters, &v = y.parameters;
    D.eq(p + ".parameters",
         std::vector<double>{u.stiffness, u.exponent, u.dissipation, u.penetration_smoothing,
                             u.damping_smoothing, u.static_friction, u.dynamic_friction,
                             u.viscous_friction, u.transition_velocity, u.slip_regularisation,
                             u.radius, u.ground_height},
         std::vector<double>{v.stiffness, v.exponent, v.dissipation, v.penetration_smoothing,
                             v.damping_smoothing, v.static_friction, v.dynamic_friction,
                             v.viscous_friction, v.transition_velocity, v.slip_regularisation,
                             v.radius, v.ground_height});
  }
  D.eq("coordinate_limits.size", a.coordinate_limits.size(), b.coordinate_limits.size());
  for (std::size_t i = 0; i < a.coordinate_limits.size() && !D.done(); ++i) {
    const CoordinateLimitSpec &x = a.coordinate_limits[i], &y = b.coordinate_limits[i];
    const std::string p = "coordinate_limits[" + std::to_string(i) + "]";
    D.eq(p + ".coordinate", x.coordinate, y.coordinate);
    D.eq(p + ".values",
         std::vector<double>{x.stiffness, x.damping, x.rest, x.limit_lower, x.limit_upper,
                             x.limit_stiffness, x.limit_scale},
         std::vector<double>{y.stiffness, y.damping, y.rest, y.limit_lower, y.limit_upper,
                             y.limit_stiffness, y.limit_scale});
  }
  D.eq("markers.size", a.markers.size(), b.markers.size());
  for (std::size_t i = 0; i < a.markers.size() && !D.done(); ++i) {
    const std::string p = "markers[" + std::to_string(i) + "]";
    D.eq(p + ".name", a.markers[i].name, b.markers[i].name);
    D.eq(p + ".body", a.markers[i].body, b.markers[i].body);
    D.eq(p + ".location", a.markers[i].location, b.markers[i].location);
  }
  D.eq("metabolics.model", a.metabolics.model, b.metabolics.model);
  D.eq("metabolics.basal_rate", a.metabolics.basal_rate, b.metabolics.basal_rate);
  D.eq("metabolics.muscle_density", a.metabolics.muscle_density, b.metabolics.muscle_density);
  const PathFitOptions &f = a.path_fitting, &g = b.path_fitting;
  D.eq("path_fitting",
       std::vector<double>{f.tolerance, f.target_fraction, double(f.max_degree), f.samples_per_term,
                           double(f.min_fit_samples), double(f.validation_samples),
                           double(f.test_samples), f.switch_blend_width},
       std::vector<double>{g.tolerance, g.target_fraction, double(g.max_degree), g.samples_per_term,
                           double(g.min_fit_samples), double(g.validation_samples),
                           double(g.test_samples), g.switch_blend_width});
  D.eq("path_fitting.ranges.size", f.ranges.size(), g.ranges.size());
  for (std::size_t i = 0; i < f.ranges.size() && !D.done(); ++i) {
    D.eq("path_fitting.ranges.coordinate", f.ranges[i].coordinate, g.ranges[i].coordinate);
    D.eq("path_fitting.ranges.min", f.ranges[i].min, g.ranges[i].min);
    D.eq("path_fitting.ranges.max", f.ranges[i].max, g.ranges[i].max);
  }
  D.eq("path_surrogates.size", a.path_surrogates.size(), b.path_surrogates.size());
  for (std::size_t i = 0; i < a.path_surrogates.size() && !D.done(); ++i) {
    const PathSurrogateSpec &x = a.path_surrogates[i], &y = b.path_surrogates[i];
    const std::string p = "path_surrogates[" + std::to_string(i) + "]";
    D.eq(p + ".muscle", x.muscle, y.muscle);
    D.eq(p + ".coordinates", x.coordinates, y.coordinates);
    D.eq(p + ".center", x.center, y.center);
    D.eq(p + ".half_width", x.half_width, y.half_width);
    D.eq(p + ".degree", x.degree, y.degree);
    D.eq(p + ".coefficients", x.coefficients, y.coefficients);
    D.eq(p + ".geometry_hash", x.geometry_hash, y.geometry_hash);
    D.eq(p + ".max_error", x.max_error, y.max_error);
    D.eq(p + ".rms_error", x.rms_error, y.rms_error);
    D.eq(p + ".switch_max_error", x.switch_max_error, y.switch_max_error);
    D.eq(p + ".test_samples", x.test_samples, y.test_samples);
  }
  return D.what;
}


}  // namespace dynopt::bodies
