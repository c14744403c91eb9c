/// \file osim_import.cpp
/// OpenSim 4 XML importer (see osim_import.hpp). About 600 lines in one file on purpose: one
/// reader whose element parsers share its context (the file, line numbers, warnings) and its
/// XML helpers, which a split would have to expose in a header. What the conversion adds to an
/// import (contacts, fitting ranges, notes) is osim_conversion.cpp, the fibre-type table
/// fibre_types.cpp.
#include "bodies/models/osim_import.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "bodies/models/fibre_types.hpp"
#include "engine/core/error.hpp"
#include "engine/io/read_root.hpp"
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


const XMLElement* modelElement(const Ctx& c, tinyxml2::XMLDocument& doc) {
  if (!readAllowed(c.file))
    throw InputError(c.file + ": the OpenSim model lies outside the folder reads are " +
                     "confined to (" + readRoot()->string() + ")");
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

}  // namespace dynopt::bodies
