#pragma once
/// \file speech_metrics.hpp
/// Post-processing of one jaw-cycle result folder (a `dynopt run` of configs/speech/*.yaml):
/// energy per cycle and per second, each heat term and the work, muscle groups' burst timing,
/// peak excitations and the incisor, condyle and hyoid paths. Written to
/// `<dir>/speech_metrics.json` (and the paths to `<dir>/speech_paths.csv`) by
/// `dynopt speech metrics DIR...`; a sweep tabulates them with metric paths
/// `speech_metrics.json:energy.per_cycle_J` (see engine/sweep/sweep.hpp).
///
/// **Inputs.** `config.resolved.yaml` (read by the task reader and the plant rebuilt from it,
/// tasks/results/run_folder.hpp), `states.csv`, `controls.csv` and `summary.json` of the
/// folder. The plant outputs `metabolic_rate`,
/// `metabolic/<term>`, `metabolic_rate/<muscle>`, `marker/<name>/x|y` are evaluated at every
/// row of the solution grid.
///
/// **Quadrature.** Integrals over the cycle use the transcription's own rule: Simpson on
/// (mesh, midpoint, mesh) triples for Hermite-Simpson (the rule its cost uses), the trapezoid
/// otherwise (trapezoidal collocation; shooting results, whose rows are the CVODES output
/// grid, get the trapezoid on that grid). `energy.objective_check` compares the integral of
/// `metabolic_rate` with the solver's objective.
///
/// **Energy baselines** (jaw_hyoid_parameters.md section 4): `energy.per_cycle_J` is net muscle
/// energy (the optimised cost, no basal rate); `energy.with_floor` adds the 1 W/kg muscle heat
/// floor of Umberger 2003 times the total muscle mass (a constant power, so its per-cycle share
/// is floor/f); the whole-body basal rate is never added (it would dwarf the jaw costs).
///
/// **Groups and bursts.** Muscles are grouped by name: closers (temporalis_*, masseter_*,
/// medial_pterygoid), openers (lateral_pterygoid_*, digastric_anterior, mylohyoid_*,
/// geniohyoid), hyoid (the other hyoid muscles). A group's drive g(t) is its F0-weighted mean
/// excitation; its burst is the part of the cycle where g exceeds half-way between its minimum
/// and its maximum. Phases are t/T in [0, 1) with t = 0 the closed instant;
/// `bursts.closer_peak_lag` (`closer_onset_lag`) is the phase by which the closers' peak (onset)
/// follows the openers' peak (onset), in [0, 1).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dynopt {
class RegistrySet;
}

namespace dynopt::speech {

/// Muscle-group membership by name (the jaw_hyoid.yaml names).
std::string muscleGroup(const std::string& muscle);

/// Computes the metrics of a result folder. \throws InputError when files are missing or the
/// folder is not a musculoskeletal run (`reg`: the registries the run used, registerAll)
nlohmann::ordered_json computeSpeechMetrics(const std::filesystem::path& dir,
                                            const RegistrySet& reg);

/// computeSpeechMetrics + atomic write of speech_metrics.json and speech_paths.csv; returns
/// the metrics.
nlohmann::ordered_json writeSpeechMetrics(const std::filesystem::path& dir,
                                          const RegistrySet& reg);

/// `dynopt speech ...` (argv after "speech"): `metrics DIR...` writes the files of each folder
/// and prints one line per folder; `cache-paths MODEL.yaml` is the earlier name of
/// `dynopt model fit-paths` (tasks/musculoskeletal/fit_paths.hpp). Returns
/// the exit code (0, or 2 for bad input).
int speechMain(const std::vector<std::string>& args, const RegistrySet& reg);

}  // namespace dynopt::speech
