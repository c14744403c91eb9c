/// \file model_file.cpp
/// Model YAML reader (see model_file.hpp and configs/models/README.md).
///
/// The file schema is a set of small config structs with one `visit` each
/// (model_file_schema.hpp); this file converts them to a ModelDescription and checks the cross
/// references (bodies, coordinates, muscles) with the marks of the keys involved. The writer is
/// model_file_writer.cpp, the comparison model_difference.cpp.
#include "bodies/models/model_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "bodies/models/model_file_schema.hpp"
#include "engine/io/read_root.hpp"

namespace dynopt::bodies {

using namespace model_yaml;

namespace {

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
  if (!readAllowed(path))
    throw InputError(path + ": the model file lies outside the folder reads are confined to (" +
                     readRoot()->string() + ")");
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

}  // namespace dynopt::bodies
