/// \file osim_import.cpp
/// OpenSim 4 XML importer (see osim_import.hpp).
#include "bodies/models/osim_import.hpp"
#include "bodies/models/passive_moments.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "bodies/models/model_file.hpp"
#include "bodies/models/model_paths.hpp"
#include "bodies/models/model_summary.hpp"
#include "engine/config/config_io.hpp"
#include "engine/core/error.hpp"
#include "engine/core/names.hpp"

namespace dynopt::bodies {

namespace {

using tinyxml2::XMLElement;

struct Ctx {
  std::string file;
  std::vector<std::string>* warnings = nullptr;

  [[noreturn]] void fail(const XMLElement* e, const std::string& what) const {
    std::string where = file;
    if (e) {
      where += ":" + std::to_string(e->GetLineNum());
      where += ": <" + std::string(e->Name()) + ">";
      if (const char* n = e->Attribute("name")) where += " '" + std::string(n) + "'";
    }
    throw InputError(where + ": " + what);
  }
  void warn(const XMLElement* e, const std::string& what) const {
    if (!warnings) return;
    std::string w = std::filesystem::path(file).filename().string();
    if (e) {
      w += ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() + ">";
      if (const char* n = e->Attribute("name")) w += " '" + std::string(n) + "'";
    }
    warnings->push_back(w + ": " + what);
  }
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

const XMLElement* child(const XMLElement* e, const char* name) {
  return e ? e->FirstChildElement(name) : nullptr;
}

std::string text(const XMLElement* e) {
  if (!e || !e->GetText()) return "";
  return trim(e->GetText());
}

std::string nameOf(const XMLElement* e) {
  const char* n = e->Attribute("name");
  return n ? n : "";
}

std::vector<double> numbers(const Ctx& c, const XMLElement* e) {
  std::vector<double> v;
  const std::string t = text(e);
  const char* p = t.c_str();
  char* end = nullptr;
  while (*p) {
    const double x = std::strtod(p, &end);
    if (end == p) c.fail(e, "expected numbers, got '" + t + "'");
    v.push_back(x);
    p = end;
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
  }
  return v;
}

double number(const Ctx& c, const XMLElement* parent, const char* name, double fallback,
              bool required = false) {
  const XMLElement* e = child(parent, name);
  if (!e) {
    if (required) c.fail(parent, std::string("missing <") + name + ">");
    return fallback;
  }
  const auto v = numbers(c, e);
  if (v.size() != 1) c.fail(e, "expected one number");
  return v[0];
}

Eigen::Vector3d vec3(const Ctx& c, const XMLElement* parent, const char* name,
                     const Eigen::Vector3d& fallback = Eigen::Vector3d::Zero()) {
  const XMLElement* e = child(parent, name);
  if (!e) return fallback;
  const auto v = numbers(c, e);
  if (v.size() != 3) c.fail(e, "expected three numbers");
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

/// Last component of an OpenSim component path ("/bodyset/femur_r" -> "femur_r").
std::string lastComponent(const std::string& path) {
  const auto k = path.find_last_of('/');
  return k == std::string::npos ? path : path.substr(k + 1);
}

/// Body named by a frame path: "/bodyset/X" or "/ground" (offset frames inside bodies are not
/// supported for points and contacts).
std::string bodyOfPath(const Ctx& c, const XMLElement* e, const std::string& path) {
  if (path == "/ground" || path == "ground" || path == "../ground") return "ground";
  const std::string prefix = "/bodyset/";
  if (path.rfind(prefix, 0) == 0 && path.find('/', prefix.size()) == std::string::npos)
    return path.substr(prefix.size());
  if (path.find('/') == std::string::npos) return path;
  c.fail(e, "frame '" + path + "' is not a body (offset frames are not supported here)");
}

std::vector<const XMLElement*> objects(const XMLElement* set) {
  std::vector<const XMLElement*> out;
  const XMLElement* o = child(set, "objects");
  for (const XMLElement* e = o ? o->FirstChildElement() : nullptr; e; e = e->NextSiblingElement())
    out.push_back(e);
  return out;
}

/// Function element of a TransformAxis / moving point component (OpenSim 4 puts the typed
/// element directly, older files wrap it in <function>).
const XMLElement* functionElement(const XMLElement* parent) {
  if (const XMLElement* f = child(parent, "function")) return f->FirstChildElement();
  for (const XMLElement* e = parent->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string n = e->Name();
    if (n == "LinearFunction" || n == "Constant" || n == "SimmSpline" ||
        n == "NaturalCubicSpline" || n == "PolynomialFunction" || n == "MultiplierFunction" ||
        n == "GCVSpline" || n == "PiecewiseLinearFunction" || n == "PiecewiseConstantFunction" ||
        n == "StepFunction" || n == "Sine" || n == "LinearFunction")
      return e;
  }
  return nullptr;
}

AxisFunction parseFunction(const Ctx& c, const XMLElement* f) {
  const std::string n = f->Name();
  if (n == "LinearFunction") {
    const auto v = numbers(c, child(f, "coefficients"));
    if (v.size() != 2) c.fail(f, "LinearFunction needs two coefficients");
    if (v[0] == 1.0 && v[1] == 0.0) return AxisFunction::identity();
    return AxisFunction::linear(v[0], v[1]);
  }
  if (n == "Constant") return AxisFunction::constant(number(c, f, "value", 0.0, true));
  if (n == "SimmSpline" || n == "NaturalCubicSpline") {
    const auto x = numbers(c, child(f, "x"));
    const auto y = numbers(c, child(f, "y"));
    if (x.size() != y.size() || x.size() < 2) c.fail(f, "spline needs matching x and y (>= 2)");
    try {
      return AxisFunction::fromSpline(NaturalCubicSpline(x, y));
    } catch (const InputError& e) {
      c.fail(f, e.what());
    }
  }
  if (n == "PolynomialFunction") {
    const auto v = numbers(c, child(f, "coefficients"));
    if (v.size() == 2) return AxisFunction::linear(v[0], v[1]);  // highest order first
    if (v.size() == 1) return AxisFunction::constant(v[0]);
  }
  c.fail(f, "unsupported function type (LinearFunction, Constant, SimmSpline, "
            "NaturalCubicSpline are supported)");
}

/// Natural spline equivalent of a point-location function (nullopt: constant, value in `c0`).
std::optional<NaturalCubicSpline> locationFunction(const Ctx& c, const XMLElement* f, double& c0) {
  const AxisFunction a = parseFunction(c, f);
  switch (a.kind) {
    case AxisFunction::Kind::Constant:
      c0 = a.offset;
      return std::nullopt;
    case AxisFunction::Kind::Identity:
      return NaturalCubicSpline({0.0, 1.0}, {0.0, 1.0});
    case AxisFunction::Kind::Linear:
      return NaturalCubicSpline({0.0, 1.0}, {a.offset, a.slope + a.offset});
    case AxisFunction::Kind::Spline:
      return a.spline;
  }
  return std::nullopt;
}

struct JointFrame {
  std::string body;  // "ground" or body name
  RigidTransform X;  // frame in that body
};

JointFrame resolveFrame(const Ctx& c, const XMLElement* joint, const std::string& ref) {
  if (const XMLElement* frames = child(joint, "frames")) {
    for (const XMLElement* f = frames->FirstChildElement(); f; f = f->NextSiblingElement()) {
      if (nameOf(f) != ref) continue;
      if (std::string(f->Name()) != "PhysicalOffsetFrame")
        c.fail(f, "only PhysicalOffsetFrame joint frames are supported");
      JointFrame jf;
      jf.body = bodyOfPath(c, f, text(child(f, "socket_parent")));
      jf.X = RigidTransform::fromXYZ(vec3(c, f, "orientation"), vec3(c, f, "translation"));
      return jf;
    }
  }
  return {bodyOfPath(c, joint, ref), RigidTransform::identity()};
}

std::vector<Coordinate> parseCoordinates(const Ctx& c, const XMLElement* joint) {
  std::vector<Coordinate> out;
  const XMLElement* cs = child(joint, "coordinates");
  for (const XMLElement* e = cs ? cs->FirstChildElement("Coordinate") : nullptr; e;
       e = e->NextSiblingElement("Coordinate")) {
    Coordinate co;
    co.name = nameOf(e);
    co.default_value = number(c, e, "default_value", 0.0);
    if (const XMLElement* r = child(e, "range")) {
      const auto v = numbers(c, r);
      if (v.size() != 2) c.fail(r, "range needs two numbers");
      co.min_value = v[0];
      co.max_value = v[1];
    }
    if (text(child(e, "locked")) == "true")
      c.warn(e, "coordinate is locked in OpenSim; imported as a free coordinate");
    out.push_back(co);
  }
  return out;
}

int coordinateIndex(const std::vector<Coordinate>& cs, const std::string& name) {
  for (std::size_t i = 0; i < cs.size(); ++i)
    if (cs[i].name == name) return static_cast<int>(i);
  return -1;
}

struct ParsedJoint {
  std::string parent, child;
  JointSpec spec;
  const XMLElement* element = nullptr;
};

ParsedJoint parseJoint(const Ctx& c, const XMLElement* j) {
  ParsedJoint pj;
  pj.element = j;
  const std::string type = j->Name();
  const JointFrame pf = resolveFrame(c, j, text(child(j, "socket_parent_frame")));
  const JointFrame cf = resolveFrame(c, j, text(child(j, "socket_child_frame")));
  if (cf.body == "ground") c.fail(j, "a joint whose child is ground is not supported");
  pj.parent = pf.body;
  pj.child = cf.body;
  JointSpec& js = pj.spec;
  js.name = nameOf(j);
  js.parent_frame = pf.X;
  js.child_frame = cf.X;
  js.coordinates = parseCoordinates(c, j);
  const auto need = [&](std::size_t n) {
    if (js.coordinates.size() != n)
      c.fail(j, type + " needs " + std::to_string(n) + " coordinate(s)");
  };
  if (type == "CustomJoint") {
    js.type = JointType::Custom;
    const XMLElement* st = child(j, "SpatialTransform");
    if (!st) c.fail(j, "CustomJoint without <SpatialTransform>");
    std::vector<TransformAxis> rot, trans;
    for (const XMLElement* a = st->FirstChildElement("TransformAxis"); a;
         a = a->NextSiblingElement("TransformAxis")) {
      const std::string an = nameOf(a);
      const bool is_rot = an.rfind("rotation", 0) == 0;
      if (!is_rot && an.rfind("translation", 0) != 0)
        c.fail(a, "TransformAxis must be named rotation1..3 or translation1..3");
      const Eigen::Vector3d axis = vec3(c, a, "axis");
      const XMLElement* fe = functionElement(a);
      if (!fe) c.fail(a, "TransformAxis without function");
      const AxisFunction fn = parseFunction(c, fe);
      const std::string cn = text(child(a, "coordinates"));
      TransformAxis ta;
      ta.motion = is_rot ? TransformAxis::Motion::Rotation : TransformAxis::Motion::Translation;
      ta.axis = axis;
      ta.function = fn;
      if (fn.kind == AxisFunction::Kind::Constant) {
        if (fn.offset == 0.0) continue;  // no motion
        ta.coordinate = -1;
      } else {
        if (cn.empty()) c.fail(a, "a non-constant TransformAxis needs a coordinate");
        if (cn.find(' ') != std::string::npos)
          c.fail(a, "TransformAxis functions of several coordinates are not supported");
        ta.coordinate = coordinateIndex(js.coordinates, cn);
        if (ta.coordinate < 0) c.fail(a, "unknown coordinate '" + cn + "' of this joint");
      }
      (is_rot ? rot : trans).push_back(ta);
    }
    js.axes = trans;  // translations along F first, then the body-fixed rotations
    js.axes.insert(js.axes.end(), rot.begin(), rot.end());
  } else if (type == "PinJoint") {
    need(1);
    js.type = JointType::Hinge;
    js.axes = {TransformAxis::rotation(Eigen::Vector3d::UnitZ(), 0)};
  } else if (type == "SliderJoint") {
    need(1);
    js.type = JointType::Slider;
    js.axes = {TransformAxis::translation(Eigen::Vector3d::UnitX(), 0)};
  } else if (type == "WeldJoint") {
    need(0);
    js.type = JointType::Weld;
  } else {
    c.fail(j, "unsupported joint type (CustomJoint, PinJoint, SliderJoint, WeldJoint are "
              "supported)");
  }
  return pj;
}

PathPointSpec parsePathPoint(const Ctx& c, const XMLElement* e) {
  const std::string type = e->Name();
  PathPointSpec p;
  p.body = bodyOfPath(c, e, text(child(e, "socket_parent_frame")));
  if (p.body == "ground") c.fail(e, "path points on ground are not supported");
  p.location = vec3(c, e, "location");
  if (type == "PathPoint") return p;
  if (type == "ConditionalPathPoint") {
    p.conditional = true;
    p.coordinate = lastComponent(text(child(e, "socket_coordinate")));
    const auto r = numbers(c, child(e, "range"));
    if (r.size() != 2) c.fail(e, "ConditionalPathPoint needs a two-number <range>");
    p.range_min = r[0];
    p.range_max = r[1];
    if (p.coordinate.empty()) c.fail(e, "ConditionalPathPoint without socket_coordinate");
    return p;
  }
  if (type == "MovingPathPoint") {
    p.moving = true;
    static const char* comp[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      const std::string loc = std::string(comp[k]) + "_location";
      const std::string sock = std::string("socket_") + comp[k] + "_coordinate";
      const XMLElement* le = child(e, loc.c_str());
      if (!le) continue;
      const XMLElement* fe = functionElement(le);
      if (!fe) fe = le->FirstChildElement();
      if (!fe) c.fail(le, "missing function");
      double c0 = 0.0;
      auto s = locationFunction(c, fe, c0);
      if (!s) {
        p.location(k) = c0;
        continue;
      }
      // a spline through equal values is a constant: keep the point fixed in that component
      bool flat = true;
      for (double y : s->knotsY()) flat = flat && y == s->knotsY().front();
      if (flat) {
        p.location(k) = s->knotsY().front();
        continue;
      }
      const std::string cn = lastComponent(text(child(e, sock.c_str())));
      if (cn.empty()) c.fail(e, "MovingPathPoint without " + sock);
      if (!p.coordinate.empty() && p.coordinate != cn)
        c.fail(e, "moving point components driven by different coordinates are not supported");
      p.coordinate = cn;
      p.moving_location[k] = std::move(s);
    }
    if (p.coordinate.empty()) {
      p.moving = false;  // all components constant: a fixed point
      c.warn(e, "MovingPathPoint with constant location imported as a fixed point");
    }
    return p;
  }
  c.fail(e, "unsupported path point type");
}

HillMuscleParameters parseMuscleParameters(const Ctx& c, const XMLElement* m) {
  const std::string type = m->Name();
  HillMuscleParameters p;
  p.max_isometric_force = number(c, m, "max_isometric_force", p.max_isometric_force, true);
  p.optimal_fiber_length = number(c, m, "optimal_fiber_length", p.optimal_fiber_length, true);
  p.tendon_slack_length = number(c, m, "tendon_slack_length", p.tendon_slack_length, true);
  p.pennation_at_optimal = number(c, m, "pennation_angle_at_optimal", 0.0);
  p.max_contraction_velocity = number(c, m, "max_contraction_velocity", 10.0);
  if (type == "Thelen2003Muscle") {
    p.tendon_strain_at_max_force = number(c, m, "FmaxTendonStrain", 0.04);
    p.activation_time_constant = number(c, m, "activation_time_constant", 0.015);
    p.deactivation_time_constant = number(c, m, "deactivation_time_constant", 0.05);
  } else if (type == "Millard2012EquilibriumMuscle") {
    p.tendon_strain_at_max_force =
        number(c, child(m, "TendonForceLengthCurve"), "strain_at_one_norm_force", 0.049);
    p.activation_time_constant = number(c, m, "activation_time_constant", 0.01);
    p.deactivation_time_constant = number(c, m, "deactivation_time_constant", 0.04);
  } else if (type == "DeGrooteFregly2016Muscle") {
    p.tendon_strain_at_max_force = number(c, m, "tendon_strain_at_one_norm_force", 0.049);
    p.activation_time_constant = number(c, m, "activation_time_constant", 0.015);
    p.deactivation_time_constant = number(c, m, "deactivation_time_constant", 0.06);
    p.fiber_damping = number(c, m, "fiber_damping", p.fiber_damping);
  }
  return p;
}

bool isMuscleType(const std::string& t) {
  return t == "Thelen2003Muscle" || t == "Millard2012EquilibriumMuscle" ||
         t == "DeGrooteFregly2016Muscle";
}

GroundContactParameters huntCrossleyToGround(double k, double c, double radius, double mus,
                                             double mud, double muv, double vt,
                                             double ground_height) {
  GroundContactParameters g;
  g.exponent = 1.5;
  g.stiffness = 4.0 / 3.0 * k / std::pow(2.0, 1.5) * std::sqrt(radius);
  g.dissipation = 1.5 * c;
  g.static_friction = mus;
  g.dynamic_friction = mud;
  g.viscous_friction = muv;
  g.transition_velocity = vt;
  g.radius = radius;
  g.ground_height = ground_height;
  return g;
}

const XMLElement* modelElement(const Ctx& c, tinyxml2::XMLDocument& doc) {
  if (doc.LoadFile(c.file.c_str()) != tinyxml2::XML_SUCCESS)
    throw InputError(c.file + ": cannot read OpenSim model: " +
                     std::string(doc.ErrorStr() ? doc.ErrorStr() : "unknown error"));
  const XMLElement* root = doc.FirstChildElement("OpenSimDocument");
  if (!root) c.fail(nullptr, "not an OpenSim document (no <OpenSimDocument>)");
  if (root->IntAttribute("Version", 0) < 40000)
    c.fail(root, "OpenSim 4 models (Version >= 40000) are required");
  const XMLElement* m = root->FirstChildElement("Model");
  if (!m) c.fail(root, "no <Model>");
  return m;
}

std::vector<ContactSpec> parseContacts(const Ctx& c, const XMLElement* model) {
  std::vector<ContactSpec> out;
  double ground_height = 0.0;
  std::map<std::string, const XMLElement*> spheres;
  std::vector<std::string> order;
  for (const XMLElement* g : objects(child(model, "ContactGeometrySet"))) {
    const std::string t = g->Name();
    if (t == "ContactHalfSpace") {
      const Eigen::Vector3d loc = vec3(c, g, "location");
      const Eigen::Vector3d ori = vec3(c, g, "orientation");
      const std::string frame = text(child(g, "socket_frame"));
      if (!frame.empty() && bodyOfPath(c, g, frame) != "ground")
        c.fail(g, "only a half-space fixed to ground is supported");
      // the half-space normal is -x of its frame; (0, 0, -pi/2) gives +y
      const Eigen::Vector3d n = RigidTransform::fromXYZ(ori).rotation * Eigen::Vector3d(-1, 0, 0);
      if ((n - Eigen::Vector3d::UnitY()).norm() > 1e-9)
        c.fail(g, "only a horizontal ground half-space (normal +y) is supported");
      ground_height = loc.y();
    } else if (t == "ContactSphere") {
      spheres[nameOf(g)] = g;
      order.push_back(nameOf(g));
    } else {
      c.warn(g, "contact geometry type not supported; skipped");
    }
  }
  // Hunt-Crossley parameters per sphere
  struct Hc {
    double k, c, mus, mud, muv, vt;
  };
  std::map<std::string, Hc> hc;
  for (const XMLElement* f : objects(child(model, "ForceSet"))) {
    if (std::string(f->Name()) != "HuntCrossleyForce") continue;
    const double vt = number(c, f, "transition_velocity", 0.001);
    const XMLElement* set = child(f, "HuntCrossleyForce::ContactParametersSet");
    for (const XMLElement* p : objects(set)) {
      Hc h{number(c, p, "stiffness", 0.0),      number(c, p, "dissipation", 0.0),
           number(c, p, "static_friction", 0.0), number(c, p, "dynamic_friction", 0.0),
           number(c, p, "viscous_friction", 0.0), vt};
      const std::string geoms = text(child(p, "geometry"));
      std::size_t a = 0;
      while (a < geoms.size()) {
        std::size_t b = geoms.find(' ', a);
        if (b == std::string::npos) b = geoms.size();
        const std::string g = geoms.substr(a, b - a);
        if (!g.empty()) hc[g] = h;
        a = b + 1;
      }
    }
  }
  for (const std::string& n : order) {
    const XMLElement* g = spheres[n];
    ContactSpec cs;
    cs.name = n;
    cs.body = bodyOfPath(c, g, text(child(g, "socket_frame")));
    cs.location = vec3(c, g, "location");
    const double r = number(c, g, "radius", 0.0, true);
    auto it = hc.find(n);
    if (it != hc.end()) {
      const Hc& h = it->second;
      cs.parameters = huntCrossleyToGround(h.k, h.c, r, h.mus, h.mud, h.muv, h.vt, ground_height);
    } else {
      c.warn(g, "sphere not used by a HuntCrossleyForce; default contact parameters");
      cs.parameters.radius = r;
      cs.parameters.ground_height = ground_height;
    }
    out.push_back(cs);
  }
  return out;
}

}  // namespace

SlowTwitchEntry slowTwitchFraction(const std::string& muscle_name) {
  std::string base = muscle_name;
  if (base.size() > 2 && (base.ends_with("_r") || base.ends_with("_l")))
    base = base.substr(0, base.size() - 2);
  const std::string uj = "Johnson et al. 1973 via Uchida et al. 2016";
  const std::string none = "estimate: no fibre-type data, 0.5";
  static const std::map<std::string, SlowTwitchEntry> table = {
      {"glut_med1", {0.55, uj}},
      {"glut_med2", {0.55, uj}},
      {"glut_med3", {0.55, uj}},
      {"glut_max1", {0.55, uj}},
      {"glut_max2", {0.55, uj}},
      {"glut_max3", {0.55, uj}},
      {"glut_max", {0.55, uj}},
      {"bifemsh", {0.529, uj}},
      {"rect_fem", {0.3865, uj}},
      {"soleus", {0.803, uj}},
      {"ercspn", {0.60, uj}},
      {"intobl", {0.56, uj}},
      {"extobl", {0.58, uj}},
      {"tib_post", {0.60, "Uchida et al. 2016 (deep plantar flexors)"}},
      // lumped actuators: unweighted mean of the muscles they stand for (estimates)
      {"bifemlh", {0.4867, "estimate: mean of semimem 0.4925, semiten 0.425, bifemlh 0.5425 "
                           "(Uchida et al. 2016) for the lumped hamstrings"}},
      {"hamstrings", {0.4867, "estimate: mean of semimem 0.4925, semiten 0.425, bifemlh "
                              "0.5425 (Uchida et al. 2016)"}},
      {"add_mag2", {0.5173, "estimate: mean of add_mag 0.552, add_long 0.5, add_brev 0.5 "
                            "(Uchida et al. 2016) for the lumped adductors"}},
      {"vas_int", {0.5003, "estimate: mean of vas_med 0.503, vas_int 0.543, vas_lat 0.455 "
                           "(Uchida et al. 2016) for the lumped vasti"}},
      {"vasti", {0.5003, "estimate: mean of vas_med 0.503, vas_int 0.543, vas_lat 0.455 "
                         "(Uchida et al. 2016)"}},
      {"med_gas", {0.5365, "estimate: mean of med_gas 0.566, lat_gas 0.507 "
                           "(Uchida et al. 2016) for both gastrocnemii"}},
      {"gastroc", {0.5365, "estimate: mean of med_gas 0.566, lat_gas 0.507 "
                           "(Uchida et al. 2016)"}},
      {"tib_ant", {0.7375, "estimate: mean of tib_ant 0.70, ext_dig, ext_hal, per_tert 0.75 "
                           "(Uchida et al. 2016) for the lumped dorsiflexors"}},
      {"sar", {0.5, none}},
      {"tfl", {0.5, none}},
      {"pect", {0.5, none}},
      {"grac", {0.5, none}},
      {"iliacus", {0.5, none}},
      {"psoas", {0.5, none}},
      {"iliopsoas", {0.5, none}},
      {"quad_fem", {0.5, none}},
      {"gem", {0.5, none}},
      {"peri", {0.5, none}},
  };
  auto it = table.find(base);
  if (it != table.end()) return it->second;
  return {0.5, none};
}

OsimImportResult importOsimWithWarnings(const std::string& osim_path) {
  OsimImportResult res;
  Ctx c{osim_path, &res.warnings};
  tinyxml2::XMLDocument doc;
  const XMLElement* m = modelElement(c, doc);
  ModelDescription& d = res.model;
  d.name = nameOf(m);
  d.credit = text(child(m, "credits"));
  d.gravity = vec3(c, m, "gravity", d.gravity);

  // bodies
  std::map<std::string, BodySpec> bodies;
  std::vector<std::string> body_order;
  for (const XMLElement* b : objects(child(m, "BodySet"))) {
    if (std::string(b->Name()) != "Body") c.fail(b, "unsupported body type");
    BodySpec s;
    s.name = nameOf(b);
    s.mass = number(c, b, "mass", 0.0);
    s.com = vec3(c, b, "mass_center");
    const auto in = numbers(c, child(b, "inertia"));
    if (in.size() != 6) c.fail(b, "<inertia> needs six numbers (Ixx Iyy Izz Ixy Ixz Iyz)");
    s.inertia << in[0], in[3], in[4], in[3], in[1], in[5], in[4], in[5], in[2];
    if (bodies.count(s.name)) c.fail(b, "duplicate body name");
    bodies[s.name] = s;
    body_order.push_back(s.name);
  }
  // joints, then a parent-before-child order following the joint set
  std::vector<ParsedJoint> joints;
  std::set<std::string> has_joint;
  for (const XMLElement* j : objects(child(m, "JointSet"))) {
    ParsedJoint pj = parseJoint(c, j);
    if (!bodies.count(pj.child)) c.fail(j, "unknown child body '" + pj.child + "'");
    if (pj.parent != "ground" && !bodies.count(pj.parent))
      c.fail(j, "unknown parent body '" + pj.parent + "'");
    if (!has_joint.insert(pj.child).second)
      c.fail(j, "body '" + pj.child + "' has two joints (closed loops are not supported)");
    joints.push_back(std::move(pj));
  }
  for (const std::string& b : body_order)
    if (!has_joint.count(b)) c.fail(m, "body '" + b + "' has no joint");
  std::set<std::string> placed = {"ground"};
  std::vector<bool> used(joints.size(), false);
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t i = 0; i < joints.size(); ++i) {
      if (used[i] || !placed.count(joints[i].parent)) continue;
      used[i] = true;
      progress = true;
      placed.insert(joints[i].child);
      d.bodies.push_back({bodies[joints[i].child], joints[i].parent, joints[i].spec});
    }
  }
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (!used[i]) c.fail(joints[i].element, "joint is not connected to ground");

  // constraints are not supported
  for (const XMLElement* k : objects(child(m, "ConstraintSet")))
    c.fail(k, "kinematic constraints are not supported");

  // forces
  for (const XMLElement* f : objects(child(m, "ForceSet"))) {
    const std::string t = f->Name();
    if (isMuscleType(t)) {
      MuscleSpec ms;
      ms.name = nameOf(f);
      ms.parameters = parseMuscleParameters(c, f);
      const XMLElement* gp = child(f, "GeometryPath");
      if (!gp) c.fail(f, "muscle without <GeometryPath>");
      for (const XMLElement* w : objects(child(gp, "PathWrapSet")))
        c.fail(w, "wrap objects are not supported");
      for (const XMLElement* p : objects(child(gp, "PathPointSet")))
        ms.path.push_back(parsePathPoint(c, p));
      if (ms.path.size() < 2) c.fail(f, "a muscle path needs at least two points");
      const SlowTwitchEntry st = slowTwitchFraction(ms.name);
      ms.slow_twitch_fraction = st.fraction;
      d.muscles.push_back(std::move(ms));
    } else if (t == "HuntCrossleyForce") {
      // handled with the contact geometry
    } else if (t.find("Muscle") != std::string::npos) {
      c.fail(f, "unsupported muscle type (Thelen2003Muscle, Millard2012EquilibriumMuscle, "
                "DeGrooteFregly2016Muscle are supported)");
    } else {
      c.warn(f, "force element not imported");
    }
  }
  d.contacts = parseContacts(c, m);
  // validate the skeleton now so that errors name the osim file
  try {
    (void)d.buildSkeleton();
  } catch (const InputError& e) {
    throw InputError(osim_path + ": " + e.what());
  }
  return res;
}

ModelDescription importOsim(const std::string& osim_path) {
  return importOsimWithWarnings(osim_path).model;
}

std::vector<ContactSpec> contactsFromOsim(const std::string& osim_path) {
  std::vector<std::string> warnings;
  Ctx c{osim_path, &warnings};
  tinyxml2::XMLDocument doc;
  const XMLElement* m = modelElement(c, doc);
  return parseContacts(c, m);
}

std::vector<ContactSpec> defaultFootContacts() {
  struct P {
    const char* name;
    const char* body;
    double x, y, z;
  };
  // right side (models.md section 3, OpenSim Jumper model); left: z negated
  static const P right[] = {{"heel_lat", "calcn", 0.0, 0.0, 0.025},
                            {"heel_med", "calcn", 0.0, 0.0, -0.035},
                            {"toe_lat", "calcn", 0.1425, 0.0, 0.041},
                            {"toe_med", "calcn", 0.185, 0.0, -0.0275},
                            {"toe", "toes", 0.071, 0.002, 0.014}};
  std::vector<ContactSpec> out;
  const GroundContactParameters g =
      huntCrossleyToGround(1e8, 0.5, 0.01, 0.9, 0.9, 0.6, 0.1, 0.0);
  for (int side = 0; side < 2; ++side) {
    const std::string s = side == 0 ? "r" : "l";
    const double zs = side == 0 ? 1.0 : -1.0;
    for (const P& p : right) {
      ContactSpec cs;
      cs.name = s + "_" + p.name;
      cs.body = std::string(p.body) + "_" + s;
      cs.location = Eigen::Vector3d(p.x, p.y, zs * p.z);
      cs.parameters = g;
      out.push_back(cs);
    }
  }
  return out;
}

void addContacts(ModelDescription& model, const std::vector<ContactSpec>& contacts) {
  std::vector<std::string> names;
  for (const auto& b : model.bodies) names.push_back(b.body.name);
  for (const ContactSpec& c : contacts) {
    if (indexOf(names, c.body) < 0)
      throw InputError("contact '" + c.name + "': the model has no body '" + c.body + "'" +
                       didYouMean(c.body, names));
    for (const ContactSpec& e : model.contacts)
      if (e.name == c.name) throw InputError("contact '" + c.name + "' already exists");
    model.contacts.push_back(c);
  }
}

namespace {
/// Adds narrowed path fitting ranges "GLOB=MIN,MAX" (rad, or deg when flagged) for every
/// coordinate matching GLOB. \throws InputError on bad text or a glob matching nothing.
void applyFitRanges(ModelDescription& d,
                    const std::vector<std::pair<std::string, bool>>& ranges) {
  const std::vector<std::string> names = d.buildSkeleton().coordinateNames();
  for (const auto& [text, deg] : ranges) {
    const auto eq = text.find('='), comma = text.find(',');
    if (eq == std::string::npos || comma == std::string::npos || comma < eq)
      throw InputError("--fit-range '" + text + "': expected GLOB=MIN,MAX");
    const std::string glob = text.substr(0, eq);
    char* end = nullptr;
    const std::string a = text.substr(eq + 1, comma - eq - 1), b = text.substr(comma + 1);
    const double lo = std::strtod(a.c_str(), &end);
    if (end == a.c_str() || *end) throw InputError("--fit-range '" + text + "': bad MIN");
    const double hi = std::strtod(b.c_str(), &end);
    if (end == b.c_str() || *end) throw InputError("--fit-range '" + text + "': bad MAX");
    if (!(hi > lo)) throw InputError("--fit-range '" + text + "': MIN must be below MAX");
    const double k = deg ? M_PI / 180.0 : 1.0;
    bool any = false;
    for (const std::string& n : names)
      if (globMatch(glob, n)) {
        auto& rs = d.path_fitting.ranges;
        auto it = std::find_if(rs.begin(), rs.end(),
                               [&](const PathFitRange& r) { return r.coordinate == n; });
        if (it != rs.end())
          *it = {n, lo * k, hi * k};  // a later option overrides an earlier one
        else
          rs.push_back({n, lo * k, hi * k});
        any = true;
      }
    if (!any)
      throw InputError("--fit-range '" + text + "': no coordinate matches '" + glob + "'" +
                       didYouMean(glob, names));
  }
}
}  // namespace

int importOsimMain(int argc, char** argv) {
  const char* usage =
      "usage: dynopt import-osim IN.osim -o OUT.yaml [--add-foot-contacts] "
      "[--contacts-from OTHER.osim] [--fit-range-deg GLOB=MIN,MAX ...] [--fit-range GLOB=MIN,MAX "
      "...] [--fit-target FRACTION] [--passive-moments SET] [--no-fit]\n"
      "  --fit-target: the path surrogates' validation error must stay below FRACTION x the\n"
      "  fit tolerance (path_fitting.target_fraction, default 0.5; in (0, 1])\n"
      "  --passive-moments: add published passive joint moments as coordinate_limits\n"
      "  (SET: anderson1999, the Anderson & Pandy model's; see passive_moments.hpp)\n";
  std::string in, out, contacts_from;
  std::vector<std::pair<std::string, bool>> fit_ranges;  // (text, degrees)
  bool add_feet = false, fit = true;
  std::string fit_target;  // as given (recorded in the file's provenance line)
  std::string passive;     // passive-moment set, "" = none
  int i = 1;
  if (i < argc && std::string(argv[i]) == "import-osim") ++i;
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-o" || a == "--output") {
      if (++i >= argc) {
        std::cerr << usage;
        return 2;
      }
      out = argv[i];
    } else if (a == "--add-foot-contacts") {
      add_feet = true;
    } else if (a == "--contacts-from") {
      if (++i >= argc) {
        std::cerr << usage;
        return 2;
      }
      contacts_from = argv[i];
    } else if (a == "--fit-range" || a == "--fit-range-deg") {
      if (++i >= argc) {
        std::cerr << usage;
        return 2;
      }
      fit_ranges.emplace_back(argv[i], a == "--fit-range-deg");
    } else if (a == "--fit-target") {
      if (++i >= argc) {
        std::cerr << usage;
        return 2;
      }
      fit_target = argv[i];
      char* end = nullptr;
      const double f = std::strtod(fit_target.c_str(), &end);
      if (end == fit_target.c_str() || *end != '\0' || !(f > 0.0 && f <= 1.0)) {
        std::cerr << "import-osim: --fit-target '" << fit_target
                  << "': expected a number in (0, 1]\n";
        return 2;
      }
    } else if (a == "--passive-moments") {
      if (++i >= argc) {
        std::cerr << usage;
        return 2;
      }
      passive = argv[i];
      if (passive != "anderson1999") {
        std::cerr << "import-osim: --passive-moments '" << passive
                  << "': unknown set; expected anderson1999\n";
        return 2;
      }
    } else if (a == "--no-fit") {
      fit = false;
    } else if (a == "-h" || a == "--help") {
      std::cout << usage;
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "import-osim: unknown option '" << a << "'\n" << usage;
      return 2;
    } else if (in.empty()) {
      in = a;
    } else {
      std::cerr << "import-osim: more than one input file\n" << usage;
      return 2;
    }
  }
  if (in.empty() || out.empty()) {
    std::cerr << usage;
    return 2;
  }
  try {
    OsimImportResult r = importOsimWithWarnings(in);
    ModelDescription& d = r.model;
    namespace fs = std::filesystem;
    std::string cmd = "dynopt import-osim " + fs::path(in).filename().string() + " -o " +
                      fs::path(out).filename().string();
    if (add_feet) cmd += " --add-foot-contacts";
    if (!contacts_from.empty())
      cmd += " --contacts-from " + fs::path(contacts_from).filename().string();
    for (const auto& [t, deg] : fit_ranges) cmd += (deg ? " --fit-range-deg " : " --fit-range ") + t;
    if (!fit_target.empty()) {
      cmd += " --fit-target " + fit_target;
      d.path_fitting.target_fraction = std::strtod(fit_target.c_str(), nullptr);
    }
    if (!passive.empty()) cmd += " --passive-moments " + passive;
    applyFitRanges(d, fit_ranges);
    d.notes.push_back("Converted from the OpenSim model " + fs::path(in).filename().string() +
                      " (opensim-org/opensim-models, CC BY 3.0) with: " + cmd);
    d.notes.push_back(
        "Changes from the original: dynopt YAML format; CustomJoint axes as translations-then-"
        "rotations primitives; SimmSpline functions as natural cubic splines through the same "
        "knots; slow-twitch fractions and specific tension added; polynomial path surrogates "
        "fitted; Thelen/Millard curve shapes not kept (dynopt uses De Groote 2016 curves).");
    if (add_feet) {
      addContacts(d, defaultFootContacts());
      d.notes.push_back(
          "Foot contacts: 5 spheres per foot (heel lateral/medial, lateral/medial metatarsal "
          "heads on calcn, one on toes; radius 0.01 m) at the positions of the OpenSim Jumper "
          "model (DynamicJumperModel.osim; Delp, Loan, Hoy, Zajac, Topp, Rosen, Thelen, "
          "Anderson, Seth, Reinbolt; derivative of the CC BY 3.0 Gait2354 model), its "
          "Hunt-Crossley parameters converted to exponent 1.5.");
    }
    if (!contacts_from.empty()) {
      addContacts(d, contactsFromOsim(contacts_from));
      d.notes.push_back("Contact spheres and Hunt-Crossley parameters from " +
                        fs::path(contacts_from).filename().string() +
                        " (converted to exponent 1.5, see osim_import.hpp).");
    }
    if (!passive.empty()) d.notes.push_back(addPassiveJointMoments(d, passive));
    if (!d.muscles.empty()) {
      std::set<std::string> seen;
      std::string st = "Slow-twitch fibre fractions (dimensionless): ";
      bool first = true;
      for (const MuscleSpec& ms : d.muscles) {
        std::string base = ms.name;
        if (base.ends_with("_r") || base.ends_with("_l")) base = base.substr(0, base.size() - 2);
        if (!seen.insert(base).second) continue;
        const SlowTwitchEntry e = slowTwitchFraction(ms.name);
        st += (first ? "" : "; ") + base + " " + formatNumber(e.fraction) + " (" + e.source +
              ")";
        first = false;
      }
      d.notes.push_back(st + ". Johnson M.A., Polgar J., Weightman D., Appleton D. (1973) J "
                             "Neurol Sci 18:111-129; Uchida T.K., Hicks J.L., Dembia C.L., Delp "
                             "S.L. (2016) PLoS ONE 11:e0150378. Specific tension 0.25 MPa for all "
                             "muscles (Umberger et al. 2003).");
    }
    for (const std::string& w : r.warnings) std::cerr << "import-osim: warning: " << w << "\n";
    if (fit) {
      const PathFitReport rep = fitPathSurrogates(d);
      std::cerr << "import-osim: fitted " << rep.fitted << " path surrogates in "
                << rep.seconds << " s\n";
    }
    writeModelFile(d, out);
    std::cout << modelSummary(d);
    std::cout << "wrote " << out << "\n";
  } catch (const InputError& e) {
    std::cerr << "import-osim: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace dynopt::bodies
