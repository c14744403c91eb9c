/// \file model_file_writer.cpp
/// Model YAML writer (see model_file.hpp): every field through the schema structs
/// (model_file_schema.hpp), per-list defaults factored out, and a comment header with the
/// name, the credit line and the notes.
#include <algorithm>
#include <fstream>
#include <sstream>

#include "bodies/models/model_file.hpp"
#include "bodies/models/model_file_schema.hpp"

namespace dynopt::bodies {

using namespace model_yaml;

namespace {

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

}  // namespace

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
        if (s.conditional)
          pc.conditional = ConditionalCfg{s.coordinate, {s.range_min, s.range_max}};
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
      // the passive-stiffness keys only when they differ from De Groote's curve (model files
      // written before the keys existed stay as they were)
      const HillMuscleParameters def{};
      if (mc.params.p.passive_strain_at_max_force == def.passive_strain_at_max_force)
        n.erase("passive_strain_at_max_force");
      if (mc.params.p.passive_force_scale == def.passive_force_scale)
        n.erase("passive_force_scale");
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
    for (const CoordinateLimitSpec& s : d.coordinate_limits)
      lim.push(writeStruct(CoordinateLimitCfg{s}));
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

}  // namespace dynopt::bodies
