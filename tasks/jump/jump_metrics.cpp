/// \file jump_metrics.cpp
/// The jump's metrics, plots and re-simulation check (jump_metrics.hpp). About 610 lines in one
/// file on purpose: the three read the same solution tables and contact layout through the
/// file's private helpers.
#include "tasks/jump/jump_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "engine/config/config_io.hpp"
#include "engine/config/config_node.hpp"
#include "engine/config/task_config.hpp"
#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "engine/core/variable_info.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/svg_plot.hpp"
#include "engine/io/table_io.hpp"
#include "tasks/musculoskeletal/register_musculoskeletal.hpp"
#include "tasks/musculoskeletal/resimulate.hpp"
#include "tasks/musculoskeletal/simulate.hpp"
#include "tasks/musculoskeletal/static_equilibrium.hpp"
#include "tasks/results/run_folder.hpp"

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace dynopt::tasks {

namespace {

/// JSON number, or null for non-finite values.
ordered_json jnum(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }
ordered_json jopt(const std::optional<double>& v) { return v ? jnum(*v) : ordered_json(nullptr); }

/// Linear interpolation of the row values f at time s (clamped).
double at(const std::vector<double>& t, const std::vector<double>& f, double s) {
  if (s <= t.front()) return f.front();
  if (s >= t.back()) return f.back();
  const size_t k = std::upper_bound(t.begin(), t.end(), s) - t.begin();  // t[k-1] <= s < t[k]
  const double w = (s - t[k - 1]) / (t[k] - t[k - 1]);
  return f[k - 1] + w * (f[k] - f[k - 1]);
}

/// The extensor groups: name, member globs.
struct GroupSpec {
  const char* name;
  std::vector<const char*> globs;
};
const std::vector<GroupSpec>& groupSpecs() {
  static const std::vector<GroupSpec> g = {
      {"back", {"ercspn*"}},
      {"hip", {"glut_max*", "hamstrings*", "bifemlh*", "semimem*", "semiten*"}},
      {"knee", {"vas*", "rect_fem*"}},
      {"ankle", {"soleus*", "med_gas*", "lat_gas*", "gastroc*"}},
  };
  return g;
}

bool endsWith(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

/// True when `name` ends in _l and its _r twin is in `all` (the plot shows the right side of
/// a symmetric pair only).
bool leftTwin(const std::string& name, const std::vector<std::string>& all) {
  return endsWith(name, "_l") &&
         indexOf(all, name.substr(0, name.size() - 2) + "_r") >= 0;
}

/// True if some scalar of the node is `s`.
bool mentions(const ConfigNode& n, const std::string& s) {
  if (n.isScalar()) return n.scalar() == s;
  for (const auto& e : n.entries())
    if (mentions(e.value, s)) return true;
  for (const auto& i : n.items())
    if (mentions(i, s)) return true;
  return false;
}

/// True if coordinate j drives a rotation (rad), false for pure translations (m).
bool rotational(const bodies::SkeletonModel& s, int j) {
  for (int k = 0; k < s.numPrimitives(); ++k)
    if (s.primitive(k).coordinate == j && s.primitive(k).rotation) return true;
  return false;
}

/// The COM and ground-force series of a trajectory (plant outputs at every row).
struct JumpSeries {
  std::vector<std::string> groups;  ///< contact groups (feet), without "total"
  std::vector<std::string> grf_names;  ///< grf/<group>/<axis>, groups then total
  std::vector<std::vector<double>> grf;  ///< per grf_names
  std::vector<double> y, v, apex, fx, fy;  ///< com/y, com_velocity/y, com/apex_height, total
};

JumpSeries evaluateSeries(const Plant& plant, const Trajectory& tr) {
  JumpSeries s;
  const auto on = plant.outputNames();
  for (const auto& n : on)
    if (n.rfind("grf/", 0) == 0 && endsWith(n, "/y") && n != "grf/total/y")
      s.groups.push_back(n.substr(4, n.size() - 6));
  if (indexOf(on, "grf/total/y") < 0)
    throw InputError("the model has no ground contacts (no plant output grf/total/y): not a jump");
  for (const auto& g : s.groups)
    for (const char* ax : {"x", "y", "z"}) s.grf_names.push_back("grf/" + g + "/" + ax);
  for (const char* ax : {"x", "y", "z"}) s.grf_names.push_back(std::string("grf/total/") + ax);
  std::vector<std::string> names = s.grf_names;
  names.insert(names.end(), {"com/y", "com_velocity/y"});
  const bool apex = indexOf(on, "com/apex_height") >= 0;
  if (apex) names.push_back("com/apex_height");
  std::vector<std::vector<double>> Y = evaluateOutputs(plant, tr, names);
  const size_t ng = s.grf_names.size();
  s.grf.assign(Y.begin(), Y.begin() + static_cast<long>(ng));
  s.fx = s.grf[ng - 3];
  s.fy = s.grf[ng - 2];
  s.y = Y[ng];
  s.v = Y[ng + 1];
  if (apex) s.apex = Y[ng + 2];
  return s;
}

/// Standing COM height (file comment): all coordinates 0, the vertical coordinate set so that
/// the lowest contact sphere touches the ground. Returns {com height, vertical coordinate}.
std::pair<double, double> standingComHeight(const MusculoskeletalSetup& setup, int* vertical) {
  const auto& plant = *setup.plant;
  const int nq = plant.numCoordinates();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq);
  const int j = verticalCoordinate(setup, q);
  if (j < 0)
    throw InputError("no coordinate translates the model vertically: no standing height");
  q = lowerOntoGround(setup, q, 0.0);
  Trajectory one;
  one.time = {0.0};
  one.states = Eigen::MatrixXd::Zero(1, plant.numStates());
  one.states.row(0).head(nq) = q.transpose();
  one.controls = Eigen::MatrixXd::Zero(1, plant.numControls());
  one.parameters = Eigen::VectorXd::Zero(plant.numParameters());
  *vertical = j;
  return {evaluateOutputs(plant, one, {"com/y"})[0][0], q[j]};
}

std::vector<double> column(const Eigen::MatrixXd& m, int c) {
  std::vector<double> v(m.rows());
  for (int k = 0; k < m.rows(); ++k) v[k] = m(k, c);
  return v;
}

SvgSeries series(const std::string& name, const std::vector<double>& t,
                 const std::vector<double>& f, double scale = 1.0) {
  SvgSeries s;
  s.name = name;
  for (size_t k = 0; k < t.size(); ++k) s.points.emplace_back(t[k], scale * f[k]);
  return s;
}

/// What the metrics read: a run folder, or a `dynopt simulate` folder.
struct JumpFolder {
  MusculoskeletalSetup setup;
  bodies::MusculoskeletalPlantOptions options;  ///< the plant's (run) or the defaults
  Trajectory trajectory;
  ordered_json summary;
  std::string transcription;  ///< of a run; "" for a simulation
  bool simulation = false;
};

bool isSimulationFolder(const fs::path& dir) {
  std::ifstream in(dir / "config.resolved.yaml");
  std::string first;
  std::getline(in, first);
  return first.rfind("# dynopt simulate settings", 0) == 0;
}

JumpFolder readJumpFolder(const fs::path& dir, const RegistrySet& reg) {
  JumpFolder f;
  std::error_code ec;
  if (!fs::is_directory(dir, ec) || !isSimulationFolder(dir)) {
    MusculoskeletalRun run = readMusculoskeletalRun(dir, reg);
    f.setup = std::move(run.setup);
    f.trajectory = std::move(run.run.trajectory);
    f.summary = std::move(run.run.summary);
    f.transcription = run.run.task.config.transcription.type;
    f.options = run.run.task.config.plant.as<MusculoskeletalPlantConfig>().options();
    return f;
  }
  // a dynopt simulate folder: its settings name the model file (loaded with the default
  // plant options, as dynopt simulate loads it); states.csv and controls.csv hold the motion
  f.simulation = true;
  const fs::path cfg = dir / "config.resolved.yaml";
  std::ifstream in(cfg);
  std::stringstream text;
  text << in.rdbuf();
  const ConfigNode root = parseYaml(text.str(), cfg.string());
  const ConfigNode* model = root.isMap() ? root.find("model") : nullptr;
  if (!model || !model->isScalar())
    throw InputError(cfg.string() + ": no model file named (key model)");
  f.setup = loadMusculoskeletalSetup(model->scalar(), {});
  const auto sn = f.setup.plant->stateNames(), cn = f.setup.plant->controlNames();
  std::vector<Table> tables;
  for (const char* name : {"states.csv", "controls.csv"}) {
    if (!fs::is_regular_file(dir / name, ec))
      throw InputError(dir.string() + ": no " + name + " (not a dynopt simulate folder?)");
    tables.push_back(readTable(dir / name));
    const auto& want = tables.size() == 1 ? sn : cn;
    for (const auto& c : want)
      if (indexOf(tables.back().columns, c) < 0)
        throw InputError((dir / name).string() + ": no column '" + c + "' of the model " +
                         model->scalar());
  }
  f.trajectory = trajectoryFromTables(tables, sn, cn);
  f.trajectory.parameters = Eigen::VectorXd::Zero(f.setup.plant->numParameters());
  const fs::path sum = dir / "summary.json";
  std::ifstream sj(sum);
  if (sj) {
    try {
      f.summary = ordered_json::parse(sj);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(sum.string() + ": not valid JSON (" + e.what() + ")");
    }
  }
  if (!f.summary.is_object()) f.summary = ordered_json::object();
  return f;
}

/// The re-simulation block (file comment).
ordered_json resimulation(const JumpFolder& run, const Liftoff& colloc, double g) {
  const Trajectory& tr = run.trajectory;
  const Resimulation rs = resimulateSolution(run.setup, run.options, tr);
  const SimulationResult& r = rs.result;
  ordered_json j = resimulationHeader(rs);
  if (r.trajectory.size() < 2) return j;
  const Trajectory& st = r.trajectory;
  const JumpSeries s = evaluateSeries(rs.plant(), st);
  const Liftoff lo = findLiftoff(st.time, s.fy, s.y, s.v, g);
  j["lifted_off"] = lo.lifted_off;
  j["liftoff_time_s"] = lo.time;
  j["takeoff_velocity_m_s"] = lo.velocity;
  j["apex_com_height_m"] = lo.apex;
  j["apex_difference_m"] = lo.apex - colloc.apex;
  j["within_1cm"] = r.completed && std::abs(lo.apex - colloc.apex) <= 0.01;
  const double vf = s.v.back();
  j["apex_at_tf_m"] = s.y.back() + std::pow(std::max(vf, 0.0), 2) / (2.0 * g);
  const auto& plant = rs.plant();
  const std::vector<std::string> names = plant.stateNames();
  const std::vector<std::string> coordinates(names.begin(), names.begin() + plant.numCoordinates());
  const StateDifference dq = largestDifference(st, tr, coordinates);
  j["max_coordinate_difference"] = dq.value;
  j["max_coordinate_difference_at"] = dq.at;
  return j;
}

}  // namespace

Liftoff findLiftoff(const std::vector<double>& t, const std::vector<double>& fy,
                    const std::vector<double>& y, const std::vector<double>& v, double g) {
  const size_t n = t.size();
  if (n == 0 || fy.size() != n || y.size() != n || v.size() != n)
    throw InternalError("findLiftoff: series sizes");
  Liftoff lo;
  lo.time = t.back();
  lo.last_row = static_cast<int>(n) - 1;
  // the crossing into the row interval [k-1, k] (k = 0: starts below), interpolated
  const auto crossing = [&](size_t k) {
    if (k == 0) return t[0];
    const double w = (fy[k - 1] - kLiftoffForce) / (fy[k - 1] - fy[k]);
    return t[k - 1] + w * (t[k] - t[k - 1]);
  };
  for (size_t k = 0; k < n; ++k) {
    if (!(fy[k] <= kLiftoffForce) || (k > 0 && fy[k - 1] <= kLiftoffForce)) continue;
    // a flight starts at row k: it counts when it lasts kMinFlight or runs to the end
    size_t e = k;
    while (e + 1 < n && fy[e + 1] <= kLiftoffForce) ++e;
    const double start = crossing(k);
    if (e + 1 == n || t[e] - start >= kMinFlight) {
      lo.lifted_off = true;
      lo.time = start;
      lo.last_row = k == 0 ? 0 : static_cast<int>(k) - 1;
      break;
    }
  }
  lo.height = at(t, y, lo.time);
  lo.velocity = at(t, v, lo.time);
  const double up = std::max(lo.velocity, 0.0);
  lo.apex = lo.height + up * up / (2.0 * g);
  return lo;
}

std::optional<double> firstCrossing(const std::vector<double>& t, const std::vector<double>& f,
                                    double threshold) {
  if (t.empty()) return std::nullopt;
  if (f[0] > threshold) return t[0];
  for (size_t k = 1; k < t.size(); ++k)
    if (f[k] > threshold)
      return t[k - 1] + (threshold - f[k - 1]) / (f[k] - f[k - 1]) * (t[k] - t[k - 1]);
  return std::nullopt;
}

std::string extensorGroup(const std::string& muscle) {
  for (const auto& g : groupSpecs())
    for (const char* p : g.globs)
      if (globMatch(p, muscle)) return g.name;
  return "";
}

bool isJumpTask(const TaskConfig& task) {
  if (task.plant.type != "musculoskeletal") return false;
  for (const auto& c : task.problem.costs)
    if (mentions(ComponentIo::write(c), "com/apex_height")) return true;
  return false;
}

JumpMetricsFiles computeJumpMetrics(const fs::path& dir, const RegistrySet& reg,
                                    const JumpMetricsOptions& options) {
  const JumpFolder run = readJumpFolder(dir, reg);
  const auto& plant = *run.setup.plant;
  const Trajectory& tr = run.trajectory;
  const int n = tr.size();
  if (n < 2) throw InputError(dir.string() + ": fewer than 2 trajectory rows");
  const Eigen::Vector3d& gravity = run.setup.model.gravity;
  const double g = gravity.norm();
  if (!(g > 0.0) || std::abs(gravity[1] + g) > 1e-9 * g)
    throw InputError(dir.string() + ": jump metrics need gravity along -y (the model has [" +
                     formatNumber(gravity[0]) + ", " + formatNumber(gravity[1]) + ", " +
                     formatNumber(gravity[2]) + "] m/s^2)");
  const JumpSeries s = evaluateSeries(plant, tr);
  const std::vector<double>& t = tr.time;
  const double mass = plant.totalMass(), weight = mass * g;
  const Liftoff lo = findLiftoff(t, s.fy, s.y, s.v, g);
  int vertical = -1;
  const auto [standing, standing_q] = standingComHeight(run.setup, &vertical);

  // peaks over the push-off: rows with t <= t_lo
  double peak_fy = -kInf, peak_fx = 0.0, peak_acc = -kInf, peak_acc_fd = -kInf;
  double t_peak_fy = t[0], t_peak_acc = t[0];
  for (int k = 0; k <= lo.last_row; ++k) {
    if (s.fy[k] > peak_fy) peak_fy = s.fy[k], t_peak_fy = t[k];
    peak_fx = std::max(peak_fx, std::abs(s.fx[k]));
    const double a = s.fy[k] / mass - g;
    if (a > peak_acc) peak_acc = a, t_peak_acc = t[k];
    // central differences inside, one-sided at the ends
    const int k0 = std::max(k - 1, 0), k1 = std::min(k + 1, n - 1);
    if (k1 > k0) peak_acc_fd = std::max(peak_acc_fd, (s.v[k1] - s.v[k0]) / (t[k1] - t[k0]));
  }

  // impulse-momentum over [t0, t_lo]: the trapezoid of F_y - m g against m (v_lo - v(t0))
  double impulse = 0.0;
  for (int k = 0; k < lo.last_row; ++k)
    impulse += 0.5 * (t[k + 1] - t[k]) * (s.fy[k] + s.fy[k + 1] - 2.0 * weight);
  if (lo.time > t[lo.last_row])
    impulse += 0.5 * (lo.time - t[lo.last_row]) *
               (s.fy[lo.last_row] + at(t, s.fy, lo.time) - 2.0 * weight);

  const auto& summary = run.summary;
  ordered_json j;
  j["status"] = summary.value("status", std::string());
  j["converged"] = summary.value("converged", false);
  j["source"] = run.simulation ? "dynopt simulate" : "dynopt run";
  j["transcription"] = run.transcription;
  j["rows"] = n;
  j["body_mass_kg"] = mass;
  j["body_weight_N"] = weight;
  j["gravity_m_s2"] = g;
  j["t0_s"] = t.front();
  j["tf_s"] = t.back();
  j["jump_height_m"] = lo.apex - standing;
  j["jump_height_from_squat_m"] = lo.apex - s.y.front();
  j["ballistic_rise_m"] = std::pow(std::max(lo.velocity, 0.0), 2) / (2.0 * g);
  j["takeoff_velocity_m_s"] = lo.velocity;
  j["liftoff_time_s"] = lo.time;
  j["lifted_off"] = lo.lifted_off;
  j["liftoff_force_N"] = kLiftoffForce;
  j["peak_vertical_grf_N"] = peak_fy;
  j["peak_vertical_grf_time_s"] = t_peak_fy;
  j["peak_vertical_grf_bw"] = peak_fy / weight;
  j["peak_fore_aft_grf_N"] = peak_fx;
  j["peak_com_acceleration_m_s2"] = peak_acc;
  j["peak_com_acceleration_time_s"] = t_peak_acc;
  j["peak_com_acceleration_method"] = "total vertical GRF / body mass - g (Newton's law)";
  j["peak_com_acceleration_fd_m_s2"] = jnum(peak_acc_fd);
  j["net_vertical_impulse_N_s"] = impulse;
  j["momentum_change_N_s"] = mass * (lo.velocity - s.v.front());
  j["apex_com_height_m"] = lo.apex;
  j["apex_height_output_at_tf_m"] = s.apex.empty() ? ordered_json(nullptr) : jnum(s.apex.back());
  j["max_com_height_in_run_m"] = *std::max_element(s.y.begin(), s.y.end());
  j["com_height_t0_m"] = s.y.front();
  j["com_height_liftoff_m"] = lo.height;
  j["standing_com_height_m"] = standing;
  j["standing_definition"] =
      "every coordinate 0 except " + plant.skeleton().coordinate(vertical).name + " = " +
      formatNumber(standing_q) + " m, where the lowest contact sphere touches the ground";
  j["grf_at_tf_N"] = s.fy.back();
  {
    double mr = 0.0;
    const auto cn = plant.controlNames();
    for (int c = 0; c < plant.numControls(); ++c)
      if (cn[c].rfind("tau/", 0) == 0)
        for (int k = 0; k < n; ++k) mr = std::max(mr, std::abs(tr.controls(k, c)));
    j["max_reserve_control"] = mr;
  }

  // onsets and extensor groups
  const auto cn = plant.controlNames();
  j["onset_threshold"] = kOnsetThreshold;
  ordered_json onset = ordered_json::object();
  std::map<std::string, std::optional<double>> group_onset;
  std::map<std::string, std::vector<std::string>> members;
  std::vector<std::string> plotted;  // excitations to plot
  for (const auto& ms : run.setup.model.muscles) {
    const int c = indexOf(cn, "e/" + ms.name);
    if (c < 0) continue;
    const auto on = firstCrossing(t, column(tr.controls, c), kOnsetThreshold);
    onset[ms.name] = jopt(on);
    const std::string gname = extensorGroup(ms.name);
    if (gname.empty()) continue;
    members[gname].push_back(ms.name);
    auto& go = group_onset[gname];
    if (on && (!go || *on < *go)) go = on;
  }
  j["onset_time_s"] = onset;
  ordered_json groups = ordered_json::object();
  std::vector<std::pair<double, std::string>> order;
  for (const auto& gs : groupSpecs()) {
    const auto it = members.find(gs.name);
    if (it == members.end()) continue;
    const auto& go = group_onset[gs.name];
    groups[gs.name] = {{"muscles", it->second}, {"onset_time_s", jopt(go)}};
    if (go) order.emplace_back(*go, gs.name);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  j["extensor_groups"] = groups;
  ordered_json ord = ordered_json::array();
  for (const auto& o : order) ord.push_back(o.second);
  j["extensor_group_order"] = ord;
  {
    const auto get = [&](const char* g) {
      const auto it = group_onset.find(g);
      return it == group_onset.end() ? std::optional<double>() : it->second;
    };
    const auto h = get("hip"), k = get("knee"), a = get("ankle");
    j["proximal_to_distal"] =
        h && k && a ? ordered_json(*h < *a && *k < *a) : ordered_json(nullptr);
  }
  j["paper"] = {{"source", "Pandy & Anderson (2000); Anderson & Pandy (1999) CMBBE 2:201, model"},
                {"jump_height_m", 0.369},
                {"takeoff_velocity_m_s", 2.3},
                {"peak_vertical_grf_N", 2000.0},
                {"peak_fore_aft_grf_N", 270.0},
                {"peak_com_acceleration_m_s2", 19.0},
                {"order", "back, hip and knee extensors before the ankle plantarflexors"}};
  if (options.resimulate && !run.simulation)
    j["resimulation"] = resimulation(run, lo, g);

  JumpMetricsFiles f;
  f.metrics = j;
  f.simulation = run.simulation;
  // grf.csv
  {
    std::ostringstream csv;
    csv << "time";
    for (const auto& nm : s.grf_names) csv << "," << nm;
    csv << "\n";
    for (int k = 0; k < n; ++k) {
      csv << formatValue(t[k]);
      for (const auto& col : s.grf) csv << "," << formatValue(col[k]);
      csv << "\n";
    }
    f.grf_csv = csv.str();
  }
  // plots
  {
    SvgPlot p;
    p.title = "Ground reaction forces";
    p.xlabel = "time (s)";
    p.ylabel = "force (N)";
    p.mark_min = false;
    p.series.push_back(series("total vertical", t, s.fy));
    for (size_t gi = 0; gi < s.groups.size(); ++gi)
      p.series.push_back(series(s.groups[gi] + " vertical", t, s.grf[3 * gi + 1]));
    p.series.push_back(series("total fore-aft", t, s.fx));
    f.grf_svg = renderSvgPlot(p);
  }
  {
    SvgPlot p;
    p.title = "Joint angles";
    p.xlabel = "time (s)";
    p.ylabel = "angle (deg)";
    p.mark_min = false;
    const auto& sk = plant.skeleton();
    const auto coords = sk.coordinateNames();
    // the sagittal-plane angles when the model names them, else every rotation
    const std::vector<std::string> sagittal = {"pelvis_tilt", "lumbar_extension",
                                               "hip_flexion_r", "knee_angle_r", "ankle_angle_r"};
    bool named = false;
    for (const auto& c : sagittal) named = named || indexOf(coords, c) >= 0;
    for (int q = 0; q < sk.numCoordinates(); ++q) {
      const bool show = named ? indexOf(sagittal, coords[q]) >= 0
                              : rotational(sk, q) && !leftTwin(coords[q], coords);
      if (show) p.series.push_back(series(coords[q], t, column(tr.states, q), 180.0 / M_PI));
    }
    if (named) p.title = "Sagittal joint angles (right side)";
    f.angles_svg = renderSvgPlot(p);
  }
  {
    SvgPlot p;
    p.title = "Excitations of the extensors";
    p.xlabel = "time (s)";
    p.ylabel = "excitation (-)";
    p.mark_min = false;
    std::vector<std::string> muscles;
    for (const auto& ms : run.setup.model.muscles) muscles.push_back(ms.name);
    const bool any = !members.empty();
    const auto add = [&](const std::string& m, const std::string& label) {
      const int c = indexOf(cn, "e/" + m);
      if (c >= 0 && !leftTwin(m, muscles))
        p.series.push_back(series(label, t, column(tr.controls, c)));
    };
    if (any) {  // by group, proximal to distal
      for (const auto& gs : groupSpecs())
        if (members.count(gs.name))
          for (const auto& m : members.at(gs.name)) add(m, m + " (" + gs.name + ")");
    } else {
      for (const auto& m : muscles) add(m, m);
    }
    if (!any) p.title = "Excitations";
    f.excitations_svg = renderSvgPlot(p);
  }
  return f;
}

void writeJumpMetricsFiles(const fs::path& dir, const JumpMetricsFiles& f) {
  if (!f.simulation) writeFileAtomically(dir / "grf.csv", f.grf_csv);
  writeFileAtomically(dir / "jump_grf.svg", f.grf_svg);
  writeFileAtomically(dir / "jump_angles.svg", f.angles_svg);
  writeFileAtomically(dir / "jump_excitations.svg", f.excitations_svg);
  writeFileAtomically(dir / "jump_metrics.json", f.metrics.dump(2) + "\n");
}

ordered_json writeJumpMetrics(const fs::path& dir, const RegistrySet& reg,
                              const JumpMetricsOptions& options) {
  const JumpMetricsFiles f = computeJumpMetrics(dir, reg, options);
  writeJumpMetricsFiles(dir, f);
  return f.metrics;
}

std::string jumpSummaryLine(const nlohmann::ordered_json& j) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "jump height %.4f m (from the squat %.4f m), take-off %.3f m/s at %.4f s, "
                "peak vertical GRF %.0f N (%.2f BW), peak fore-aft %.0f N",
                j["jump_height_m"].get<double>(), j["jump_height_from_squat_m"].get<double>(),
                j["takeoff_velocity_m_s"].get<double>(), j["liftoff_time_s"].get<double>(),
                j["peak_vertical_grf_N"].get<double>(), j["peak_vertical_grf_bw"].get<double>(),
                j["peak_fore_aft_grf_N"].get<double>());
  std::string s = buf;
  if (j.contains("resimulation") && j["resimulation"].contains("apex_difference_m")) {
    std::snprintf(buf, sizeof buf, "; re-simulated apex differs by %.4f m",
                  j["resimulation"]["apex_difference_m"].get<double>());
    s += buf;
  }
  return s;
}

}  // namespace dynopt::tasks
