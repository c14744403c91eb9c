/// \file model_file.cpp
/// Model YAML reader / writer (see model_file.hpp and configs/models/README.md).
///
/// The file schema is a set of small config structs with one `visit` each (engine/config's
/// strict reader and writer); this file converts between them and ModelDescription and checks
/// the cross references (bodies, coordinates, muscles) with the marks of the keys involved.
#include "bodies/models/model_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "bodies/contact/ground_contact.hpp"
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

namespace dynopt::bodies {

namespace {

using Vec = std::vector<double>;

void checkSize(const ConfigChecker& c, const char* key, const Vec& v, std::size_t n) {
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
    v("conditional", conditional, "-", "makes the point conditional (OpenSim ConditionalPathPoint)");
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
    v("damping_smoothing", p.damping_smoothing, "-", "epsilon", {.min = 0.0, .min_exclusive = true});
    v("static_friction", p.static_friction, "-", "mu_s", {.min = 0.0});
    v("dynamic_friction", p.dynamic_friction, "-", "mu_d", {.min = 0.0});
    v("viscous_friction", p.viscous_friction, "s/m", "mu_v", {.min = 0.0});
    v("transition_velocity", p.transition_velocity, "m/s", "v_t",
      {.min = 0.0, .min_exclusive = true});
    v("slip_regularisation", p.slip_regularisation, "m/s", "eta", {.min = 0.0, .min_exclusive = true});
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
// conversions

Eigen::Vector3d toVec3(const Vec& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
Vec fromVec3(const Eigen::Vector3d& v) { return {v(0), v(1), v(2)}; }

RigidTransform toFrame(const FrameCfg& f) {
  RigidTransform X;
  X.translation = toVec3(f.translation);
  if (f.rotation)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) X.rotation(i, j) = (*f.rotation)[i][j];
  if (f.orientation_xyz) X.rotation = RigidTransform::fromXYZ(toVec3(*f.orientation_xyz)).rotation;
  return X;
}

FrameCfg fromFrame(const RigidTransform& X) {
  FrameCfg f;
  f.translation = fromVec3(X.translation);
  if (X.rotation != Eigen::Matrix3d::Identity()) {
    f.rotation = std::vector<Vec>(3, Vec(3));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) (*f.rotation)[i][j] = X.rotation(i, j);
  }
  return f;
}

NaturalCubicSpline toSpline(const Vec& x, const Vec& y) { return NaturalCubicSpline(x, y); }

FunctionCfg fromFunction(const AxisFunction& a) {
  FunctionCfg f;
  f.type = a.kind;
  switch (a.kind) {
    case AxisFunction::Kind::Identity:
      break;
    case AxisFunction::Kind::Linear:
      f.slope = a.slope;
      f.offset = a.offset;
      break;
    case AxisFunction::Kind::Constant:
      f.value = a.offset;
      break;
    case AxisFunction::Kind::Spline:
      f.x = a.spline.knotsX();
      f.y = a.spline.knotsY();
      break;
  }
  return f;
}

AxisFunction toFunction(const FunctionCfg& f) {
  switch (f.type) {
    case AxisFunction::Kind::Identity:
      return AxisFunction::identity();
    case AxisFunction::Kind::Linear:
      return AxisFunction::linear(*f.slope, *f.offset);
    case AxisFunction::Kind::Constant:
      return AxisFunction::constant(*f.value);
    case AxisFunction::Kind::Spline:
      return AxisFunction::fromSpline(toSpline(*f.x, *f.y));
  }
  return {};
}

/// Removes null entries from maps (optional fields not set), recursively.
void pruneNulls(ConfigNode& n) {
  if (n.isMap()) {
    auto& es = n.entries();
    es.erase(std::remove_if(es.begin(), es.end(), [](const ConfigNode::Entry& e) {
               return e.value.isNull();
             }),
             es.end());
    for (auto& e : es) pruneNulls(e.value);
  } else if (n.isSequence()) {
    for (auto& i : n.items()) pruneNulls(i);
  }
}

/// Moves the keys in `keys` whose values agree in every item of `list` into a defaults map
/// (returned) and erases them from the items.
ConfigNode factorDefaults(ConfigNode& list, const std::vector<std::string>& keys) {
  ConfigNode defaults = ConfigNode::makeMap();
  if (list.items().size() < 2) return defaults;
  for (const std::string& k : keys) {
    const ConfigNode* first = list.items()[0].find(k);
    if (!first) continue;
    bool same = true;
    for (const ConfigNode& item : list.items()) {
      const ConfigNode* v = item.find(k);
      if (!v || !v->sameAs(*first)) same = false;
    }
    if (!same) continue;
    defaults.set(k, *first);
    for (ConfigNode& item : list.items()) item.erase(k);
  }
  return defaults;
}

template <class C>
std::vector<std::string> fieldKeys() {
  C c{};
  const ConfigNode n = writeStruct(c);
  return n.keys();
}

std::string wrapComment(const std::string& prefix, const std::string& text) {
  std::string out, line = "# " + prefix;
  bool has_word = false;
  std::istringstream is(text);
  std::string word;
  while (is >> word) {
    if (!has_word) {
      line += word;
      has_word = true;
    } else if (line.size() + 1 + word.size() > 99) {
      out += line + "\n";
      line = "#   " + word;
    } else {
      line += " " + word;
    }
  }
  return out + line + "\n";
}

// ---------------------------------------------------------------------------------------------
// reading

struct Reader {
  std::string file;
  SourceMap marks;
  ReadContext ctx;

  Reader() { ctx.marks = &marks; }

  template <class C>
  void readInto(const ConfigNode& n, C& c, const std::string& path) {
    readStruct(n, c, path, ctx);
  }
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    marks.fail(path, what);
  }
};

}  // namespace

ModelDescription parseModelYaml(const std::string& text, const std::string& file) {
  const ConfigNode root = parseYaml(text, file);
  Reader R;
  R.file = file;
  R.marks.setFallback(SourceMark{file, 1, 1});
  if (!root.isMap()) failType(root, "", "a map of model keys");

  static const std::vector<std::string> kKeys = {
      "name",   "credit",           "notes",    "gravity",           "bodies",
      "muscle_defaults", "muscles", "contact_defaults", "contacts", "coordinate_limits", "markers",
      "metabolics", "path_fitting", "path_surrogates"};
  for (const auto& e : root.entries()) {
    if (indexOf(kKeys, e.key) < 0) {
      std::string all;
      for (const auto& k : kKeys) all += (all.empty() ? "" : ", ") + k;
      failAt(e.key_mark, e.key,
             "unknown key '" + e.key + "'" + didYouMean(e.key, kKeys) + "; valid keys here: " + all);
    }
    R.marks.record(e.key, "", e.key_mark, e.value.mark());
  }
  const auto get = [&](const char* k) { return root.find(k); };

  ModelDescription d;
  if (const ConfigNode* n = get("name"))
    ConfigTraits<std::string>::read(*n, d.name, "name", R.ctx);
  else
    failAt(root.mark(), "name", "missing required key 'name' (model name)");
  if (const ConfigNode* n = get("credit")) ConfigTraits<std::string>::read(*n, d.credit, "credit", R.ctx);
  if (const ConfigNode* n = get("notes"))
    ConfigTraits<std::vector<std::string>>::read(*n, d.notes, "notes", R.ctx);
  if (const ConfigNode* n = get("gravity")) {
    Vec g;
    ConfigTraits<Vec>::read(*n, g, "gravity", R.ctx);
    if (g.size() != 3) R.fail("gravity", "expected 3 numbers (m/s^2)");
    d.gravity = toVec3(g);
  }

  // bodies and joints
  std::vector<BodyCfg> bodies;
  if (const ConfigNode* n = get("bodies")) ConfigTraits<std::vector<BodyCfg>>::read(*n, bodies, "bodies", R.ctx);
  std::vector<std::string> body_names, coord_names;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const BodyCfg& b = bodies[i];
    const std::string p = indexPath("bodies", i);
    if (b.name == "ground" || indexOf(body_names, b.name) >= 0)
      R.fail(joinPath(p, "name"), "body name '" + b.name + "' is 'ground' or not unique");
    if (b.joint.parent != "ground" && indexOf(body_names, b.joint.parent) < 0) {
      std::vector<std::string> cand = body_names;
      cand.push_back("ground");
      R.fail(joinPath(joinPath(p, "joint"), "parent"),
             "unknown parent body '" + b.joint.parent + "'" + didYouMean(b.joint.parent, cand) +
                 " (a parent must be 'ground' or a body listed earlier)");
    }
    BodyEntry be;
    be.body.name = b.name;
    be.body.mass = b.mass;
    be.body.com = toVec3(b.com);
    be.body.inertia.setZero();
    be.body.inertia.diagonal() = Eigen::Vector3d(b.inertia[0], b.inertia[1], b.inertia[2]);
    if (b.inertia.size() == 6) {
      be.body.inertia(0, 1) = be.body.inertia(1, 0) = b.inertia[3];
      be.body.inertia(0, 2) = be.body.inertia(2, 0) = b.inertia[4];
      be.body.inertia(1, 2) = be.body.inertia(2, 1) = b.inertia[5];
    }
    be.parent = b.joint.parent;
    JointSpec& js = be.joint;
    js.name = b.joint.name;
    js.type = b.joint.type;
    js.parent_frame = toFrame(b.joint.parent_frame);
    js.child_frame = toFrame(b.joint.child_frame);
    std::vector<std::string> joint_coords;
    for (std::size_t c = 0; c < b.joint.coordinates.size(); ++c) {
      const CoordinateCfg& cc = b.joint.coordinates[c];
      const std::string cp = indexPath(joinPath(joinPath(p, "joint"), "coordinates"), c);
      if (indexOf(coord_names, cc.name) >= 0)
        R.fail(joinPath(cp, "name"), "coordinate name '" + cc.name + "' is not unique");
      coord_names.push_back(cc.name);
      joint_coords.push_back(cc.name);
      js.coordinates.push_back({cc.name, cc.range.lower, cc.range.upper, cc.default_value});
    }
    if (b.joint.axes.size() > 6) R.fail(joinPath(joinPath(p, "joint"), "axes"), "at most 6 axes per joint");
    for (std::size_t a = 0; a < b.joint.axes.size(); ++a) {
      const AxisCfg& ac = b.joint.axes[a];
      const std::string ap = indexPath(joinPath(joinPath(p, "joint"), "axes"), a);
      TransformAxis ta;
      ta.motion = ac.motion;
      ta.axis = toVec3(ac.axis);
      if (!(ta.axis.norm() > 0.0)) R.fail(joinPath(ap, "axis"), "axis must be non-zero");
      ta.function = toFunction(ac.function);
      if (ac.coordinate) {
        ta.coordinate = indexOf(joint_coords, *ac.coordinate);
        if (ta.coordinate < 0)
          R.fail(joinPath(ap, "coordinate"),
                 "'" + *ac.coordinate + "' is not a coordinate of joint '" + js.name + "'" +
                     didYouMean(*ac.coordinate, joint_coords));
      }
      js.axes.push_back(ta);
    }
    for (std::size_t c = 0; c < js.coordinates.size(); ++c) {
      bool used = false;
      for (const auto& ta : js.axes) used = used || ta.coordinate == static_cast<int>(c);
      if (!used)
        R.fail(indexPath(joinPath(joinPath(p, "joint"), "coordinates"), c),
               "coordinate '" + js.coordinates[c].name + "' drives no axis of the joint");
    }
    body_names.push_back(b.name);
    d.bodies.push_back(std::move(be));
  }

  // muscles (defaults first)
  MuscleParamsCfg mdef;
  if (const ConfigNode* n = get("muscle_defaults")) R.readInto(*n, mdef, "muscle_defaults");
  if (const ConfigNode* n = get("muscles")) {
    if (!n->isSequence()) failType(*n, "muscles", "a list [...]");
    for (std::size_t i = 0; i < n->items().size(); ++i) {
      const std::string p = indexPath("muscles", i);
      const ConfigNode& item = n->items()[i];
      R.marks.record(p, "muscles", item.mark(), item.mark());
      MuscleCfg mc;
      mc.params = mdef;
      R.readInto(item, mc, p);
      MuscleSpec ms;
      ms.name = mc.name;
      for (const MuscleSpec& o : d.muscles)
        if (o.name == ms.name) R.fail(joinPath(p, "name"), "muscle name '" + ms.name + "' is not unique");
      ms.parameters = mc.params.p;
      ms.slow_twitch_fraction = mc.params.slow_twitch_fraction;
      ms.specific_tension = mc.params.specific_tension;
      try {
        HillMuscle check(ms.parameters);
      } catch (const InputError& e) {
        R.fail(p, e.what());
      }
      for (std::size_t k = 0; k < mc.path.size(); ++k) {
        const PathPointCfg& pc = mc.path[k];
        const std::string pp = indexPath(joinPath(p, "path"), k);
        if (indexOf(body_names, pc.body) < 0)
          R.fail(joinPath(pp, "body"),
                 "unknown body '" + pc.body + "'" + didYouMean(pc.body, body_names));
        PathPointSpec s;
        s.body = pc.body;
        s.location = toVec3(pc.location);
        if (pc.conditional) {
          s.conditional = true;
          s.coordinate = pc.conditional->coordinate;
          s.range_min = pc.conditional->range.lower;
          s.range_max = pc.conditional->range.upper;
          if (indexOf(coord_names, s.coordinate) < 0)
            R.fail(joinPath(joinPath(pp, "conditional"), "coordinate"),
                   "unknown coordinate '" + s.coordinate + "'" +
                       didYouMean(s.coordinate, coord_names));
        }
        if (pc.moving) {
          s.moving = true;
          s.coordinate = pc.moving->coordinate;
          if (indexOf(coord_names, s.coordinate) < 0)
            R.fail(joinPath(joinPath(pp, "moving"), "coordinate"),
                   "unknown coordinate '" + s.coordinate + "'" +
                       didYouMean(s.coordinate, coord_names));
          const std::optional<SplineCfg>* comp[3] = {&pc.moving->x, &pc.moving->y, &pc.moving->z};
          for (int c = 0; c < 3; ++c)
            if (*comp[c]) s.moving_location[c] = toSpline((*comp[c])->x, (*comp[c])->y);
        }
        if ((k == 0 || k + 1 == mc.path.size()) && s.conditional)
          R.fail(joinPath(pp, "conditional"), "the first and last points cannot be conditional");
        ms.path.push_back(std::move(s));
      }
      d.muscles.push_back(std::move(ms));
    }
  }

  // contacts
  ContactParamsCfg cdef;
  if (const ConfigNode* n = get("contact_defaults")) R.readInto(*n, cdef, "contact_defaults");
  if (const ConfigNode* n = get("contacts")) {
    if (!n->isSequence()) failType(*n, "contacts", "a list [...]");
    for (std::size_t i = 0; i < n->items().size(); ++i) {
      const std::string p = indexPath("contacts", i);
      const ConfigNode& item = n->items()[i];
      R.marks.record(p, "contacts", item.mark(), item.mark());
      ContactCfg cc;
      cc.params = cdef;
      R.readInto(item, cc, p);
      if (indexOf(body_names, cc.body) < 0)
        R.fail(joinPath(p, "body"), "unknown body '" + cc.body + "'" + didYouMean(cc.body, body_names));
      for (const ContactSpec& o : d.contacts)
        if (o.name == cc.name) R.fail(joinPath(p, "name"), "contact name '" + cc.name + "' is not unique");
      ContactSpec cs{cc.name, cc.body, toVec3(cc.location), cc.params.p};
      try {
        GroundContact check(cs.parameters);
      } catch (const InputError& e) {
        R.fail(p, e.what());
      }
      d.contacts.push_back(cs);
    }
  }

  if (const ConfigNode* n = get("coordinate_limits")) {
    std::vector<CoordinateLimitCfg> v;
    ConfigTraits<std::vector<CoordinateLimitCfg>>::read(*n, v, "coordinate_limits", R.ctx);
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (indexOf(coord_names, v[i].s.coordinate) < 0)
        R.fail(joinPath(indexPath("coordinate_limits", i), "coordinate"),
               "unknown coordinate '" + v[i].s.coordinate + "'" +
                   didYouMean(v[i].s.coordinate, coord_names));
      d.coordinate_limits.push_back(v[i].s);
    }
  }
  if (const ConfigNode* n = get("markers")) {
    std::vector<MarkerCfg> v;
    ConfigTraits<std::vector<MarkerCfg>>::read(*n, v, "markers", R.ctx);
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (indexOf(body_names, v[i].body) < 0)
        R.fail(joinPath(indexPath("markers", i), "body"),
               "unknown body '" + v[i].body + "'" + didYouMean(v[i].body, body_names));
      d.markers.push_back({v[i].name, v[i].body, toVec3(v[i].location)});
    }
  }
  if (const ConfigNode* n = get("metabolics")) {
    MetabolicsCfg m;
    R.readInto(*n, m, "metabolics");
    d.metabolics = m.s;
  }
  if (const ConfigNode* n = get("path_fitting")) {
    PathFitCfg f;
    R.readInto(*n, f, "path_fitting");
    d.path_fitting = f.o;
    for (const auto& [name, iv] : f.ranges.items) {
      if (indexOf(coord_names, name) < 0)
        R.fail(joinPath("path_fitting.ranges", name),
               "unknown coordinate '" + name + "'" + didYouMean(name, coord_names));
      if (!std::isfinite(iv.lower) || !std::isfinite(iv.upper) || !(iv.upper > iv.lower))
        R.fail(joinPath("path_fitting.ranges", name), "a fitting range needs finite min < max");
      d.path_fitting.ranges.push_back({name, iv.lower, iv.upper});
    }
  }
  if (const ConfigNode* n = get("path_surrogates")) {
    std::vector<SurrogateCfg> v;
    ConfigTraits<std::vector<SurrogateCfg>>::read(*n, v, "path_surrogates", R.ctx);
    std::vector<std::string> muscle_names;
    for (const MuscleSpec& m : d.muscles) muscle_names.push_back(m.name);
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string p = indexPath("path_surrogates", i);
      if (indexOf(muscle_names, v[i].s.muscle) < 0)
        R.fail(joinPath(p, "muscle"), "unknown muscle '" + v[i].s.muscle + "'" +
                                          didYouMean(v[i].s.muscle, muscle_names));
      for (const std::string& c : v[i].s.coordinates)
        if (indexOf(coord_names, c) < 0)
          R.fail(joinPath(p, "coordinates"),
                 "unknown coordinate '" + c + "'" + didYouMean(c, coord_names));
      std::vector<int> idx;
      for (const std::string& c : v[i].s.coordinates) idx.push_back(indexOf(coord_names, c));
      try {
        PathSurrogate check(v[i].s, idx);
      } catch (const InputError& e) {
        R.fail(p, e.what());
      }
      d.path_surrogates.push_back(v[i].s);
    }
  }
  // full skeleton validation (inertia, rotations, ...)
  try {
    (void)d.buildSkeleton();
  } catch (const InputError& e) {
    R.fail("bodies", e.what());
  }
  return d;
}

ModelDescription loadModelFile(const std::string& path) { return loadModelFile(path, {}); }

ModelDescription loadModelFile(const std::string& path, const ModelLoadOptions& options,
                               PathFitReport* report) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open model file");
  std::stringstream ss;
  ss << in.rdbuf();
  ModelDescription d = parseModelYaml(ss.str(), path);
  if (options.fit_paths && !d.muscles.empty()) {
    const PathFitReport r = fitPathSurrogates(d);
    if (report) *report = r;
  }
  return d;
}

std::string modelToYaml(const ModelDescription& d) {
  ConfigNode root = ConfigNode::makeMap();
  root.set("name", stringNode(d.name));
  root.set("credit", stringNode(d.credit));
  if (!d.notes.empty()) root.set("notes", ConfigTraits<std::vector<std::string>>::write(d.notes));
  root.set("gravity", ConfigTraits<Vec>::write(fromVec3(d.gravity)));

  ConfigNode bodies = ConfigNode::makeSequence();
  for (const BodyEntry& be : d.bodies) {
    BodyCfg b;
    b.name = be.body.name;
    b.mass = be.body.mass;
    b.com = fromVec3(be.body.com);
    const Eigen::Matrix3d& I = be.body.inertia;
    b.inertia = {I(0, 0), I(1, 1), I(2, 2)};
    if (I(0, 1) != 0.0 || I(0, 2) != 0.0 || I(1, 2) != 0.0)
      b.inertia.insert(b.inertia.end(), {I(0, 1), I(0, 2), I(1, 2)});
    const JointSpec& js = be.joint;
    b.joint.name = js.name;
    b.joint.type = js.type;
    b.joint.parent = be.parent;
    b.joint.parent_frame = fromFrame(js.parent_frame);
    b.joint.child_frame = fromFrame(js.child_frame);
    for (const Coordinate& c : js.coordinates)
      b.joint.coordinates.push_back({c.name, Interval{c.min_value, c.max_value}, c.default_value});
    for (const TransformAxis& a : js.axes) {
      AxisCfg ac;
      ac.motion = a.motion;
      ac.axis = fromVec3(a.axis);
      if (a.function.kind != AxisFunction::Kind::Constant && a.coordinate >= 0 &&
          a.coordinate < static_cast<int>(js.coordinates.size()))
        ac.coordinate = js.coordinates[a.coordinate].name;
      ac.function = fromFunction(a.function);
      b.joint.axes.push_back(ac);
    }
    ConfigNode n = writeStruct(b);
    pruneNulls(n);
    // compact: identity functions and identity child frames are the defaults
    ConfigNode* joint = n.find("joint");
    for (ConfigNode& ax : joint->find("axes")->items()) {
      const ConfigNode* f = ax.find("function");
      if (f && f->entries().size() == 1 && f->find("type")->scalar() == "identity")
        ax.erase("function");
    }
    bodies.push(n);
  }
  root.set("bodies", bodies);

  if (!d.muscles.empty()) {
    ConfigNode muscles = ConfigNode::makeSequence();
    for (const MuscleSpec& m : d.muscles) {
      MuscleCfg mc;
      mc.name = m.name;
      mc.params.p = m.parameters;
      mc.params.slow_twitch_fraction = m.slow_twitch_fraction;
      mc.params.specific_tension = m.specific_tension;
      for (const PathPointSpec& s : m.path) {
        PathPointCfg pc;
        pc.body = s.body;
        pc.location = fromVec3(s.location);
        if (s.conditional) pc.conditional = ConditionalCfg{s.coordinate, {s.range_min, s.range_max}};
        if (s.moving) {
          MovingCfg mv;
          mv.coordinate = s.coordinate;
          std::optional<SplineCfg>* comp[3] = {&mv.x, &mv.y, &mv.z};
          for (int c = 0; c < 3; ++c)
            if (s.moving_location[c])
              *comp[c] = SplineCfg{s.moving_location[c]->knotsX(), s.moving_location[c]->knotsY()};
          pc.moving = mv;
        }
        mc.path.push_back(pc);
      }
      ConfigNode n = writeStruct(mc);
      pruneNulls(n);
      muscles.push(n);
    }
    ConfigNode defaults = factorDefaults(muscles, fieldKeys<MuscleParamsCfg>());
    if (!defaults.entries().empty()) root.set("muscle_defaults", defaults);
    root.set("muscles", muscles);
  }
  if (!d.contacts.empty()) {
    ConfigNode contacts = ConfigNode::makeSequence();
    for (const ContactSpec& c : d.contacts) {
      ContactCfg cc;
      cc.name = c.name;
      cc.body = c.body;
      cc.location = fromVec3(c.location);
      cc.params.p = c.parameters;
      contacts.push(writeStruct(cc));
    }
    ConfigNode defaults = factorDefaults(contacts, fieldKeys<ContactParamsCfg>());
    if (!defaults.entries().empty()) root.set("contact_defaults", defaults);
    root.set("contacts", contacts);
  }
  if (!d.coordinate_limits.empty()) {
    ConfigNode lim = ConfigNode::makeSequence();
    for (const CoordinateLimitSpec& s : d.coordinate_limits) lim.push(writeStruct(CoordinateLimitCfg{s}));
    root.set("coordinate_limits", lim);
  }
  if (!d.markers.empty()) {
    ConfigNode mk = ConfigNode::makeSequence();
    for (const MarkerSpec& m : d.markers)
      mk.push(writeStruct(MarkerCfg{m.name, m.body, fromVec3(m.location)}));
    root.set("markers", mk);
  }
  root.set("metabolics", writeStruct(MetabolicsCfg{d.metabolics}));
  {
    PathFitCfg f;
    f.o = d.path_fitting;
    f.o.ranges.clear();
    for (const PathFitRange& r : d.path_fitting.ranges)
      f.ranges.items.emplace_back(r.coordinate, Interval{r.min, r.max});
    root.set("path_fitting", writeStruct(f));
  }
  if (!d.path_surrogates.empty()) {
    ConfigNode s = ConfigNode::makeSequence();
    for (const PathSurrogateSpec& p : d.path_surrogates) s.push(writeStruct(SurrogateCfg{p}));
    root.set("path_surrogates", s);
  }

  std::string header = "# dynopt model file: " + d.name + "\n";
  if (!d.credit.empty()) header += wrapComment("Credit: ", d.credit);
  for (const std::string& n : d.notes) header += wrapComment("Note: ", n);
  header +=
      "# Units: SI (m, kg, s, rad, N, Pa). Format and field units: configs/models/README.md\n"
      "# path_surrogates is a cache of fitted length polynomials, refitted on load when the\n"
      "# geometry or path_fitting no longer matches its geometry_hash.\n";
  return header + emitYaml(root);
}

void writeModelFile(const ModelDescription& model, const std::string& path) {
  const std::string text = modelToYaml(model);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path + ": cannot write model file");
  out << text;
  if (!out) throw InputError(path + ": error while writing model file");
}

// ---------------------------------------------------------------------------------------------
// comparison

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
    D.eq(p + ".joint.parent_frame.translation", j.parent_frame.translation, k.parent_frame.translation);
    D.eq(p + ".joint.child_frame.rotation", j.child_frame.rotation, k.child_frame.rotation);
    D.eq(p + ".joint.child_frame.translation", j.child_frame.translation, k.child_frame.translation);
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
    D.eq(p + ".tendon_strain_at_max_force", u.tendon_strain_at_max_force, v.tendon_strain_at_max_force);
    D.eq(p + ".shift_tendon_curve", u.shift_tendon_curve, v.shift_tendon_curve);
    D.eq(p + ".fiber_damping", u.fiber_damping, v.fiber_damping);
    D.eq(p + ".activation_time_constant", u.activation_time_constant, v.activation_time_constant);
    D.eq(p + ".deactivation_time_constant", u.deactivation_time_constant, v.deactivation_time_constant);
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
