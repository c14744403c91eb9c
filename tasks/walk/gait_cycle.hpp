#pragma once
/// \file gait_cycle.hpp
/// The full stride of a symmetric walk rebuilt from its half cycle, and the gait measures
/// taken on it (walk_metrics.json, gait_curves.csv; walk_metrics.hpp reads them from a run).
///
/// **Half cycle and symmetry.** A walk task solves half a gait cycle, t in [t0, tf], T = tf -
/// t0, with the right side's variables at tf equal to the left side's at t0 and vice versa
/// (the `periodic` map, engine/components/goals.hpp). The right leg's full stride of duration
/// 2T is therefore the right side on [0, T] followed by the left side on [T, 2T]:
/// \f$x_r(T + s) = x_l(s)\f$, with the mediolateral quantities (ground force z, pelvis z)
/// negated. Midline muscles (no `_r` / `_l` partner) repeat: \f$e(T + s) = e(s)\f$.
///
/// **Events.** Stance is where the right vertical ground force exceeds `contact_threshold`
/// (N, 20 N by default, as force-plate event detection uses); the stride is the periodic
/// curve of 2T, and the longest such interval is the stance: its start is heel strike (0 % of
/// the stride), its end toe-off. Curves are resampled uniformly in % of the stride (linear
/// interpolation of the rows; 2000 samples for the measures, 101 rows for gait_curves.csv).
///
/// **Measures** (SI, body weight BW = m |g|):
///  - speed = (x_pelvis(tf) - x_pelvis(t0)) / T (m/s; reported in m/min), stride length =
///    2 (x_pelvis(tf) - x_pelvis(t0)) (m), cadence = 60 / T steps/min (two steps a stride);
///  - metabolic rate = \f$\int_{t_0}^{t_f} \dot E\,dt / (T m)\f$ (W/kg, the rate with basal)
///    and cost of transport = \f$\int \dot E\,dt / (m\,(x_f - x_0))\f$ (J/(kg m)); the integral
///    uses Simpson on (mesh, midpoint, mesh) triples for Hermite-Simpson rows, else the
///    trapezoid;
///  - vertical ground-force peaks: the largest local maximum of prominence >= 0.05 BW (the
///    drop on each side before the curve rises above it again) in the first and in the second
///    half of stance (null where a half has none: a single hump gives one peak), the valley
///    the minimum between the two (BW, with their % of the stride);
///  - knee flexion (= -knee_angle: the OpenSim gait models' knee angle is negative in flexion)
///    peaks: in the first half of stance (loading response) and in swing (deg);
///  - pelvis lateral excursion: max - min of the pelvis z over the stride (m; null for a
///    planar model);
///  - excitation intervals per muscle: where e exceeds e_min + 0.25 (e_max - e_min) over the
///    stride, as [on %, off %] pairs (off < on: the interval wraps through 0 %); a muscle
///    whose excitation varies by less than 0.01 over the stride has none ("quiet").
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace dynopt::tasks {

/// One leg's series over the half cycle (rows of HalfCycle::time).
struct LegSeries {
  std::vector<double> hip_flexion, knee_angle, ankle_angle;  ///< rad, model conventions
  std::array<std::vector<double>, 3> grf;  ///< ground force on the foot (N): x, y (up), z
};

/// A muscle's excitation over the half cycle: `first` drives the stride's first half, `second`
/// its second half (the left partner of a right muscle; the muscle itself for a midline one).
struct MuscleSeries {
  std::string name;  ///< column name in gait_curves.csv, e.g. "e/soleus_r"
  std::vector<double> first, second;
};

struct HalfCycle {
  std::vector<double> time;            ///< s, strictly increasing, t0 .. tf
  std::vector<double> pelvis_forward;  ///< m (q/pelvis_tx)
  std::vector<double> pelvis_lateral;  ///< m (q/pelvis_tz); empty when the model has none
  LegSeries right, left;
  std::vector<double> metabolic_rate;  ///< W, with basal
  std::vector<MuscleSeries> muscles;
  double mass = 0.0;     ///< kg
  double gravity = 0.0;  ///< |g| (m/s^2)
  bool simpson = false;  ///< rows are Hermite-Simpson (mesh, midpoint, mesh, ...)
};

struct GaitOptions {
  double contact_threshold = 20.0;  ///< N
  double peak_prominence = 0.05;    ///< BW
  double excitation_fraction = 0.25;
  double quiet_range = 0.01;
  int curve_rows = 101;
};

/// The measures (walk_metrics.json fields, see the file comment) and the rebuilt stride as
/// gait_curves.csv text. \throws InputError when the series are inconsistent or no stance
/// is found
struct GaitResult {
  nlohmann::ordered_json metrics;
  std::string curves_csv;
  /// The curves in % of the stride (gait_curves.csv columns, in order), for plots.
  std::vector<std::string> columns;
  std::vector<std::vector<double>> curves;  ///< [column][row]
};
GaitResult analyseGait(const HalfCycle& h, const GaitOptions& options = {});

}  // namespace dynopt::tasks
