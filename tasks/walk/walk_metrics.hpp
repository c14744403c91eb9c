#pragma once
/// \file walk_metrics.hpp
/// Post-processing of one walk result folder (a `dynopt run` of a symmetric half gait cycle,
/// configs/walk/*.yaml): `walk_metrics.json` (speed, stride, cadence, stance, metabolic rate and
/// cost of transport, ground-force peaks and valley, knee flexion peaks, pelvis lateral
/// excursion, excitation on/off intervals per muscle; definitions in gait_cycle.hpp),
/// `gait_curves.csv` (the right leg's full stride rebuilt by the symmetry on 101 rows, 0-100 %
/// from heel strike: percent, grf_vertical_bw, grf_fore_aft_bw, grf_lateral_bw,
/// hip_flexion_deg, knee_flexion_deg (flexion positive), ankle_angle_deg (dorsiflexion
/// positive), e/<muscle>) and the plots `walk_grf.svg`, `walk_angles.svg`,
/// `walk_excitations.svg` (per % stride). Written by `dynopt walk metrics DIR...`
/// (app/cmd_walk.cpp) and by the `walk_metrics` post step after every walk run.
///
/// **Inputs.** The folder read back through tasks/results/run_folder.hpp (its config, the
/// plant rebuilt from it, states.csv, controls.csv); the plant outputs grf/right|left/x|y|z and
/// metabolic_rate_with_basal at every row; the coordinates q/pelvis_tx, (q/pelvis_tz),
/// q/hip_flexion_r|l, q/knee_angle_r|l, q/ankle_angle_r|l; the excitations e/<muscle>, paired
/// right/left by their `_r` / `_l` suffix (others are midline muscles). The body mass is the
/// model's total mass, |g| its gravity.
///
/// `min_foot_gap_m`: {calcn, toes}, the smallest over the rows of the plant outputs
/// contact_gap/calcn_r/calcn_l and contact_gap/toes_r/toes_l (m; negative: the feet's contact
/// spheres overlap mediolaterally, the feet cross), for the bodies the model has.
///
/// **Re-simulation** (`resimulate`, tasks/musculoskeletal/resimulate.hpp): the solution's
/// controls integrated by CVODES from its state at t0 over the half cycle, through the explicit
/// forward dynamics of the same model and plant options for an implicit-multibody plant.
/// `resimulation` reports `pelvis_max_difference_m`, the largest distance between the simulated
/// and the solved pelvis origin (q/pelvis_tx, q/pelvis_ty, q/pelvis_tz where present) at the
/// solution's rows, and when it occurred; `within_2cm` (issue 12 asks for at most 2 cm);
/// `max_coordinate_difference` (rad or m) and the coordinate where it occurred; `completed`
/// (false: CVODES stopped early, the differences are over the simulated part).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/config/task_config.hpp"
#include "tasks/walk/gait_cycle.hpp"

namespace dynopt::tasks {

/// A walk: a musculoskeletal plant with a `periodic` endpoint constraint whose map pairs
/// distinct variables (a symmetric half cycle such as {from: '*_r', to: '*_l'}).
bool isWalkTask(const TaskConfig& task);

struct WalkMetricsFiles {
  nlohmann::ordered_json metrics;
  std::string curves_csv;
  std::vector<std::pair<std::string, std::string>> plots;  ///< (file name, SVG text)
};

/// The metrics of a result folder. \throws InputError when files are missing, the plant is not
/// musculoskeletal or lacks a coordinate or output named above, or no stance is found
WalkMetricsFiles computeWalkMetrics(const std::filesystem::path& dir, const RegistrySet& reg,
                                    const GaitOptions& options = {}, bool resimulate = true);

/// computeWalkMetrics + atomic writes of its files into `dir`; returns the metrics.
nlohmann::ordered_json writeWalkMetrics(const std::filesystem::path& dir, const RegistrySet& reg,
                                        bool resimulate = true);

/// One line for the log: speed, stride, cadence, stance, metabolic rate, cost of transport and
/// the re-simulated pelvis difference.
std::string walkSummaryLine(const nlohmann::ordered_json& metrics);

}  // namespace dynopt::tasks
