#pragma once
/// \file jump_metrics.hpp
/// Post-processing of one jump result folder (a `dynopt run` whose cost uses com/apex_height,
/// e.g. configs/jump/squat_jump.yaml): jump height, take-off, ground forces, muscle onsets and
/// the order of the extensor groups, as in Pandy & Anderson (2000) and Anderson & Pandy (1999,
/// CMBBE 2:201). Written by `dynopt jump metrics DIR` (app/cmd_jump.cpp) and by the post step
/// `jump_metrics` after such runs (register_jump.hpp) into
/// `DIR/jump_metrics.json`, `DIR/grf.csv`, `DIR/jump_grf.svg`, `DIR/jump_angles.svg` and
/// `DIR/jump_excitations.svg`, each atomically (engine/io/atomic_file.hpp).
///
/// **Inputs.** The folder is read with the run-folder reader (tasks/results/run_folder.hpp):
/// the plant is rebuilt from `config.resolved.yaml` and the plant outputs `com/y`,
/// `com_velocity/y`, `com/apex_height`, `grf/<group>/x|y|z` (group = each foot and `total`)
/// are evaluated at every row of `states.csv` / `controls.csv` (the transcription's grid,
/// Hermite-Simpson midpoints included). Gravity must point along -y (g = |gravity|, m/s^2).
/// Quantities between rows are linear interpolations of the row values.
///
/// A `dynopt simulate` folder (tasks/musculoskeletal/simulate.hpp) is read too, so that a
/// forward simulation of an excitation pattern (e.g. a jump guess) can be measured: the model
/// file named in its settings is loaded with the default plant options, as the simulation
/// loaded it; its own grf.csv (the same columns) is kept, and it gets no re-simulation.
///
/// **Definitions** (SI units; F_y, F_x = total vertical and fore-aft ground force, N;
/// y, v = COM height and vertical velocity, m and m/s; m = body mass, kg):
///  - `liftoff_time_s` t_lo: the first time F_y falls to 5 N (the crossing interpolated
///    between rows; t0 if F_y(t0) <= 5 N) for a flight: F_y stays at or below 5 N for at least
///    `kMinFlight` = 20 ms or to the end of the run (an optimised jump ends at lift-off, so it
///    is then the first such time; the duration test skips the bounces and slipping feet of
///    forward simulations from poses out of balance); tf when there is no flight
///    (`lifted_off` false).
///  - `takeoff_velocity_m_s` v_lo = v(t_lo); `ballistic_rise_m` = max(v_lo, 0)^2 / (2 g).
///  - `apex_com_height_m` = y(t_lo) + max(v_lo, 0)^2 / (2 g): the height the COM reaches in
///    free flight after lift-off (for a run that ends at lift-off, tf = t_lo, this is the cost
///    output com/apex_height at tf up to its smoothing, also reported as
///    `apex_height_output_at_tf_m`).
///  - `standing_com_height_m`: the COM height of upright standing on flat feet, the paper's
///    reference: every coordinate 0 (upright, feet flat, knees straight) except the root's
///    vertical translation (e.g. pelvis_ty, found by verticalCoordinate), set so that the
///    lowest contact sphere just touches its ground plane (zero penetration, unloaded).
///  - `jump_height_m` = apex - standing COM height; `jump_height_from_squat_m` = apex - y(t0).
///  - `peak_vertical_grf_N` = max F_y and `peak_fore_aft_grf_N` = max |F_x| over the rows with
///    t <= t_lo (push-off; a landing after the flight is not counted);
///    `peak_vertical_grf_bw` = peak / (m g).
///  - `peak_com_acceleration_m_s2` = max over the same rows of F_y / m - g (Newton's law for the
///    COM: exact when the contacts are the only external force besides gravity; reserve
///    actuators on the root would add to it, see `max_reserve_control`, the largest |tau/*|
///    (-)); the central-difference derivative of v on the grid is reported beside it
///    (`peak_com_acceleration_fd_m_s2`), and so are both sides of the impulse-momentum balance
///    over [t0, t_lo]: `net_vertical_impulse_N_s` (trapezoid of F_y - m g on the rows) and
///    `momentum_change_N_s` = m (v_lo - v(t0)).
///  - `onset_time_s`: per muscle, the first time its excitation e/<muscle> exceeds
///    `onset_threshold` = 0.5 (half of full excitation; the crossing interpolated; t0 when it
///    starts above; null when never). The excitations of maximal jumps are close to on/off,
///    so the half-way crossing marks the onset of a burst.
///  - `extensor_groups`: back (ercspn*), hip (glut_max*, hamstrings*, bifemlh*, semimem*,
///    semiten*), knee (vas*, rect_fem*), ankle (soleus*, med_gas*, lat_gas*, gastroc*): the
///    model's muscles matching the globs, each group's earliest onset;
///    `extensor_group_order` lists the groups with an onset by onset time, and
///    `proximal_to_distal` is true when the hip and knee onsets both precede the ankle onset
///    (null when one of the three has none).
///  - `paper`: the paper's model values (0.369 m, 2.3 m/s, ~2000 N, 270 N, 19 m/s^2).
///
/// **Plots.** jump_grf.svg: total and per-foot vertical force and the total fore-aft force (N);
/// jump_angles.svg: pelvis_tilt, lumbar_extension and the right hip, knee and ankle angles
/// (deg) when the model has them, else every rotational coordinate but the left twins of
/// right ones; jump_excitations.svg: the extensor-group muscles' excitations (right side and
/// unsided; every muscle when none is an extensor).
///
/// **Re-simulation** (`JumpMetricsOptions::resimulate`): the solution's controls (linear
/// through the rows) are integrated by CVODES (tasks::simulate, the integrator of
/// `dynopt simulate`) from the solution's state at t0 over [t0, tf] — for a plant with
/// `implicit_multibody` (accelerations qdd/* as controls) through the explicit forward
/// dynamics of the same model, the qdd/* controls unused; `resimulation` reports the same
/// lift-off and apex of the simulated motion, `apex_difference_m` (the simulated apex minus the
/// solution's; the issue asks for at most 1 cm, `within_1cm`) and the largest coordinate
/// difference at the solution's rows.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/io/trajectory.hpp"

namespace dynopt {
class RegistrySet;
struct TaskConfig;
}  // namespace dynopt

namespace dynopt::tasks {

/// Total vertical ground force at or below which the feet have left the ground (N); a task
/// whose lift-off constraint is F_y(tf) <= 5 N thus ends in flight.
constexpr double kLiftoffForce = 5.0;
/// Shortest time below kLiftoffForce that counts as a flight (s), unless the run ends first.
constexpr double kMinFlight = 0.02;
/// Excitation above which a muscle counts as switched on (-).
constexpr double kOnsetThreshold = 0.5;

/// Lift-off from row series (time t, s; total vertical force fy, N; COM height y, m, and
/// vertical velocity v, m/s), with the definitions of the file comment.
struct Liftoff {
  bool lifted_off = false;
  double time = 0.0;      ///< t_lo (s)
  double height = 0.0;    ///< y(t_lo) (m)
  double velocity = 0.0;  ///< v(t_lo) (m/s)
  double apex = 0.0;      ///< y(t_lo) + max(v_lo, 0)^2 / (2 g) (m)
  int last_row = 0;       ///< last row with t <= t_lo
};
Liftoff findLiftoff(const std::vector<double>& t, const std::vector<double>& fy,
                    const std::vector<double>& y, const std::vector<double>& v, double g);

/// First time a series exceeds `threshold` (linear crossing between rows; t[0] when it starts
/// above it); nullopt when it never does.
std::optional<double> firstCrossing(const std::vector<double>& t, const std::vector<double>& f,
                                    double threshold);

/// The extensor group of a muscle name ("back", "hip", "knee", "ankle"), "" for the others.
std::string extensorGroup(const std::string& muscle);

/// True when a task is a jump: a musculoskeletal plant and a cost term that names the output
/// com/apex_height (the applies test of the post step).
bool isJumpTask(const TaskConfig& task);

struct JumpMetricsOptions {
  bool resimulate = true;  ///< add the CVODES re-simulation block
};

/// The files of one folder's metrics, not yet written.
struct JumpMetricsFiles {
  nlohmann::ordered_json metrics;  ///< jump_metrics.json
  std::string grf_csv;             ///< grf.csv: time, grf/<group>/x|y|z (N)
  std::string grf_svg, angles_svg, excitations_svg;
  bool simulation = false;  ///< a dynopt simulate folder (its own grf.csv is kept)
};

/// Computes the metrics of a result folder. \throws InputError when files are missing, the
/// folder is not a musculoskeletal run or the model has no ground contacts
JumpMetricsFiles computeJumpMetrics(const std::filesystem::path& dir, const RegistrySet& reg,
                                    const JumpMetricsOptions& options = {});

/// Writes the files into `dir`, each atomically (jump_metrics.json last).
void writeJumpMetricsFiles(const std::filesystem::path& dir, const JumpMetricsFiles& files);

/// computeJumpMetrics + writeJumpMetricsFiles; returns the metrics.
nlohmann::ordered_json writeJumpMetrics(const std::filesystem::path& dir,
                                        const RegistrySet& reg,
                                        const JumpMetricsOptions& options = {});

/// One line of the headline figures (height, take-off, peak forces, re-simulation).
std::string jumpSummaryLine(const nlohmann::ordered_json& metrics);

}  // namespace dynopt::tasks
