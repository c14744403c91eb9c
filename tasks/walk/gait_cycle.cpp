#include "tasks/walk/gait_cycle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "engine/core/error.hpp"
#include "engine/io/table_io.hpp"

using nlohmann::ordered_json;

namespace dynopt::tasks {

namespace {

constexpr int kSamples = 2000;  ///< uniform samples of the stride for the measures
constexpr double kDeg = 180.0 / std::numbers::pi;

ordered_json jnum(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }
double round1(double v) { return std::round(10.0 * v) / 10.0; }

/// A periodic curve of the stride: values at times s in [0, 2T] (first and last equal).
struct StrideCurve {
  std::vector<double> s, y;
  /// Linear interpolation at s (taken modulo the period).
  double at(double t) const {
    const double P = s.back();
    t = std::fmod(t, P);
    if (t < 0) t += P;
    const auto it = std::upper_bound(s.begin(), s.end(), t);
    const size_t k = std::clamp<size_t>(it - s.begin(), 1, s.size() - 1);
    const double a = (t - s[k - 1]) / (s[k] - s[k - 1]);
    return (1.0 - a) * y[k - 1] + a * y[k];
  }
};

/// The stride curve of a quantity: `a` over the first half, sign * `b` over the second.
StrideCurve stride(const std::vector<double>& time, const std::vector<double>& a,
                   const std::vector<double>& b, double sign) {
  const size_t n = time.size();
  if (a.size() != n || b.size() != n)
    throw InputError("walk metrics: a series has " + std::to_string(a.size()) + " / " +
                     std::to_string(b.size()) + " rows, the time " + std::to_string(n));
  const double T = time.back() - time.front();
  StrideCurve c;
  for (size_t k = 0; k < n; ++k) {
    c.s.push_back(time[k] - time.front());
    c.y.push_back(a[k]);
  }
  for (size_t k = 1; k < n; ++k) {
    c.s.push_back(T + time[k] - time.front());
    c.y.push_back(sign * b[k]);
  }
  return c;
}

/// Circular runs of `on` (size M, sample i at phase i/M): [start, end) in fractional samples,
/// the crossings placed by linear interpolation of v - level.
std::vector<std::pair<double, double>> runs(const std::vector<double>& v, double level) {
  const int M = static_cast<int>(v.size());
  std::vector<std::pair<double, double>> out;
  const auto on = [&](int i) { return v[((i % M) + M) % M] > level; };
  int first_off = -1;
  for (int i = 0; i < M; ++i)
    if (!on(i)) {
      first_off = i;
      break;
    }
  if (first_off < 0) return {{0.0, static_cast<double>(M)}};  // always on
  const auto cross = [&](int i) {  // between samples i-1 (one state) and i (the other)
    const double a = v[((i - 1) % M + M) % M] - level, b = v[i % M] - level;
    return (i - 1) + (a == b ? 0.5 : a / (a - b));
  };
  for (int i = first_off + 1; i <= first_off + M; ++i) {
    if (on(i) && !on(i - 1)) {
      const double start = cross(i);
      int j = i;
      while (on(j)) ++j;
      out.emplace_back(start, cross(j));
      i = j;
    }
  }
  return out;
}

/// Integral over the rows: Simpson on triples or the trapezoid.
double integrate(const std::vector<double>& t, const std::vector<double>& f, bool simpson) {
  const size_t n = t.size();
  double s = 0.0;
  if (simpson && n >= 3 && n % 2 == 1) {
    for (size_t k = 0; k + 2 < n; k += 2)
      s += (t[k + 2] - t[k]) / 6.0 * (f[k] + 4.0 * f[k + 1] + f[k + 2]);
    return s;
  }
  for (size_t k = 0; k + 1 < n; ++k) s += 0.5 * (t[k + 1] - t[k]) * (f[k] + f[k + 1]);
  return s;
}

}  // namespace

GaitResult analyseGait(const HalfCycle& h, const GaitOptions& o) {
  const auto& t = h.time;
  const size_t n = t.size();
  if (n < 3) throw InputError("walk metrics: fewer than 3 rows in the half cycle");
  for (size_t k = 1; k < n; ++k)
    if (!(t[k] > t[k - 1])) throw InputError("walk metrics: time is not increasing");
  if (!(h.mass > 0.0) || !(h.gravity > 0.0))
    throw InputError("walk metrics: body mass and gravity must be positive");
  const double T = t.back() - t.front(), P = 2.0 * T, bw = h.mass * h.gravity;
  const double travel = h.pelvis_forward.back() - h.pelvis_forward.front();

  // ---- events: stance of the right foot on the periodic stride ------------------------------
  const StrideCurve fy = stride(t, h.right.grf[1], h.left.grf[1], 1.0);
  std::vector<double> g(kSamples);
  for (int i = 0; i < kSamples; ++i) g[i] = fy.at(P * i / kSamples);
  const auto contact = runs(g, o.contact_threshold);
  if (contact.empty())
    throw InputError("walk metrics: the right vertical ground force never exceeds " +
                     formatValue(o.contact_threshold) + " N: no stance");
  if (contact.size() == 1 && contact[0].second - contact[0].first >= kSamples)
    throw InputError("walk metrics: the right foot never leaves the ground (vertical force > " +
                     formatValue(o.contact_threshold) + " N throughout): no swing");
  const auto stance = *std::max_element(contact.begin(), contact.end(), [](auto a, auto b) {
    return a.second - a.first < b.second - b.first;
  });
  const double s_hs = P * stance.first / kSamples;  // heel strike, s from the half cycle's t0
  const double stance_fraction = (stance.second - stance.first) / kSamples;
  const double p_to = 100.0 * stance_fraction;

  // ---- every curve in % of the stride from heel strike -------------------------------------
  struct Curve {
    std::string name;
    StrideCurve c;
    double scale;
  };
  std::vector<Curve> cs;
  const auto add = [&](const std::string& name, const std::vector<double>& a,
                       const std::vector<double>& b, double sign, double scale) {
    cs.push_back({name, stride(t, a, b, sign), scale});
  };
  add("grf_vertical_bw", h.right.grf[1], h.left.grf[1], 1.0, 1.0 / bw);
  add("grf_fore_aft_bw", h.right.grf[0], h.left.grf[0], 1.0, 1.0 / bw);
  add("grf_lateral_bw", h.right.grf[2], h.left.grf[2], -1.0, 1.0 / bw);
  add("hip_flexion_deg", h.right.hip_flexion, h.left.hip_flexion, 1.0, kDeg);
  add("knee_flexion_deg", h.right.knee_angle, h.left.knee_angle, 1.0, -kDeg);
  add("ankle_angle_deg", h.right.ankle_angle, h.left.ankle_angle, 1.0, kDeg);
  for (const auto& m : h.muscles) add(m.name, m.first, m.second, 1.0, 1.0);
  const size_t n_fixed = 6;
  const auto sample = [&](const Curve& c, double pct) {
    return c.scale * c.c.at(s_hs + pct / 100.0 * P);
  };
  const auto fine = [&](const Curve& c) {
    std::vector<double> y(kSamples + 1);
    for (int i = 0; i <= kSamples; ++i) y[i] = sample(c, 100.0 * i / kSamples);
    return y;
  };
  const auto pct = [](int i) { return 100.0 * i / kSamples; };

  // ---- ground-force peaks and valley --------------------------------------------------------
  const std::vector<double> fv = fine(cs[0]);
  int first = -1, second = -1;
  const int i_to = static_cast<int>(std::floor(p_to / 100.0 * kSamples));
  for (int i = 1; i < i_to; ++i) {
    if (!(fv[i] >= fv[i - 1] && fv[i] > fv[i + 1])) continue;
    // prominence: the drop on either side before the curve exceeds fv[i] (or stance ends);
    // on the left an equal value also stops it, so a flat top counts once (its first sample)
    double left = fv[i], right = fv[i];
    for (int k = i - 1; k >= 0 && fv[k] < fv[i]; --k) left = std::min(left, fv[k]);
    for (int k = i + 1; k <= i_to && fv[k] <= fv[i]; ++k) right = std::min(right, fv[k]);
    if (fv[i] - std::max(left, right) < o.peak_prominence) continue;
    int& slot = pct(i) < 0.5 * p_to ? first : second;
    if (slot < 0 || fv[i] > fv[slot]) slot = i;
  }
  int valley = -1;
  if (first >= 0 && second >= 0)
    for (int i = first; i <= second; ++i)
      if (valley < 0 || fv[i] < fv[valley]) valley = i;
  const auto val = [&](int i) { return i < 0 ? ordered_json(nullptr) : jnum(fv[i]); };
  const auto at = [&](int i) { return i < 0 ? ordered_json(nullptr) : jnum(round1(pct(i))); };

  // ---- knee flexion peaks -------------------------------------------------------------------
  const std::vector<double> knee = fine(cs[4]);
  double knee_stance = -std::numeric_limits<double>::infinity(), knee_swing = knee_stance;
  for (int i = 0; i <= kSamples; ++i) {
    if (pct(i) <= 0.5 * p_to) knee_stance = std::max(knee_stance, knee[i]);
    if (pct(i) >= p_to) knee_swing = std::max(knee_swing, knee[i]);
  }

  // ---- pelvis lateral excursion, metabolic rate ---------------------------------------------
  double lateral = NAN;
  if (!h.pelvis_lateral.empty()) {
    const StrideCurve z = stride(t, h.pelvis_lateral, h.pelvis_lateral, -1.0);
    const auto [lo, hi] = std::minmax_element(z.y.begin(), z.y.end());
    lateral = *hi - *lo;
  }
  if (h.metabolic_rate.size() != n) throw InputError("walk metrics: metabolic rate rows");
  const double energy = integrate(t, h.metabolic_rate, h.simpson);  // J over the half cycle

  ordered_json j;
  j["speed_m_per_min"] = jnum(60.0 * travel / T);
  j["stride_length_m"] = jnum(2.0 * travel);
  j["stride_time_s"] = jnum(P);
  j["cadence_steps_per_min"] = jnum(60.0 / T);
  j["stance_fraction"] = jnum(stance_fraction);
  j["heel_strike_time_s"] = jnum(t.front() + s_hs);
  j["metabolic_rate_W_per_kg"] = jnum(energy / (T * h.mass));
  j["cost_of_transport_J_per_kg_m"] = jnum(energy / (h.mass * travel));
  j["peak_vertical_grf_bw"] = {val(first), val(second)};
  j["peak_vertical_grf_percent"] = {at(first), at(second)};
  j["valley_vertical_grf_bw"] = val(valley);
  j["valley_vertical_grf_percent"] = at(valley);
  j["knee_flexion_stance_peak_deg"] = jnum(knee_stance);
  j["knee_flexion_swing_peak_deg"] = jnum(knee_swing);
  j["pelvis_lateral_excursion_m"] = jnum(lateral);
  j["body_mass_kg"] = h.mass;
  j["contact_threshold_N"] = o.contact_threshold;

  ordered_json ex = ordered_json::object();
  for (size_t c = n_fixed; c < cs.size(); ++c) {
    const std::vector<double> e = fine(cs[c]);
    const auto [lo, hi] = std::minmax_element(e.begin(), e.end() - 1);
    ordered_json m;
    m["min"] = *lo;
    m["max"] = *hi;
    m["peak_percent"] = round1(pct(static_cast<int>(hi - e.begin())));
    ordered_json iv = ordered_json::array();
    if (*hi - *lo >= o.quiet_range) {
      const std::vector<double> ring(e.begin(), e.end() - 1);
      for (const auto& [a, b] : runs(ring, *lo + o.excitation_fraction * (*hi - *lo))) {
        const auto wrap = [](double p) { return std::fmod(std::fmod(p, 100.0) + 100.0, 100.0); };
        iv.push_back({round1(wrap(100.0 * a / kSamples)), round1(wrap(100.0 * b / kSamples))});
      }
    }
    m["on_off_percent"] = iv;
    ex[cs[c].name.rfind("e/", 0) == 0 ? cs[c].name.substr(2) : cs[c].name] = m;
  }
  j["excitation_fraction"] = o.excitation_fraction;
  j["excitations"] = ex;

  // ---- gait_curves.csv ----------------------------------------------------------------------
  GaitResult r;
  r.columns.push_back("percent");
  for (const auto& c : cs) r.columns.push_back(c.name);
  r.curves.assign(r.columns.size(), std::vector<double>(o.curve_rows));
  for (int i = 0; i < o.curve_rows; ++i) {
    const double p = 100.0 * i / (o.curve_rows - 1);
    r.curves[0][i] = p;
    for (size_t c = 0; c < cs.size(); ++c) r.curves[c + 1][i] = sample(cs[c], p);
  }
  std::ostringstream csv;
  for (size_t c = 0; c < r.columns.size(); ++c) csv << (c ? "," : "") << r.columns[c];
  csv << "\n";
  for (int i = 0; i < o.curve_rows; ++i) {
    for (size_t c = 0; c < r.columns.size(); ++c)
      csv << (c ? "," : "") << formatValue(r.curves[c][i]);
    csv << "\n";
  }
  r.curves_csv = csv.str();
  r.metrics = std::move(j);
  return r;
}

}  // namespace dynopt::tasks
