#pragma once
/// \file run_folder.hpp
/// Reading a `dynopt run` result folder back: the one reader post-processing uses (speech
/// metrics, the HTML report, later the jump and walk metrics).
///
/// A run folder (engine/io/result_writer.hpp) holds `config.resolved.yaml`, `summary.json`,
/// `states.csv`, `controls.csv` (and `solution.sto`, `iterations.csv`, task metrics files).
/// `readRunFolder` reads `config.resolved.yaml` with the same strict task reader `dynopt run`
/// uses (`loadTask`: unknown keys, wrong types and bad values fail with
/// "FILE:LINE:COL: key.path: what"), rebuilds the plant through the registry exactly as the run
/// built it (its model files are absolute paths in the resolved config), and reads the
/// trajectory with the plant's state and control names, so a folder that does not match its
/// config is an error, not a silent mix-up. Any plant type works; `readMusculoskeletalRun` adds
/// the model description a musculoskeletal plant was built from (path points, contacts,
/// markers) for kinematics.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/config/task_config.hpp"
#include "engine/io/trajectory.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"

namespace dynopt::tasks {

/// One result folder, read back.
struct RunFolder {
  std::filesystem::path dir;
  LoadedTask task;          ///< config.resolved.yaml, read strictly (with marks)
  nlohmann::ordered_json summary;  ///< summary.json
  PlantPtr plant;           ///< rebuilt from task.config.plant (null if not requested)
  /// states.csv + controls.csv with the plant's names (SI units; rows as written, i.e. the
  /// transcription's grid including Hermite-Simpson midpoints); parameters from summary.json.
  Trajectory trajectory;

  /// True if the folder has the file (a plain name such as "speech_metrics.json").
  bool has(const std::string& file) const;
  /// A JSON file of the folder, or nullopt when absent. \throws InputError when malformed
  std::optional<nlohmann::ordered_json> json(const std::string& file) const;
};

struct RunFolderOptions {
  /// Rebuild the plant (and read the trajectory with its names). Without it only the config
  /// and summary are read.
  bool build_plant = true;
};

/// Reads a result folder. \throws InputError (ConfigError with FILE:LINE:COL for a bad
/// config.resolved.yaml) when files are missing or do not match the plant
RunFolder readRunFolder(const std::filesystem::path& dir, const RegistrySet& reg,
                        const RunFolderOptions& options = {});

/// Reads states.csv and controls.csv of `run.dir` with the names of `run.plant` (every state
/// and control must have a column) and the parameters from `run.summary`.
/// \throws InputError
void readTrajectory(RunFolder& run);

/// A musculoskeletal run: the folder plus the model setup the plant was built from (the same
/// builder the registry's `musculoskeletal` type uses, so `run.plant == setup.plant`).
struct MusculoskeletalRun {
  RunFolder run;
  MusculoskeletalSetup setup;
  const bodies::MusculoskeletalPlant& plant() const { return *setup.plant; }
};

/// \throws InputError when the folder's plant is not `musculoskeletal` (at plant.type)
MusculoskeletalRun readMusculoskeletalRun(const std::filesystem::path& dir,
                                          const RegistrySet& reg);

/// Plant outputs (Plant::outputNames) at every row of a trajectory: result[name][row].
/// \throws InputError for unknown output names
std::vector<std::vector<double>> evaluateOutputs(const Plant& plant, const Trajectory& tr,
                                                 const std::vector<std::string>& names);

}  // namespace dynopt::tasks
