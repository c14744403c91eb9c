#include "tasks/walk/walk_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/components/goals.hpp"
#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/svg_plot.hpp"
#include "tasks/musculoskeletal/register_musculoskeletal.hpp"
#include "tasks/musculoskeletal/resimulate.hpp"
#include "tasks/results/run_folder.hpp"

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace dynopt::tasks {

namespace {

bool endsWith(const std::string& s, const char* e) {
  const size_t n = std::char_traits<char>::length(e);
  return s.size() >= n && s.compare(s.size() - n, n, e) == 0;
}

/// One SVG plot of some curves against % of the stride.
std::string plotOf(const GaitResult& g, const std::string& title, const std::string& ylabel,
                   const std::vector<std::string>& columns) {
  SvgPlot p;
  p.title = title;
  p.xlabel = "stride (%, right heel strike at 0)";
  p.ylabel = ylabel;
  p.mark_min = false;
  for (const auto& c : columns) {
    const auto it = std::find(g.columns.begin(), g.columns.end(), c);
    if (it == g.columns.end()) continue;
    SvgSeries s;
    s.name = c;
    const auto& y = g.curves[it - g.columns.begin()];
    for (size_t i = 0; i < y.size(); ++i) s.points.emplace_back(g.curves[0][i], y[i]);
    p.series.push_back(std::move(s));
  }
  return renderSvgPlot(p);
}

/// The re-simulation block (walk_metrics.hpp).
ordered_json resimulation(const MusculoskeletalRun& run) {
  const Trajectory& tr = run.run.trajectory;
  const auto options = run.run.task.config.plant.as<MusculoskeletalPlantConfig>().options();
  const Resimulation rs = resimulateSolution(run.setup, options, tr);
  const SimulationResult& r = rs.result;
  ordered_json j = resimulationHeader(rs);
  if (r.trajectory.size() < 2) return j;
  std::vector<std::string> pelvis;
  for (const char* p : {"q/pelvis_tx", "q/pelvis_ty", "q/pelvis_tz"})
    if (indexOf(tr.state_names, p) >= 0) pelvis.push_back(p);
  const StateDifference dp = largestDifference(r.trajectory, tr, pelvis, true);
  j["simulated_until_s"] = r.trajectory.time.back();
  j["pelvis_max_difference_m"] = dp.value;
  j["pelvis_max_difference_time_s"] = dp.time;
  j["within_2cm"] = r.completed && dp.value <= 0.02;
  const auto& plant = rs.plant();
  const std::vector<std::string> names = plant.stateNames();
  const std::vector<std::string> coordinates(names.begin(), names.begin() + plant.numCoordinates());
  const StateDifference dq = largestDifference(r.trajectory, tr, coordinates);
  j["max_coordinate_difference"] = dq.value;
  j["max_coordinate_difference_at"] = dq.at;
  return j;
}

}  // namespace

bool isWalkTask(const TaskConfig& task) {
  if (task.plant.type != "musculoskeletal") return false;
  for (const auto& c : task.problem.endpoint_constraints) {
    if (c.type != "periodic") continue;
    for (const auto& m : c.as<PeriodicConfig>().map)
      if (m.from != m.to) return true;
  }
  return false;
}

WalkMetricsFiles computeWalkMetrics(const fs::path& dir, const RegistrySet& reg,
                                    const GaitOptions& options, bool resimulate) {
  const MusculoskeletalRun run = readMusculoskeletalRun(dir, reg);
  const auto& plant = run.plant();
  const Trajectory& tr = run.run.trajectory;
  const auto column = [&](const std::string& name, bool required) -> std::vector<double> {
    const int i = indexOf(tr.state_names, name);
    if (i < 0) {
      if (!required) return {};
      throw InputError(dir.string() + ": walk metrics need the state '" + name + "'" +
                       didYouMean(name, tr.state_names));
    }
    return std::vector<double>(tr.states.col(i).data(), tr.states.col(i).data() + tr.size());
  };
  HalfCycle h;
  h.time = tr.time;
  h.pelvis_forward = column("q/pelvis_tx", true);
  h.pelvis_lateral = column("q/pelvis_tz", false);
  const std::vector<std::string> outs = {"grf/right/x", "grf/right/y", "grf/right/z",
                                         "grf/left/x",  "grf/left/y",  "grf/left/z",
                                         "metabolic_rate_with_basal"};
  const auto offered = plant.outputNames();
  for (const auto& o : outs)
    if (indexOf(offered, o) < 0)
      throw InputError(dir.string() + ": walk metrics need the plant output '" + o +
                       "' (contact groups right and left)" + didYouMean(o, offered));
  const auto Y = evaluateOutputs(plant, tr, outs);
  for (int a = 0; a < 3; ++a) h.right.grf[a] = Y[a], h.left.grf[a] = Y[3 + a];
  h.metabolic_rate = Y[6];
  for (const auto& [leg, side] : {std::pair<LegSeries*, const char*>{&h.right, "_r"},
                                  std::pair<LegSeries*, const char*>{&h.left, "_l"}}) {
    leg->hip_flexion = column(std::string("q/hip_flexion") + side, true);
    leg->knee_angle = column(std::string("q/knee_angle") + side, true);
    leg->ankle_angle = column(std::string("q/ankle_angle") + side, true);
  }
  const auto control = [&](int j) {
    return std::vector<double>(tr.controls.col(j).data(), tr.controls.col(j).data() + tr.size());
  };
  for (int j = 0; j < static_cast<int>(tr.control_names.size()); ++j) {
    const std::string& c = tr.control_names[j];
    if (c.rfind("e/", 0) != 0) continue;
    const bool right = endsWith(c, "_r"), left = endsWith(c, "_l");
    const std::string partner = c.substr(0, c.size() - 2) + (right ? "_l" : "_r");
    const int k = right || left ? indexOf(tr.control_names, partner) : -1;
    if (left && k >= 0) continue;  // the right partner's column carries it
    h.muscles.push_back({c, control(j), k >= 0 ? control(k) : control(j)});
  }
  h.mass = plant.totalMass();
  h.gravity = run.setup.model.gravity.norm();
  h.simpson = run.run.task.config.transcription.type == "hermite_simpson";

  const GaitResult g = analyseGait(h, options);
  WalkMetricsFiles f;
  f.metrics["run"] = dir.filename().string();
  f.metrics["half_cycle_s"] = tr.time.back() - tr.time.front();
  for (const auto& [k, v] : g.metrics.items()) f.metrics[k] = v;
  // feet passing through each other: the smallest mediolateral gap between the contact
  // spheres of the two calcanei and of the two toes over the rows (contact_gap outputs)
  std::vector<std::string> feet, gap_outputs;
  for (const char* b : {"calcn", "toes"}) {
    const std::string o = std::string("contact_gap/") + b + "_r/" + b + "_l";
    if (indexOf(offered, o) >= 0) feet.push_back(b), gap_outputs.push_back(o);
  }
  const auto G = evaluateOutputs(plant, tr, gap_outputs);
  ordered_json gaps = ordered_json::object();
  for (size_t i = 0; i < feet.size(); ++i)
    gaps[feet[i]] = *std::min_element(G[i].begin(), G[i].end());
  f.metrics["min_foot_gap_m"] = gaps;
  if (resimulate) f.metrics["resimulation"] = resimulation(run);
  f.curves_csv = g.curves_csv;
  f.plots.emplace_back("walk_grf.svg",
                       plotOf(g, "Right ground reaction force", "force (body weights)",
                              {"grf_vertical_bw", "grf_fore_aft_bw", "grf_lateral_bw"}));
  f.plots.emplace_back("walk_angles.svg",
                       plotOf(g, "Right leg joint angles", "angle (deg)",
                              {"hip_flexion_deg", "knee_flexion_deg", "ankle_angle_deg"}));
  std::vector<std::string> ex;
  for (const auto& m : h.muscles) ex.push_back(m.name);
  f.plots.emplace_back("walk_excitations.svg",
                       plotOf(g, "Excitations (right leg and midline)", "excitation (-)", ex));
  return f;
}

ordered_json writeWalkMetrics(const fs::path& dir, const RegistrySet& reg, bool resimulate) {
  const WalkMetricsFiles f = computeWalkMetrics(dir, reg, {}, resimulate);
  writeFileAtomically(dir / "gait_curves.csv", f.curves_csv);
  for (const auto& [name, svg] : f.plots) writeFileAtomically(dir / name, svg);
  writeFileAtomically(dir / "walk_metrics.json", f.metrics.dump(2) + "\n");
  return f.metrics;
}

std::string walkSummaryLine(const ordered_json& j) {
  const auto num = [&](const char* k) {
    return j.contains(k) && j[k].is_number() ? j[k].get<double>() : std::nan("");
  };
  char line[256];
  std::snprintf(line, sizeof line,
                "speed %.1f m/min, stride %.2f m, cadence %.0f steps/min, stance %.1f %%, "
                "metabolic rate %.2f W/kg, cost of transport %.2f J/(kg m)",
                num("speed_m_per_min"), num("stride_length_m"), num("cadence_steps_per_min"),
                100.0 * num("stance_fraction"), num("metabolic_rate_W_per_kg"),
                num("cost_of_transport_J_per_kg_m"));
  std::string out = line;
  if (j.contains("resimulation") && j["resimulation"].contains("pelvis_max_difference_m")) {
    const auto& r = j["resimulation"];
    if (r["completed"].get<bool>())
      std::snprintf(line, sizeof line, "; re-simulated pelvis within %.4f m",
                    r["pelvis_max_difference_m"].get<double>());
    else
      std::snprintf(line, sizeof line,
                    "; re-simulation stopped at %.4f s (%s), pelvis within %.4f m until then",
                    r["simulated_until_s"].get<double>(),
                    r.value("failure", std::string("stopped")).c_str(),
                    r["pelvis_max_difference_m"].get<double>());
    out += line;
  }
  return out;
}

}  // namespace dynopt::tasks
