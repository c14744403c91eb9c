/// \file report_data.cpp
#include "tasks/report/report_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>

#include "engine/core/error.hpp"
#include "engine/core/version.hpp"
#include "tasks/report/report_kinematics.hpp"
#include "tasks/results/run_folder.hpp"

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace dynopt::tasks {

double roundSignificant(double v, int digits) {
  if (v == 0.0 || !std::isfinite(v)) return v;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return std::strtod(buf, nullptr);
}

namespace {

constexpr int kDigits = 5;         // significant digits of plotted values
constexpr double kPosition = 1e5;  // positions rounded to 1e-5 m

ordered_json jnum(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

double roundPosition(double v) { return std::round(v * kPosition) / kPosition + 0.0; }

ordered_json seriesJson(const std::string& name, const std::vector<double>& v, double scale = 1.0) {
  ordered_json d = ordered_json::array();
  for (double x : v) d.push_back(jnum(roundSignificant(x * scale, kDigits)));
  return {{"name", name}, {"data", d}};
}

/// A time plot; its y axis reads "quantity (unit)".
ordered_json plotJson(const std::string& id, const std::string& title, const std::string& quantity,
                      const std::string& unit) {
  return {{"id", id},
          {"title", title},
          {"unit", unit},
          {"ylabel", quantity + " (" + unit + ")"},
          {"series", ordered_json::array()}};
}

std::vector<double> column(const Eigen::MatrixXd& m, int c) {
  std::vector<double> v(m.rows());
  for (int k = 0; k < m.rows(); ++k) v[k] = m(k, c);
  return v;
}

int indexOf(const std::vector<std::string>& v, const std::string& s) {
  const auto it = std::find(v.begin(), v.end(), s);
  return it == v.end() ? -1 : static_cast<int>(it - v.begin());
}

/// Every *_metrics.json of the folder, by file name.
ordered_json metricsFiles(const RunFolder& r) {
  ordered_json m = ordered_json::object();
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(r.dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() > 13 && n.compare(n.size() - 13, 13, "_metrics.json") == 0 && n[0] != '.')
      names.push_back(n);
  }
  std::sort(names.begin(), names.end());
  for (const auto& n : names) {
    std::ifstream in(r.dir / n);
    try {
      m[n] = ordered_json::parse(in);
    } catch (const std::exception& e) {
      m[n] = {{"error", std::string("not valid JSON: ") + e.what()}};
    }
  }
  return m;
}

ordered_json commonPart(const RunFolder& r) {
  ordered_json j;
  j["kind"] = "run";
  j["title"] = r.task.config.name;
  j["folder"] = fs::absolute(r.dir).lexically_normal().string();
  j["plant"] = r.task.config.plant.type;
  j["transcription"] = r.task.config.transcription.type;
  j["dynopt_version"] = dynoptVersion();
  j["summary"] = r.summary;
  j["metrics"] = metricsFiles(r);
  ordered_json t = ordered_json::array();
  for (double x : r.trajectory.time) t.push_back(roundSignificant(x, 8));
  j["time"] = t;
  return j;
}

/// States and controls of any plant, one plot per (states|controls, unit).
void genericPlots(const RunFolder& r, ordered_json& plots) {
  const Plant& p = *r.plant;
  const auto add = [&](const char* what, const std::vector<VariableInfo>& vars,
                       const Eigen::MatrixXd& m) {
    std::map<std::string, int> by_unit;
    for (size_t i = 0; i < vars.size(); ++i) {
      const std::string unit = vars[i].unit.empty() ? "-" : vars[i].unit;
      if (!by_unit.count(unit)) {
        by_unit[unit] = static_cast<int>(plots.size());
        plots.push_back(plotJson(std::string(what) + "_" + std::to_string(by_unit.size()),
                                 std::string(what == std::string("states") ? "States" : "Controls"),
                                 "value", unit));
      }
      plots[by_unit[unit]]["series"].push_back(
          seriesJson(vars[i].name, column(m, static_cast<int>(i))));
    }
  };
  add("states", p.states(), r.trajectory.states);
  add("controls", p.controls(), r.trajectory.controls);
}

/// True if coordinate j drives only translations (m); rotations and mixed joints give false.
bool translational(const bodies::SkeletonModel& s, int j) {
  bool any = false, rot = false;
  for (int k = 0; k < s.numPrimitives(); ++k)
    if (s.primitive(k).coordinate == j) {
      any = true;
      rot = rot || s.primitive(k).rotation;
    }
  return any && !rot;
}

void musculoskeletalPlots(const MusculoskeletalRun& m, ordered_json& j) {
  const RunFolder& r = m.run;
  const auto& plant = m.plant();
  const auto& skel = plant.skeleton();
  const Trajectory& tr = r.trajectory;
  const auto sn = plant.stateNames(), cn = plant.controlNames(), on = plant.outputNames();
  const int n = tr.size(), nq = skel.numCoordinates();
  const double weight = skel.totalMass() * skel.gravity().norm();
  ordered_json plots = ordered_json::array();

  // coordinates
  ordered_json rot = plotJson("coordinates_rotation", "Joint angles", "angle", "deg");
  ordered_json tra = plotJson("coordinates_translation", "Translations", "translation", "m");
  for (int q = 0; q < nq; ++q) {
    const std::string name = skel.coordinate(q).name;
    const int i = indexOf(sn, "q/" + name);
    if (i < 0) continue;
    if (translational(skel, q))
      tra["series"].push_back(seriesJson(name, column(tr.states, i)));
    else
      rot["series"].push_back(seriesJson(name, column(tr.states, i), 180.0 / M_PI));
  }
  if (!rot["series"].empty()) plots.push_back(rot);
  if (!tra["series"].empty()) plots.push_back(tra);

  // plant outputs in one evaluation
  std::vector<std::string> outs;
  const ReportKinematics kin(m.setup);
  for (const auto& g : kin.groups())
    for (const char* ax : {"x", "y", "z"}) outs.push_back("grf/" + g + "/" + ax);
  const bool feet = !kin.groups().empty();
  if (feet)
    for (const char* ax : {"x", "y", "z"}) outs.push_back(std::string("com/") + ax);
  for (const auto& mk : m.setup.model.markers)
    for (const char* ax : {"x", "y", "z"}) outs.push_back("marker/" + mk.name + "/" + ax);
  const std::vector<std::string> terms = {"activation_heat", "maintenance_heat", "shortening_heat",
                                          "mechanical_work"};
  outs.push_back("metabolic_rate");
  for (const auto& t : terms) outs.push_back("metabolic/" + t);
  for (const auto& ms : m.setup.model.muscles) {
    outs.push_back("muscle_force/" + ms.name);
    outs.push_back("metabolic_rate/" + ms.name);
  }
  for (auto it = outs.begin(); it != outs.end();)  // only what the plant offers
    it = indexOf(on, *it) < 0 ? outs.erase(it) : it + 1;
  const auto Y = evaluateOutputs(plant, tr, outs);
  const auto out = [&](const std::string& name) -> const std::vector<double>* {
    const int i = indexOf(outs, name);
    return i < 0 ? nullptr : &Y[i];
  };

  for (const auto& g : kin.groups()) {
    ordered_json p = plotJson("grf_" + g, "Ground reaction force: " + g, "force", "N");
    p["body_weight_N"] = weight;
    for (const char* ax : {"x", "y", "z"})
      if (const auto* v = out("grf/" + g + "/" + ax)) p["series"].push_back(seriesJson(ax, *v));
    plots.push_back(p);
  }
  if (feet) {
    ordered_json p = plotJson("com", "Centre of mass", "position", "m");
    for (const char* ax : {"x", "y", "z"})
      if (const auto* v = out(std::string("com/") + ax)) p["series"].push_back(seriesJson(ax, *v));
    plots.push_back(p);
  }
  if (!m.setup.model.markers.empty()) {
    ordered_json p = plotJson("markers", "Marker positions", "position", "mm");
    for (const auto& mk : m.setup.model.markers)
      for (const char* ax : {"x", "y", "z"}) {
        const auto* v = out("marker/" + mk.name + "/" + ax);
        if (!v) continue;
        const auto [lo, hi] = std::minmax_element(v->begin(), v->end());
        if (std::string(ax) == "z" && *hi - *lo < 1e-9) continue;  // planar model
        p["series"].push_back(seriesJson(mk.name + " " + ax, *v, 1e3));
      }
    plots.push_back(p);
  }

  // muscles
  ordered_json ex = plotJson("excitations", "Excitations", "excitation", "-");
  ordered_json ac = plotJson("activations", "Activations", "activation", "-");
  ordered_json fo = plotJson("muscle_forces", "Muscle (tendon) forces", "force", "N");
  ordered_json mr =
      plotJson("metabolic_muscles", "Metabolic rate per muscle", "metabolic rate", "W");
  ex["range"] = ac["range"] = {0.0, 1.0};
  for (const auto& ms : m.setup.model.muscles) {
    if (const int i = indexOf(cn, "e/" + ms.name); i >= 0)
      ex["series"].push_back(seriesJson(ms.name, column(tr.controls, i)));
    if (const int i = indexOf(sn, "a/" + ms.name); i >= 0)
      ac["series"].push_back(seriesJson(ms.name, column(tr.states, i)));
    if (const auto* v = out("muscle_force/" + ms.name))
      fo["series"].push_back(seriesJson(ms.name, *v));
    if (const auto* v = out("metabolic_rate/" + ms.name))
      mr["series"].push_back(seriesJson(ms.name, *v));
  }
  for (auto* p : {&ex, &ac})
    if (!(*p)["series"].empty()) plots.push_back(*p);
  if (!ex["series"].empty())
    plots.push_back({{"id", "excitation_heatmap"},
                     {"type", "heatmap"},
                     {"of", "excitations"},
                     {"title", "Excitations of all muscles (heat map)"},
                     {"unit", "-"}});
  if (!fo["series"].empty()) plots.push_back(fo);
  ordered_json met = plotJson("metabolic_terms", "Metabolic rate per term", "metabolic rate", "W");
  if (const auto* v = out("metabolic_rate")) met["series"].push_back(seriesJson("total", *v));
  for (const auto& t : terms)
    if (const auto* v = out("metabolic/" + t)) met["series"].push_back(seriesJson(t, *v));
  if (!met["series"].empty()) plots.push_back(met);
  if (!mr["series"].empty()) plots.push_back(mr);
  ordered_json res = plotJson("reserves", "Reserve actuator controls", "control", "-");
  for (size_t k = 0; k < cn.size(); ++k)
    if (cn[k].rfind("tau/", 0) == 0)
      res["series"].push_back(
          seriesJson(cn[k].substr(4), column(tr.controls, static_cast<int>(k))));
  if (!res["series"].empty()) plots.push_back(res);
  j["plots"] = plots;
  j["body_weight_N"] = weight;
  j["mass_kg"] = skel.totalMass();

  // the animation
  ordered_json sk;
  const auto bn = kin.bodyNames();
  const auto bp = kin.bodyParents();
  ordered_json bodies = ordered_json::array();
  for (size_t b = 0; b < bn.size(); ++b) bodies.push_back({{"name", bn[b]}, {"parent", bp[b]}});
  sk["bodies"] = bodies;
  static const char* kinds[] = {"joint", "tip", "marker", "contact", "path"};
  ordered_json pb = ordered_json::array(), pk = ordered_json::array();
  for (const auto& p : kin.points()) {
    pb.push_back(p.body);
    pk.push_back(kinds[static_cast<int>(p.kind)]);
  }
  sk["point_body"] = pb;
  sk["point_kind"] = pk;
  ordered_json seg = ordered_json::array();
  for (const auto& [a, b] : kin.segments()) seg.push_back({a, b});
  sk["segments"] = seg;
  ordered_json markers = ordered_json::array();
  for (size_t k = 0; k < kin.points().size(); ++k)
    if (kin.points()[k].kind == ReportKinematics::PointKind::Marker)
      markers.push_back({{"name", kin.points()[k].name}, {"point", k}});
  sk["markers"] = markers;
  ordered_json contacts = ordered_json::array();
  for (const auto& c : kin.contacts())
    contacts.push_back({{"name", c.name}, {"group", c.group}, {"point", c.point},
                        {"radius", c.radius}});
  sk["contacts"] = contacts;
  sk["groups"] = kin.groups();
  sk["ground_height"] = kin.groundHeight();
  ordered_json muscles = ordered_json::array();
  for (const auto& mu : kin.muscles())
    muscles.push_back({{"name", mu.name}, {"points", mu.points}});
  sk["muscles"] = muscles;

  ordered_json frames = ordered_json::array(), com = ordered_json::array(),
               active = ordered_json::object(), act = ordered_json::array(),
               grf = ordered_json::array();
  for (size_t g = 0; g < kin.groups().size(); ++g)
    grf.push_back({{"group", kin.groups()[g]}, {"force", ordered_json::array()},
                   {"cop", ordered_json::array()}});
  std::vector<int> ia;
  for (const auto& ms : m.setup.model.muscles) ia.push_back(indexOf(sn, "a/" + ms.name));
  const auto triple = [](const Eigen::Vector3d& v, double (*f)(double)) {
    return ordered_json::array({f(v.x()), f(v.y()), f(v.z())});
  };
  const auto force = [](double v) { return std::round(v * 10.0) / 10.0 + 0.0; };  // 0.1 N
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd q(nq), qd(nq);
    for (int c = 0; c < nq; ++c) {
      const std::string name = skel.coordinate(c).name;
      q[c] = tr.states(k, indexOf(sn, "q/" + name));
      qd[c] = tr.states(k, indexOf(sn, "v/" + name));
    }
    const auto P = kin.pose(q, qd);
    ordered_json f = ordered_json::array();
    for (const auto& p : P.points)
      for (int a = 0; a < 3; ++a) f.push_back(roundPosition(p[a]));
    frames.push_back(f);
    com.push_back(triple(P.com, roundPosition));
    for (size_t mu = 0; mu < kin.muscles().size(); ++mu) {
      if (!kin.muscles()[mu].conditional) continue;
      std::string bits;
      for (char a : P.active[mu]) bits += a ? '1' : '0';
      active[std::to_string(mu)].push_back(bits);
    }
    ordered_json a = ordered_json::array();
    for (int i : ia) a.push_back(i < 0 ? 0.0 : roundSignificant(tr.states(k, i), 3));
    act.push_back(a);
    for (size_t g = 0; g < kin.groups().size(); ++g) {
      grf[g]["force"].push_back(triple(P.group_force[g], force));
      grf[g]["cop"].push_back(triple(P.group_cop[g], roundPosition));
    }
  }
  sk["frames"] = frames;
  sk["com"] = com;
  sk["active"] = active;
  sk["activation"] = act;
  sk["grf"] = grf;
  j["skeleton"] = sk;
}

}  // namespace

ordered_json runReportData(const fs::path& dir, const RegistrySet& reg) {
  // a musculoskeletal run gets the model setup with the plant; any other plant the generic part
  const RunFolder probe = readRunFolder(dir, reg, {.build_plant = false});
  if (probe.task.config.plant.type == "musculoskeletal") {
    const MusculoskeletalRun m = readMusculoskeletalRun(dir, reg);
    ordered_json j = commonPart(m.run);
    musculoskeletalPlots(m, j);
    return j;
  }
  const RunFolder r = readRunFolder(dir, reg);
  ordered_json j = commonPart(r);
  ordered_json plots = ordered_json::array();
  genericPlots(r, plots);
  j["plots"] = plots;
  return j;
}

bool isSweepFolder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "table.json", ec) &&
         !fs::is_regular_file(dir / "summary.json", ec);
}

ordered_json sweepReportData(const fs::path& dir,
                             const std::function<fs::path(const fs::path&)>& report_of) {
  std::ifstream in(dir / "table.json");
  if (!in) throw InputError((dir / "table.json").string() + ": cannot open");
  ordered_json t;
  try {
    t = ordered_json::parse(in);
  } catch (const std::exception& e) {
    throw InputError((dir / "table.json").string() + ": not valid JSON (" + e.what() + ")");
  }
  if (!t.contains("axes") || !t.contains("points") || !t["axes"].is_array() ||
      !t["points"].is_array() || t["axes"].empty())
    throw InputError((dir / "table.json").string() + ": expected \"axes\" and \"points\" lists");
  ordered_json j;
  j["kind"] = "sweep";
  j["title"] = fs::absolute(dir).lexically_normal().filename().string();
  j["folder"] = fs::absolute(dir).lexically_normal().string();
  j["dynopt_version"] = dynoptVersion();
  j["axes"] = t["axes"];
  // columns: everything in the rows besides the axis keys and the result folder
  std::vector<std::string> keys;
  for (const auto& a : t["axes"]) keys.push_back(a.value("key", std::string()));
  std::vector<std::string> cols;
  for (const auto& p : t["points"])
    for (const auto& [k, v] : p.items())
      if (indexOf(keys, k) < 0 && k != "result" && indexOf(cols, k) < 0) cols.push_back(k);
  j["columns"] = cols;
  ordered_json points = ordered_json::array();
  for (auto p : t["points"]) {
    const fs::path res = p.value("result", std::string());
    // the point's folder: as recorded if it exists, else by name inside this sweep folder
    fs::path pd;
    std::error_code ec;
    for (const fs::path& c : {dir / res.filename(), dir / "points" / res.filename(), res})
      if (!res.empty() && fs::is_directory(c, ec)) {
        pd = c;
        break;
      }
    const fs::path rep = pd.empty() ? fs::path() : report_of(pd);
    p["report"] = rep.empty() ? ordered_json(nullptr)
                              : ordered_json(fs::relative(rep, dir, ec).generic_string());
    points.push_back(p);
  }
  j["points"] = points;
  return j;
}

}  // namespace dynopt::tasks
