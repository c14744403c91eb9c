#pragma once
/// \file model_file_schema.hpp
/// The schema of the model YAML format (model_file.hpp), shared by its reader (model_file.cpp)
/// and writer (model_file_writer.cpp): one small config struct per section with one `visit`
/// each (engine/config/config_io.hpp: the strict reader, the writer and the field docs), the
/// name tables of the joint and axis enums, and the conversions between the structs and
/// ModelDescription. Not for use outside bodies/models.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "bodies/contact/ground_contact.hpp"
#include "bodies/models/model_description.hpp"
#include "bodies/muscle/hill_muscle.hpp"
#include "engine/config/config_io.hpp"
#include "engine/core/names.hpp"

namespace dynopt {

// enum name tables (YAML strings <-> enums)
template <>
struct EnumNames<bodies::JointType> {
  static constexpr std::array<std::pair<bodies::JointType, std::string_view>, 7> names{{
      {bodies::JointType::Custom, "custom"},
      {bodies::JointType::Free, "free"},
      {bodies::JointType::Ball, "ball"},
      {bodies::JointType::Universal, "universal"},
      {bodies::JointType::Hinge, "hinge"},
      {bodies::JointType::Slider, "slider"},
      {bodies::JointType::Weld, "weld"},
  }};
};
template <>
struct EnumNames<bodies::TransformAxis::Motion> {
  static constexpr std::array<std::pair<bodies::TransformAxis::Motion, std::string_view>, 2>
      names{{{bodies::TransformAxis::Motion::Rotation, "rotation"},
             {bodies::TransformAxis::Motion::Translation, "translation"}}};
};
template <>
struct EnumNames<bodies::AxisFunction::Kind> {
  static constexpr std::array<std::pair<bodies::AxisFunction::Kind, std::string_view>, 4> names{{
      {bodies::AxisFunction::Kind::Identity, "identity"},
      {bodies::AxisFunction::Kind::Linear, "linear"},
      {bodies::AxisFunction::Kind::Constant, "constant"},
      {bodies::AxisFunction::Kind::Spline, "spline"},
  }};
};

}  // namespace dynopt

namespace dynopt::bodies::model_yaml {

using Vec = std::vector<double>;

inline void checkSize(const ConfigChecker& c, const char* key, const Vec& v, std::size_t n) {
  if (v.size() != n)
    c.fail(key, "expected " + std::to_string(n) + " numbers, got " + std::to_string(v.size()));
}
template <class T>
void checkSize(const ConfigChecker& c, const char* key, const std::optional<T>& v, std::size_t n) {
  if (v) checkSize(c, key, *v, n);
}

// ---------------------------------------------------------------------------------------------
// schema structs

struct SplineCfg {
  Vec x, y;
  template <class V>
  void visit(V& v) {
    v("x", x, "rad or m", "knot abscissae of the natural cubic spline (increasing)",
      {.required = true});
    v("y", y, "m or rad", "knot values", {.required = true});
  }
  void validate(const ConfigChecker& c) const {
    if (y.size() != x.size()) c.fail("y", "x and y need the same number of knots");
    if (x.size() < 2) c.fail("x", "a spline needs at least two knots");
    for (std::size_t i = 1; i < x.size(); ++i)
      if (!(x[i] > x[i - 1])) c.fail("x", "knots must be strictly increasing");
  }
};

struct FrameCfg {
  Vec translation{0.0, 0.0, 0.0};
  std::optional<std::vector<Vec>> rotation;
  std::optional<Vec> orientation_xyz;
  template <class V>
  void visit(V& v) {
    v("translation", translation, "m", "frame origin, expressed in the body (parent) frame");
    v("rotation", rotation, "-", "rotation matrix as three rows (frame axes in body axes)");
    v("orientation_xyz", orientation_xyz, "rad",
      "body-fixed X-Y-Z angles, as OpenSim's orientation (alternative to rotation)");
  }
  void validate(const ConfigChecker& c) const {
    checkSize(c, "translation", translation, 3);
    checkSize(c, "orientation_xyz", orientation_xyz, 3);
    if (rotation) {
      if (rotation->size() != 3) c.fail("rotation", "expected three rows");
      for (const Vec& r : *rotation)
        if (r.size() != 3) c.fail("rotation", "each row needs three numbers");
    }
    if (rotation && orientation_xyz) c.fail("orientation_xyz", "give rotation or orientation_xyz");
  }
};

struct FunctionCfg {
  AxisFunction::Kind type = AxisFunction::Kind::Identity;
  std::optional<double> slope, offset, value;
  std::optional<Vec> x, y;
  template <class V>
  void visit(V& v) {
    v("type", type, "-", "identity (theta = q), linear, constant or spline");
    v("slope", slope, "rad/rad, m/rad, ...", "linear: theta = slope q + offset");
    v("offset", offset, "rad or m", "linear: theta = slope q + offset");
    v("value", value, "rad or m", "constant: theta");
    v("x", x, "rad or m", "spline: knot abscissae (coordinate values)");
    v("y", y, "rad or m", "spline: knot values (displacements)");
  }
  void validate(const ConfigChecker& c) const {
    using K = AxisFunction::Kind;
    const auto only = [&](bool ok, const char* key) {
      if (c.given(key) && !ok)
        c.fail(key, std::string("'") + key + "' does not apply to a function of type '" +
                        std::string(enumName(type)) + "'");
    };
    only(type == K::Linear, "slope");
    only(type == K::Linear, "offset");
    only(type == K::Constant, "value");
    only(type == K::Spline, "x");
    only(type == K::Spline, "y");
    if (type == K::Linear && (!slope || !offset)) c.fail("type", "linear needs slope and offset");
    if (type == K::Constant && !value) c.fail("type", "constant needs value");
    if (type == K::Spline) {
      if (!x || !y) c.fail("type", "spline needs x and y");
      if (x->size() != y->size() || x->size() < 2)
        c.fail("y", "spline needs x and y of the same size (>= 2)");
      for (std::size_t i = 1; i < x->size(); ++i)
        if (!((*x)[i] > (*x)[i - 1])) c.fail("x", "knots must be strictly increasing");
    }
  }
};

struct AxisCfg {
  TransformAxis::Motion motion = TransformAxis::Motion::Rotation;
  Vec axis;
  std::optional<std::string> coordinate;
  FunctionCfg function;
  template <class V>
  void visit(V& v) {
    v("motion", motion, "-", "rotation about or translation along the axis", {.required = true});
    v("axis", axis, "-", "axis in the frame left by the previous primitives (normalised)",
      {.required = true});
    v("coordinate", coordinate, "-", "driving coordinate of this joint (none for constant)");
    v("function", function, "-", "displacement as a function of the coordinate");
  }
  void validate(const ConfigChecker& c) const {
    checkSize(c, "axis", axis, 3);
    const bool constant = function.type == AxisFunction::Kind::Constant;
    if (constant && coordinate) c.fail("coordinate", "a constant axis has no coordinate");
    if (!constant && !coordinate) c.fail("axis", "a non-constant axis needs a coordinate");
  }
};

struct CoordinateCfg {
  std::string name;
  Interval range;
  double default_value = 0.0;
  template <class V>
  void visit(V& v) {
    v("name", name, "-", "coordinate name (unique in the model)", {.required = true});
    v("range", range, "rad or m", "[min, max] allowed values (also the path fitting range)");
    v("default", default_value, "rad or m", "default value");
  }
};

struct JointCfg {
  std::string name;
  JointType type = JointType::Custom;
  std::string parent;
  FrameCfg parent_frame, child_frame;
  std::vector<CoordinateCfg> coordinates;
  std::vector<AxisCfg> axes;
  template <class V>
  void visit(V& v) {
    v("name", name, "-", "joint name", {.required = true});
    v("type", type, "-", "informational: custom, free, ball, universal, hinge, slider, weld");
    v("parent", parent, "-", "parent body ('ground' or a body listed earlier)",
      {.required = true});
    v("parent_frame", parent_frame, "-", "joint frame F in the parent body");
    v("child_frame", child_frame, "-", "joint frame M in this body");
    v("coordinates", coordinates, "-", "coordinates of this joint, in q order");
    v("axes", axes, "-", "primitive transform axes, applied in order (at most 6)");
  }
};

struct BodyCfg {
  std::string name;
  double mass = 0.0;
  Vec com{0.0, 0.0, 0.0};
  Vec inertia{0.0, 0.0, 0.0};
  JointCfg joint;
  template <class V>
  void visit(V& v) {
    v("name", name, "-", "body name", {.required = true});
    v("mass", mass, "kg", "mass", {.min = 0.0});
    v("com", com, "m", "mass centre in the body frame");
    v("inertia", inertia, "kg m^2",
      "about the mass centre, body axes: [Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]");
    v("joint", joint, "-", "joint connecting the body to its parent", {.required = true});
  }
  void validate(const ConfigChecker& c) const {
    checkSize(c, "com", com, 3);
    if (inertia.size() != 3 && inertia.size() != 6)
      c.fail("inertia", "expected 3 or 6 numbers, got " + std::to_string(inertia.size()));
  }
};

struct ConditionalCfg {
  std::string coordinate;
  Interval range;
  template <class V>
  void visit(V& v) {
    v("coordinate", coordinate, "-", "coordinate deciding whether the point is active",
      {.required = true});
    v("range", range, "rad or m", "[min, max]: the point is active inside (ends included)",
      {.required = true});
  }
};

struct MovingCfg {
  std::string coordinate;
  std::optional<SplineCfg> x, y, z;
  template <class V>
  void visit(V& v) {
    v("coordinate", coordinate, "-", "coordinate driving the location", {.required = true});
    v("x", x, "m", "x location as a natural cubic spline of the coordinate (else fixed)");
    v("y", y, "m", "y location as a spline (else fixed)");
    v("z", z, "m", "z location as a spline (else fixed)");
  }
  void validate(const ConfigChecker& c) const {
    if (!x && !y && !z) c.fail("coordinate", "a moving point needs at least one of x, y, z");
  }
};

struct PathPointCfg {
  std::string body;
  Vec location{0.0, 0.0, 0.0};
  std::optional<ConditionalCfg> conditional;
  std::optional<MovingCfg> moving;
  template <class V>
  void visit(V& v) {
    v("body", body, "-", "body the point is fixed in", {.required = true});
    v("location", location, "m", "body frame (components given by moving splines ignored)");
    v("conditional", conditional, "-",
      "makes the point conditional (OpenSim ConditionalPathPoint)");
    v("moving", moving, "-", "makes the point moving (OpenSim MovingPathPoint)");
  }
  void validate(const ConfigChecker& c) const {
    checkSize(c, "location", location, 3);
    if (conditional && moving) c.fail("moving", "a point cannot be both conditional and moving");
  }
};

struct MuscleParamsCfg {
  HillMuscleParameters p;
  double slow_twitch_fraction = 0.5;
  double specific_tension = 0.25e6;
  template <class V>
  void visit(V& v) {
    v("max_isometric_force", p.max_isometric_force, "N", "F0", {.min = 0.0, .min_exclusive = true});
    v("optimal_fiber_length", p.optimal_fiber_length, "m", "l_opt",
      {.min = 0.0, .min_exclusive = true});
    v("tendon_slack_length", p.tendon_slack_length, "m", "l_ts",
      {.min = 0.0, .min_exclusive = true});
    v("pennation_at_optimal", p.pennation_at_optimal, "rad", "pennation angle at l_opt",
      {.min = 0.0, .max = 1.5707963267948966, .max_exclusive = true});
    v("max_contraction_velocity", p.max_contraction_velocity, "l_opt/s", "vmax",
      {.min = 0.0, .min_exclusive = true});
    v("tendon_strain_at_max_force", p.tendon_strain_at_max_force, "-",
      "tendon strain at F0", {.min = 0.0, .min_exclusive = true});
    v("shift_tendon_curve", p.shift_tendon_curve, "-", "apply the tendon curve shift");
    v("passive_strain_at_max_force", p.passive_strain_at_max_force, "-",
      "fibre strain (l/l_opt - 1, dimensionless) at which the passive fibre force reaches "
      "passive_force_scale x F0 (De Groote 2016: 0.6; larger = more compliant)",
      {.min = 0.0, .min_exclusive = true});
    v("passive_force_scale", p.passive_force_scale, "-",
      "scale of the passive fibre force and stiffness at every length (dimensionless; "
      "1 = De Groote 2016, 0 = no passive fibre force)",
      {.min = 0.0});
    v("fiber_damping", p.fiber_damping, "-", "fibre damping (F0 per normalised velocity)",
      {.min = 0.0});
    v("activation_time_constant", p.activation_time_constant, "s", "tau_a",
      {.min = 0.0, .min_exclusive = true});
    v("deactivation_time_constant", p.deactivation_time_constant, "s", "tau_d",
      {.min = 0.0, .min_exclusive = true});
    v("activation_smoothing", p.activation_smoothing, "-", "tanh switch sharpness b",
      {.min = 0.0, .min_exclusive = true});
    v("slow_twitch_fraction", slow_twitch_fraction, "-", "slow-twitch fibre fraction",
      {.min = 0.0, .max = 1.0});
    v("specific_tension", specific_tension, "Pa", "specific tension (muscle mass)",
      {.min = 0.0, .min_exclusive = true});
  }
};

struct MuscleCfg {
  std::string name;
  MuscleParamsCfg params;
  std::vector<PathPointCfg> path;
  template <class V>
  void visit(V& v) {
    v("name", name, "-", "muscle name (suffix _r / _l for the side)", {.required = true});
    params.visit(v);
    v("path", path, "-", "path points from origin to insertion", {.required = true});
  }
  void validate(const ConfigChecker& c) const {
    if (path.size() < 2) c.fail("path", "a muscle path needs at least two points");
  }
};

struct ContactParamsCfg {
  GroundContactParameters p;
  template <class V>
  void visit(V& v) {
    v("stiffness", p.stiffness, "N/m^n", "k", {.min = 0.0, .min_exclusive = true});
    v("exponent", p.exponent, "-", "n", {.min = 1.0});
    v("dissipation", p.dissipation, "s/m", "c", {.min = 0.0});
    v("penetration_smoothing", p.penetration_smoothing, "m", "w",
      {.min = 0.0, .min_exclusive = true});
    v("damping_smoothing", p.damping_smoothing, "-", "epsilon",
      {.min = 0.0, .min_exclusive = true});
    v("static_friction", p.static_friction, "-", "mu_s", {.min = 0.0});
    v("dynamic_friction", p.dynamic_friction, "-", "mu_d", {.min = 0.0});
    v("viscous_friction", p.viscous_friction, "s/m", "mu_v", {.min = 0.0});
    v("transition_velocity", p.transition_velocity, "m/s", "v_t",
      {.min = 0.0, .min_exclusive = true});
    v("slip_regularisation", p.slip_regularisation, "m/s", "eta",
      {.min = 0.0, .min_exclusive = true});
    v("radius", p.radius, "m", "sphere radius (0: point)", {.min = 0.0});
    v("ground_height", p.ground_height, "m", "height h of the ground plane y = h");
  }
};

struct ContactCfg {
  std::string name, body;
  Vec location{0.0, 0.0, 0.0};
  ContactParamsCfg params;
  template <class V>
  void visit(V& v) {
    v("name", name, "-", "contact name", {.required = true});
    v("body", body, "-", "body the sphere is fixed in", {.required = true});
    v("location", location, "m", "sphere centre in the body frame");
    params.visit(v);
  }
  void validate(const ConfigChecker& c) const { checkSize(c, "location", location, 3); }
};

struct MarkerCfg {
  std::string name, body;
  Vec location{0.0, 0.0, 0.0};
  template <class V>
  void visit(V& v) {
    v("name", name, "-", "marker name", {.required = true});
    v("body", body, "-", "body the marker is fixed in", {.required = true});
    v("location", location, "m", "position in the body frame");
  }
  void validate(const ConfigChecker& c) const { checkSize(c, "location", location, 3); }
};

struct CoordinateLimitCfg {
  CoordinateLimitSpec s;
  template <class V>
  void visit(V& v) {
    v("coordinate", s.coordinate, "-", "coordinate", {.required = true});
    v("stiffness", s.stiffness, "N m/rad", "linear stiffness about rest", {.min = 0.0});
    v("damping", s.damping, "N m s/rad", "damping", {.min = 0.0});
    v("rest", s.rest, "rad", "rest value");
    v("limit_lower", s.limit_lower, "rad", "lower limit where the limit spring starts");
    v("limit_upper", s.limit_upper, "rad", "upper limit where the limit spring starts");
    v("limit_stiffness", s.limit_stiffness, "N m", "exponential limit spring scale", {.min = 0.0});
    v("limit_scale", s.limit_scale, "rad", "e-folding length of the limit spring",
      {.min = 0.0, .min_exclusive = true});
  }
};

struct MetabolicsCfg {
  MetabolicSettings s;
  template <class V>
  void visit(V& v) {
    v("model", s.model, "-", "bhargava2004 or umberger2003");
    v("basal_rate", s.basal_rate, "W/kg", "basal metabolic rate per body mass", {.min = 0.0});
    v("muscle_density", s.muscle_density, "kg/m^3", "muscle density",
      {.min = 0.0, .min_exclusive = true});
  }
  void validate(const ConfigChecker& c) const {
    if (s.model != "bhargava2004" && s.model != "umberger2003")
      c.fail("model", "unknown metabolic model '" + s.model + "'" +
                          didYouMean(s.model, {"bhargava2004", "umberger2003"}) +
                          "; expected bhargava2004 or umberger2003");
  }
};

struct PathFitCfg {
  PathFitOptions o;
  NamedList<Interval> ranges;
  template <class V>
  void visit(V& v) {
    v("tolerance", o.tolerance, "m", "required max length error of the surrogates",
      {.min = 0.0, .min_exclusive = true});
    v("target_fraction", o.target_fraction, "-", "validation error target (x tolerance)",
      {.min = 0.0, .max = 1.0, .min_exclusive = true});
    v("max_degree", o.max_degree, "-", "max total degree (0: automatic)",
      {.min = 0, .max = PathSurrogate::kMaxDegree});
    v("samples_per_term", o.samples_per_term, "-", "fit samples per polynomial term",
      {.min = 1.0});
    v("min_fit_samples", o.min_fit_samples, "-", "minimum fit samples", {.min = 1});
    v("validation_samples", o.validation_samples, "-", "validation samples", {.min = 1});
    v("test_samples", o.test_samples, "-", "random test samples", {.min = 1});
    v("switch_blend_width", o.switch_blend_width, "rad or m",
      "half-width of the band blending conditional points in smoothly (0: no blending)",
      {.min = 0.0});
    v("ranges", ranges, "rad or m", "narrowed fitting range per coordinate: name: [min, max]");
  }
};

struct SurrogateCfg {
  PathSurrogateSpec s;
  template <class V>
  void visit(V& v) {
    v("muscle", s.muscle, "-", "muscle name", {.required = true});
    v("coordinates", s.coordinates, "-", "spanned coordinates (variable order)");
    v("center", s.center, "rad or m", "box centre per coordinate");
    v("half_width", s.half_width, "rad or m", "box half-width per coordinate");
    v("degree", s.degree, "-", "total degree", {.min = 0, .max = PathSurrogate::kMaxDegree});
    v("coefficients", s.coefficients, "m", "Chebyshev coefficients (canonical order)");
    v("geometry_hash", s.geometry_hash, "-", "hash of the geometry and fit settings");
    v("max_error", s.max_error, "m",
      "max length error on the test sample (outside the blend bands)", {.min = 0.0});
    v("rms_error", s.rms_error, "m", "RMS length error on the test sample", {.min = 0.0});
    v("switch_max_error", s.switch_max_error, "m",
      "max length error inside the conditional-point blend bands", {.min = 0.0});
    v("test_samples", s.test_samples, "-", "test sample size", {.min = 0});
  }
};

// ---------------------------------------------------------------------------------------------
// conversions (model_file_schema.cpp)

Eigen::Vector3d toVec3(const Vec& v);
Vec fromVec3(const Eigen::Vector3d& v);
RigidTransform toFrame(const FrameCfg& f);
FrameCfg fromFrame(const RigidTransform& X);
NaturalCubicSpline toSpline(const Vec& x, const Vec& y);
FunctionCfg fromFunction(const AxisFunction& a);
AxisFunction toFunction(const FunctionCfg& f);

}  // namespace dynopt::bodies::model_yaml
