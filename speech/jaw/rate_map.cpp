/// \file rate_map.cpp
#include "speech/jaw/rate_map.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/svg_plot.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

namespace dynopt::speech {

namespace {

json readJson(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return json();
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return json();
  }
}

double number(const json& j, std::initializer_list<const char*> path) {
  const json* cur = &j;
  for (const char* k : path) {
    if (!cur->is_object() || !cur->contains(k)) return std::nan("");
    cur = &(*cur)[k];
  }
  return cur->is_number() ? cur->get<double>() : std::nan("");
}

json orNull(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

ordered_json computeRateMap(const fs::path& dir, double budget) {
  if (!(budget > 0.0) || !std::isfinite(budget))
    throw InputError("speech rate-map: --budget must be a power > 0 W");
  const fs::path tp = dir / "table.json";
  if (!fs::exists(tp))
    throw InputError("speech rate-map: " + tp.string() + " not found (run dynopt sweep first)");
  const json table = readJson(tp);
  if (!table.contains("axes") || !table.contains("points"))
    throw InputError("speech rate-map: " + tp.string() + " is not a sweep table");
  int fa = -1, aa = -1;
  const json& axes = table["axes"];
  for (size_t i = 0; i < axes.size(); ++i) {
    const std::string key = axes[i].value("key", std::string());
    if (key == "problem.time.final") fa = static_cast<int>(i);
    else if (key.size() >= 9 && key.compare(key.size() - 9, 9, "amplitude") == 0)
      aa = static_cast<int>(i);
    else
      throw InputError("speech rate-map: " + tp.string() + ": axis '" + key +
                       "' is neither the frequency (problem.time.final) nor the amplitude");
  }
  if (fa < 0 || aa < 0)
    throw InputError("speech rate-map: " + tp.string() +
                     ": needs a frequency axis (problem.time.final, values in Hz) and an "
                     "amplitude axis (values in m)");
  std::vector<double> fs_hz, as_m;
  for (const auto& v : axes[fa]["values"]) fs_hz.push_back(std::stod(v.get<std::string>()));
  for (const auto& v : axes[aa]["values"]) as_m.push_back(std::stod(v.get<std::string>()));
  const size_t nf = fs_hz.size(), na = as_m.size();
  const double nan = std::nan("");
  std::vector<std::vector<double>> E(na, std::vector<double>(nf, nan)), P = E, Pf = E, Ef = E;
  const std::string fkey = axes[fa]["key"], akey = axes[aa]["key"];
  for (const auto& row : table["points"]) {
    if (!row.value("converged", false) || !row.contains("result")) continue;
    const double f = row[fkey].is_number() ? row[fkey].get<double>() : nan;
    const double a = row[akey].is_number() ? row[akey].get<double>() : nan;
    size_t i = nf, k = na;
    for (size_t q = 0; q < nf; ++q) if (fs_hz[q] == f) i = q;
    for (size_t q = 0; q < na; ++q) if (as_m[q] == a) k = q;
    if (i == nf || k == na) continue;
    // the point folder under this sweep folder (the table's path is relative to where the
    // sweep ran)
    const fs::path pd = dir / "points" / fs::path(row["result"].get<std::string>()).filename();
    const json m = readJson(pd / "speech_metrics.json");
    E[k][i] = number(m, {"energy", "per_cycle_J"});
    P[k][i] = number(m, {"energy", "per_second_W"});
    Ef[k][i] = number(m, {"energy", "with_floor", "per_cycle_J"});
    Pf[k][i] = number(m, {"energy", "with_floor", "per_second_W"});
  }
  ordered_json out;
  out["sweep"] = dir.string();
  out["budget_W"] = budget;
  out["frequencies_hz"] = fs_hz;
  out["amplitudes_m"] = as_m;
  auto grid = [&](const std::vector<std::vector<double>>& g) {
    json rows = json::array();
    for (const auto& r : g) {
      json row = json::array();
      for (double v : r) row.push_back(orNull(v));
      rows.push_back(row);
    }
    return rows;
  };
  out["energy_per_cycle_J"] = grid(E);  // [A][f]
  out["power_W"] = grid(P);
  out["energy_per_cycle_with_floor_J"] = grid(Ef);
  out["power_with_floor_W"] = grid(Pf);
  auto minima = [&](const std::vector<std::vector<double>>& g) {
    json list = json::array();
    for (size_t k = 0; k < na; ++k) {
      int best = -1;
      for (size_t i = 0; i < nf; ++i)
        if (std::isfinite(g[k][i]) && (best < 0 || g[k][i] < g[k][best]))
          best = static_cast<int>(i);
      list.push_back({{"amplitude_m", as_m[k]},
                      {"frequency_hz", best < 0 ? json(nullptr) : json(fs_hz[best])},
                      {"energy_per_cycle_J", best < 0 ? json(nullptr) : json(g[k][best])}});
    }
    return list;
  };
  out["minimum_per_amplitude"] = minima(E);
  out["minimum_per_amplitude_with_floor"] = minima(Ef);
  auto within = [&](const std::vector<std::vector<double>>& g) {
    json list = json::array();
    for (size_t i = 0; i < nf; ++i) {
      int best = -1;
      for (size_t k = 0; k < na; ++k)
        if (std::isfinite(g[k][i]) && g[k][i] <= budget && (best < 0 || as_m[k] > as_m[best]))
          best = static_cast<int>(k);
      list.push_back({{"frequency_hz", fs_hz[i]},
                      {"largest_amplitude_m", best < 0 ? json(nullptr) : json(as_m[best])},
                      {"power_W", best < 0 ? json(nullptr) : json(g[best][i])}});
    }
    return list;
  };
  out["largest_amplitude_within_budget"] = within(P);
  out["largest_amplitude_within_budget_with_floor"] = within(Pf);
  return out;
}

ordered_json writeRateMap(const fs::path& dir, double budget) {
  const ordered_json m = computeRateMap(dir, budget);
  const auto& fs_hz = m["frequencies_hz"];
  const auto& as_m = m["amplitudes_m"];
  SvgHeatMap h;
  h.title = "net muscle energy per cycle (J) over rate and opening";
  h.log_scale = true;  // the energies span ~30x from 5 to 15 mm
  h.xlabel = "f (Hz)";
  h.ylabel = "A (mm)";
  h.zlabel = "energy per cycle (J)";
  for (const auto& f : fs_hz) h.x.push_back(f.get<double>());
  for (const auto& a : as_m) h.y.push_back(1e3 * a.get<double>());
  for (const auto& row : m["energy_per_cycle_J"]) {
    std::vector<double> r;
    for (const auto& v : row) r.push_back(v.is_number() ? v.get<double>() : std::nan(""));
    h.z.push_back(r);
  }
  for (size_t k = 0; k < as_m.size(); ++k) {
    const auto& e = m["minimum_per_amplitude"][k];
    if (!e["frequency_hz"].is_number()) continue;
    for (size_t i = 0; i < fs_hz.size(); ++i)
      if (fs_hz[i].get<double>() == e["frequency_hz"].get<double>())
        h.marks.push_back({static_cast<int>(i), static_cast<int>(k), 0});
  }
  for (size_t i = 0; i < fs_hz.size(); ++i) {
    const auto& e = m["largest_amplitude_within_budget"][i];
    if (!e["largest_amplitude_m"].is_number()) continue;
    for (size_t k = 0; k < as_m.size(); ++k)
      if (as_m[k].get<double>() == e["largest_amplitude_m"].get<double>())
        h.marks.push_back({static_cast<int>(i), static_cast<int>(k), 1});
  }
  char budget_name[96];
  std::snprintf(budget_name, sizeof budget_name, "largest A with power <= %g W (net)", budget);
  h.mark_names = {"least energy per cycle for this A", budget_name};
  writeFileAtomically(dir / "energy_map.svg", renderSvgHeatMap(h));
  writeFileAtomically(dir / "rate_map.json", m.dump(2) + "\n");
  return m;
}

}  // namespace dynopt::speech
