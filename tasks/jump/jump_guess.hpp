#pragma once
/// \file jump_guess.hpp
/// `dynopt jump guess TASK.yaml -o GUESS.sto`: a first guess for a jump task, made by forward
/// simulation (no optimisation, no measured data).
///
/// The rollout starts from the task's own start state (`problem.initial`: every fixed value;
/// states the task leaves free keep the resting state of the model's default pose) and applies
/// a plausible "push with the extensors" excitation pattern that knows nothing of the paper's
/// result:
///   - a muscle is an extensor when its net moment arm about the extension directions of the
///     hips, knees, ankles and lumbar joint at the start pose is positive,
///     \f$ s = \sum_j \sigma_j r_j > 0 \f$ with \f$ r_j = -\partial L^{MT} / \partial q_j \f$ (m,
///     by central differences of the path lengths) and \f$ \sigma_j \f$ = -1 for hip_flexion*,
///     +1 for knee_angle*, -1 for ankle_angle*, +1 for lumbar_extension (the OpenSim sign
///     conventions of Gait2354 / gait10dof18musc);
///   - extensors ramp linearly from the start activation to 1 over `ramp_s`, the others stay at
///     the plant's minimum excitation;
///   - reserve controls tau/* keep the task's constant guess (`problem.guess.values`), else 0.
/// The explicit plant (forward dynamics) is integrated with CVODES (tasks::simulate, the
/// integrator of `dynopt simulate`) even when the task uses the implicit multibody formulation; rows carry qdd/<coordinate> = the forward-dynamics
/// accelerations so that an implicit task reads a consistent guess. The rollout stops at
/// lift-off: the first output time at which every contact sphere is above the ground
/// (every contact_clearance/* > 0). The .sto holds time, states, controls and qdd/ columns.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "engine/config/task_config.hpp"
#include "engine/io/table_io.hpp"

namespace dynopt::tasks {

struct JumpGuessOptions {
  double ramp_s = 0.1;        ///< s, extensor excitation ramp from its start value to 1
  double max_duration = 1.5;  ///< s, the rollout fails if no lift-off happens before this
  double output_step = 0.005; ///< s, spacing of the rows
};

struct JumpGuess {
  Table table;                          ///< time + states + controls + qdd/ columns
  bool lifted_off = false;              ///< false: no lift-off within max_duration
  double liftoff_time = 0.0;            ///< s (the last row)
  std::vector<std::string> extensors;   ///< muscles excited to 1
  double com_height_start = 0.0;        ///< m
  double com_velocity_liftoff = 0.0;    ///< m/s, vertical COM velocity at the last row
};

/// Rolls out the jump task's plant. \throws InputError (ConfigError at the task's keys) for a
/// task whose plant is not musculoskeletal, has no contact_clearance outputs or leaves a start
/// coordinate free; a rollout without lift-off returns lifted_off = false.
JumpGuess makeJumpGuess(const LoadedTask& task, const JumpGuessOptions& options,
                        const std::function<void(const std::string&)>& log);

/// Writes the guess as an OpenSim .sto (atomically; header lines name the task and the
/// rollout settings). \throws InputError when `file` exists and `force` is false
void writeJumpGuess(const JumpGuess& guess, const std::filesystem::path& file,
                    const std::string& task_name, bool force);

}  // namespace dynopt::tasks
