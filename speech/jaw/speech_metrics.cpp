#include "speech/jaw/speech_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "bodies/metabolics/muscle_metabolics.hpp"
#include "bodies/models/model_file.hpp"
#include "bodies/models/model_paths.hpp"
#include "engine/ocp/plant.hpp"
#include "engine/core/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/table_io.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"
#include "tasks/musculoskeletal/fit_paths.hpp"
#include "tasks/results/run_folder.hpp"

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace dynopt::speech {

namespace {

bool startsWith(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

/// JSON number or null for non-finite values.
ordered_json jnum(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

/// Integral over the rows with Simpson on triples (HS grid) or the trapezoid.
double integrate(const std::vector<double>& t, const std::vector<double>& f, bool simpson) {
  const size_t n = t.size();
  double s = 0.0;
  if (simpson && n >= 3 && n % 2 == 1) {
    for (size_t k = 0; k + 2 < n; k += 2) s += (t[k + 2] - t[k]) / 6.0 * (f[k] + 4.0 * f[k + 1] + f[k + 2]);
    return s;
  }
  for (size_t k = 0; k + 1 < n; ++k) s += 0.5 * (t[k + 1] - t[k]) * (f[k] + f[k + 1]);
  return s;
}

struct Burst {
  double peak = 0.0, peak_phase = 0.0, onset_phase = 0.0, offset_phase = 0.0, duty = 0.0;
  double mean = 0.0, min = 0.0;
};

/// Burst of a periodic signal sampled at phases ph (rows; the last row is the period end).
Burst burstOf(const std::vector<double>& ph, const std::vector<double>& g, bool simpson,
              const std::vector<double>& t) {
  Burst b;
  const size_t n = g.size();
  size_t ip = 0, imin = 0;
  for (size_t k = 0; k < n; ++k) {
    if (g[k] > g[ip]) ip = k;
    if (g[k] < g[imin]) imin = k;
  }
  b.peak = g[ip];
  b.min = g[imin];
  b.peak_phase = std::fmod(ph[ip], 1.0);
  const double T = t.back() - t.front();
  b.mean = T > 0 ? integrate(t, g, simpson) / T : 0.0;
  const double thr = b.min + 0.5 * (b.peak - b.min);
  if (!(b.peak - b.min > 1e-9)) {
    b.onset_phase = b.offset_phase = std::nan("");
    b.duty = 1.0;
    return b;
  }
  // walk backwards / forwards from the peak (periodic: rows 0 and n-1 are the same instant)
  const size_t m = n - 1;  // distinct rows
  auto at = [&](long k) { return g[((k % (long)m) + (long)m) % (long)m]; };
  auto phase = [&](long k) {
    const long kk = ((k % (long)m) + (long)m) % (long)m;
    return ph[kk];
  };
  long a = static_cast<long>(ip % m), steps = 0;
  while (at(a - 1) >= thr && steps < (long)m) --a, ++steps;
  // interpolate the crossing between a-1 (below) and a (above)
  {
    const double g0 = at(a - 1), g1 = at(a);
    const double p0 = phase(a - 1), p1 = phase(a) < p0 ? phase(a) + 1.0 : phase(a);
    const double f = g1 != g0 ? (thr - g0) / (g1 - g0) : 0.0;
    b.onset_phase = std::fmod(p0 + f * (p1 - p0) + 1.0, 1.0);
  }
  long e = static_cast<long>(ip % m);
  steps = 0;
  while (at(e + 1) >= thr && steps < (long)m) ++e, ++steps;
  {
    const double g0 = at(e), g1 = at(e + 1);
    const double p0 = phase(e), p1 = phase(e + 1) < p0 ? phase(e + 1) + 1.0 : phase(e + 1);
    const double f = g1 != g0 ? (g0 - thr) / (g0 - g1) : 0.0;
    b.offset_phase = std::fmod(p0 + f * (p1 - p0) + 1.0, 1.0);
  }
  std::vector<double> above(n);
  for (size_t k = 0; k < n; ++k) above[k] = g[k] >= thr ? 1.0 : 0.0;
  b.duty = T > 0 ? integrate(t, above, false) / T : 0.0;
  return b;
}

ordered_json burstJson(const Burst& b) {
  return {{"peak_drive", jnum(b.peak)},       {"min_drive", jnum(b.min)},
          {"mean_drive", jnum(b.mean)},       {"peak_phase", jnum(b.peak_phase)},
          {"onset_phase", jnum(b.onset_phase)}, {"offset_phase", jnum(b.offset_phase)},
          {"duty", jnum(b.duty)}};
}

/// Phase by which b follows a, in [0, 1) (periodic).
double phaseLag(double a, double b) { return std::fmod(b - a + 10.0, 1.0); }

}  // namespace

std::string muscleGroup(const std::string& m) {
  if (startsWith(m, "temporalis") || startsWith(m, "masseter") || m == "medial_pterygoid")
    return "closers";
  if (startsWith(m, "lateral_pterygoid") || m == "digastric_anterior" ||
      startsWith(m, "mylohyoid") || m == "geniohyoid")
    return "openers";
  if (m == "digastric_posterior" || m == "stylohyoid" || m == "thyrohyoid" ||
      m == "sternohyoid" || m == "omohyoid")
    return "hyoid";
  return "other";
}

ordered_json computeSpeechMetrics(const fs::path& dir, const RegistrySet& reg) {
  // the plant, exactly as the run built it, from the resolved task (the strict task reader:
  // a bad config.resolved.yaml fails with FILE:LINE:COL)
  const tasks::MusculoskeletalRun run = tasks::readMusculoskeletalRun(dir, reg);
  const PlantPtr plant = run.run.plant;
  const bodies::ModelDescription& model = run.setup.model;
  const Trajectory& tr = run.run.trajectory;
  const int n = tr.size();
  if (n < 3) throw InputError(dir.string() + ": fewer than 3 trajectory rows");
  const std::string ttype = run.run.task.config.transcription.type;
  const bool simpson = ttype == "hermite_simpson" || ttype == "hs";

  // outputs to evaluate
  const std::vector<std::string> all = plant->outputNames();
  auto has = [&](const std::string& s) { return std::find(all.begin(), all.end(), s) != all.end(); };
  std::vector<std::string> outs = {"metabolic_rate", "metabolic/activation_heat",
                                   "metabolic/maintenance_heat", "metabolic/shortening_heat",
                                   "metabolic/mechanical_work"};
  std::vector<std::string> muscles;
  for (const auto& ms : model.muscles) {
    muscles.push_back(ms.name);
    outs.push_back("metabolic_rate/" + ms.name);
  }
  const std::vector<std::string> markers = {"lower_incisor", "condyle", "hyoid"};
  std::vector<std::string> present;
  for (const auto& mk : markers)
    if (has("marker/" + mk + "/x")) {
      present.push_back(mk);
      outs.push_back("marker/" + mk + "/x");
      outs.push_back("marker/" + mk + "/y");
      outs.push_back("marker_velocity/" + mk + "/x");
      outs.push_back("marker_velocity/" + mk + "/y");
    }
  const std::vector<std::vector<double>> Y = tasks::evaluateOutputs(*plant, tr, outs);
  auto series = [&](const std::string& name) -> const std::vector<double>& {
    return Y[std::find(outs.begin(), outs.end(), name) - outs.begin()];
  };

  const double T = tr.time.back() - tr.time.front();
  const double f = 1.0 / T;
  const auto& summary = run.run.summary;

  ordered_json j;
  j["frequency_hz"] = f;
  j["period_s"] = T;
  j["status"] = summary.value("status", std::string());
  j["converged"] = summary.value("converged", false);
  j["transcription"] = ttype;
  j["quadrature"] = simpson ? "simpson" : "trapezoid";
  j["rows"] = n;

  // ---- energy -------------------------------------------------------------------------------
  const double E = integrate(tr.time, series("metabolic_rate"), simpson);
  double mass = 0.0;
  for (const auto& ms : model.muscles)
    mass += bodies::muscleMass(ms.parameters.max_isometric_force, ms.parameters.optimal_fiber_length,
                               ms.specific_tension, model.metabolics.muscle_density);
  const double floor_w = 1.0 * mass;  // 1 W/kg heat floor (Umberger 2003) x muscle mass
  ordered_json en;
  en["per_cycle_J"] = E;
  en["per_second_W"] = E / T;
  double opening_mm = std::nan("");
  if (std::find(present.begin(), present.end(), "lower_incisor") != present.end()) {
    const auto& yi = series("marker/lower_incisor/y");
    opening_mm = 1e3 * (yi.front() - *std::min_element(yi.begin(), yi.end()));
  }
  en["per_cycle_per_mm_J"] = jnum(E / opening_mm);
  en["muscle_mass_kg"] = mass;
  en["floor_W"] = floor_w;
  en["with_floor"] = {{"per_cycle_J", E + floor_w * T}, {"per_second_W", E / T + floor_w}};
  const double obj = summary.value("objective", std::nan(""));
  en["objective_J"] = jnum(obj);
  en["objective_check"] = jnum(std::abs(obj) > 0 ? (E - obj) / std::abs(obj) : std::nan(""));
  j["energy"] = en;

  ordered_json terms, terms_w;
  for (const char* t : {"activation_heat", "maintenance_heat", "shortening_heat", "mechanical_work"}) {
    const double v = integrate(tr.time, series(std::string("metabolic/") + t), simpson);
    terms[t] = v;
    terms_w[t] = v / T;
  }
  j["terms_J"] = terms;
  j["terms_W"] = terms_w;

  // ---- muscles: energy, peak excitation, group drives ----------------------------------------
  ordered_json me = ordered_json::object(), pk = ordered_json::object();
  double peak = -1.0;
  std::string peak_muscle;
  std::map<std::string, std::vector<double>> drive;
  std::map<std::string, double> f0sum;
  std::map<std::string, double> group_energy;
  const auto cn = plant->controlNames();
  for (size_t m = 0; m < muscles.size(); ++m) {
    const double em = integrate(tr.time, series("metabolic_rate/" + muscles[m]), simpson);
    me[muscles[m]] = em;
    const int jc = static_cast<int>(std::find(cn.begin(), cn.end(), "e/" + muscles[m]) - cn.begin());
    if (jc >= static_cast<int>(cn.size())) continue;
    double mx = 0.0;
    for (int k = 0; k < n; ++k) mx = std::max(mx, tr.controls(k, jc));
    pk[muscles[m]] = mx;
    if (mx > peak) peak = mx, peak_muscle = muscles[m];
    const std::string g = muscleGroup(muscles[m]);
    const double F0 = model.muscles[m].parameters.max_isometric_force;
    auto& d = drive[g];
    d.resize(n, 0.0);
    for (int k = 0; k < n; ++k) d[k] += F0 * tr.controls(k, jc);
    f0sum[g] += F0;
    group_energy[g] += em;
  }
  j["muscle_energy_J"] = me;
  ordered_json ge = ordered_json::object();
  for (const auto& [g, v] : group_energy) ge[g] = v;
  j["group_energy_J"] = ge;
  j["excitation"] = {{"peak", peak}, {"peak_muscle", peak_muscle}, {"peak_by_muscle", pk}};
  std::vector<double> ph(n);
  for (int k = 0; k < n; ++k) ph[k] = (tr.time[k] - tr.time.front()) / T;
  ordered_json bursts = ordered_json::object();
  std::map<std::string, Burst> bmap;
  for (auto& [g, d] : drive) {
    for (double& v : d) v /= f0sum[g];
    bmap[g] = burstOf(ph, d, simpson, tr.time);
    bursts[g] = burstJson(bmap[g]);
  }
  if (bmap.count("openers") && bmap.count("closers")) {
    bursts["closer_peak_lag"] =
        jnum(phaseLag(bmap["openers"].peak_phase, bmap["closers"].peak_phase));
    bursts["closer_onset_lag"] =
        jnum(phaseLag(bmap["openers"].onset_phase, bmap["closers"].onset_phase));
  }
  j["bursts"] = bursts;

  // ---- paths ----------------------------------------------------------------------------------
  ordered_json paths = ordered_json::object();
  for (const auto& mk : present) {
    const auto& x = series("marker/" + mk + "/x");
    const auto& yy = series("marker/" + mk + "/y");
    const auto& vx = series("marker_velocity/" + mk + "/x");
    const auto& vy = series("marker_velocity/" + mk + "/y");
    const auto [xmin, xmax] = std::minmax_element(x.begin(), x.end());
    const auto [ymin, ymax] = std::minmax_element(yy.begin(), yy.end());
    double vmax = 0.0;
    for (int k = 0; k < n; ++k) vmax = std::max(vmax, std::hypot(vx[k], vy[k]));
    ordered_json p = {{"x0_mm", 1e3 * x.front()},
                      {"y0_mm", 1e3 * yy.front()},
                      {"x_range_mm", 1e3 * (*xmax - *xmin)},
                      {"y_range_mm", 1e3 * (*ymax - *ymin)},
                      {"x_min_mm", 1e3 * *xmin},
                      {"x_max_mm", 1e3 * *xmax},
                      {"y_min_mm", 1e3 * *ymin},
                      {"y_max_mm", 1e3 * *ymax},
                      {"peak_speed_mm_s", 1e3 * vmax},
                      {"phase_of_lowest", ph[ymin - yy.begin()]}};
    if (mk == "lower_incisor") p["opening_mm"] = jnum(opening_mm);
    paths[mk] = p;
  }
  j["paths"] = paths;
  for (const auto& ms : {"q/condyle_translation", "q/jaw_opening"}) {
    const auto sn = plant->stateNames();
    const int i = static_cast<int>(std::find(sn.begin(), sn.end(), ms) - sn.begin());
    if (i >= static_cast<int>(sn.size())) continue;
    double lo = 1e300, hi = -1e300;
    for (int k = 0; k < n; ++k) lo = std::min(lo, tr.states(k, i)), hi = std::max(hi, tr.states(k, i));
    j["coordinates"][std::string(ms).substr(2)] = {{"min", lo}, {"max", hi}};
  }

  // ---- time series for plotting (kept in memory for writeSpeechMetrics) -----------------------
  std::ostringstream csv;
  csv << "time,phase";
  for (const auto& mk : present) csv << "," << mk << "_x_mm," << mk << "_y_mm";
  for (const auto& [g, d] : drive) csv << "," << g << "_drive";
  csv << ",metabolic_rate_W\n";
  for (int k = 0; k < n; ++k) {
    csv << formatValue(tr.time[k]) << "," << formatValue(ph[k]);
    for (const auto& mk : present)
      csv << "," << formatValue(1e3 * series("marker/" + mk + "/x")[k]) << ","
          << formatValue(1e3 * series("marker/" + mk + "/y")[k]);
    for (const auto& [g, d] : drive) csv << "," << formatValue(d[k]);
    csv << "," << formatValue(series("metabolic_rate")[k]) << "\n";
  }
  j["_paths_csv"] = csv.str();
  return j;
}

ordered_json writeSpeechMetrics(const fs::path& dir, const RegistrySet& reg) {
  ordered_json j = computeSpeechMetrics(dir, reg);
  const std::string csv = j["_paths_csv"].get<std::string>();
  j.erase("_paths_csv");
  writeFileAtomically(dir / "speech_paths.csv", csv);
  writeFileAtomically(dir / "speech_metrics.json", j.dump(2) + "\n");
  return j;
}

int speechMain(const std::vector<std::string>& args, const RegistrySet& reg) {
  static const char* usage =
      "usage: dynopt speech metrics DIR...\n\n"
      "Post-processes jaw-cycle result folders (dynopt run of configs/speech/*.yaml): writes\n"
      "DIR/speech_metrics.json (energy per cycle and per second, heat terms, work, bursts of\n"
      "closers / openers / hyoid muscles, peak excitations, incisor / condyle / hyoid paths)\n"
      "and DIR/speech_paths.csv. See speech/README.md. Exit codes: 0 ok, 2 bad input.\n"
      "\n"
      "       dynopt speech cache-paths MODEL.yaml\n\n"
      "The earlier name of dynopt model fit-paths MODEL.yaml (fits the stale path surrogates\n"
      "and stores them in the model file).\n";
  if (args.empty() || args[0] == "-h" || args[0] == "--help") {
    std::cout << usage;
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "cache-paths") {  // the earlier name of dynopt model fit-paths
    if (args.size() != 2) throw InputError("speech cache-paths: give one model file");
    const tasks::FitPathsOutcome o = tasks::fitPathsInFile(args[1]);
    std::printf("%s: %s (dynopt model fit-paths does this for any model file)\n",
                args[1].c_str(),
                o.written ? ("stored " + std::to_string(o.fit.fitted) + " fitted path surrogates")
                                .c_str()
                          : "the path surrogates are current");
    return 0;
  }
  if (args[0] != "metrics")
    throw InputError("speech: unknown subcommand '" + args[0] + "' (dynopt speech --help)");
  if (args.size() < 2) throw InputError("speech metrics: no result folder given");
  for (size_t i = 1; i < args.size(); ++i) {
    const ordered_json j = writeSpeechMetrics(args[i], reg);
    std::printf("%s: f %.3g Hz, opening %.2f mm, energy %.5g J/cycle, %.5g W, peak excitation "
                "%.3f (%s)\n",
                args[i].c_str(), j["frequency_hz"].get<double>(),
                j["paths"].contains("lower_incisor")
                    ? j["paths"]["lower_incisor"]["y_range_mm"].get<double>()
                    : std::nan(""),
                j["energy"]["per_cycle_J"].get<double>(), j["energy"]["per_second_W"].get<double>(),
                j["excitation"]["peak"].get<double>(),
                j["excitation"]["peak_muscle"].get<std::string>().c_str());
  }
  return 0;
}

}  // namespace dynopt::speech
