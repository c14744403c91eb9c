#pragma once
/// \file simulate.hpp
/// Forward simulation of a `bodies::MusculoskeletalPlant` with CVODES, and the
/// `dynopt simulate` command.
///
/// The excitations e(t) (one per muscle, -) are either constant or read from a CSV / .sto file
/// and interpolated linearly (first-order hold through the file's rows, clamped at its ends);
/// the state x = [q, v, a, ft] then follows \f$\dot x = f(t, x, e(t))\f$, integrated by
/// CvodesIntegrator (BDF, dense Newton with the plant's analytic dynamics Jacobian, restarted
/// at every control node). By default the motion starts from the model's default pose at rest,
/// with activations equal to the initial excitations and every tendon force at its isometric
/// equilibrium (restingState); `--initial FILE` overrides any state named in the file's first
/// row, and `--on-ground` then moves that pose (the file's, or the default) along its vertical
/// coordinate until the contacts carry the body weight, reporting the shift. Results go to an
/// atomic result folder (engine/io/result_writer.hpp): states.csv,
/// controls.csv, solution.sto, grf.csv (every grf/<group>/x|y|z output, N), muscle_forces.csv
/// (every muscle_force/<muscle> output, N), summary.json and the simulation settings.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "engine/integration/cvodes_integrator.hpp"
#include "engine/io/table_io.hpp"
#include "engine/io/trajectory.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"

namespace dynopt::tasks {

/// Settings of one forward simulation.
struct SimulationSettings {
  double duration = 0.0;      ///< s, > 0
  double output_step = 0.005; ///< s, spacing of the output rows (the end time is always output)
  CvodesOptions cvodes = defaultSimulationCvodesOptions();
  /// Progress lines (null = none).
  std::function<void(const std::string&)> progress;

  static CvodesOptions defaultSimulationCvodesOptions() {
    CvodesOptions o;
    o.rtol = 1e-6;
    o.atol = 1e-8;
    return o;
  }
};

struct SimulationResult {
  Trajectory trajectory;  ///< states and excitations at the output times
  Table grf;              ///< time + grf/<group>/<axis> (N)
  Table muscle_forces;    ///< time + muscle_force/<muscle> (N)
  bool completed = false; ///< false: CVODES failed at `failed_at`; rows up to there are kept
  double failed_at = 0.0; ///< s
  std::string failure;    ///< CVODES's message
  bool interrupted = false;  ///< stopped early by stopRequested() (Ctrl-C)
  long steps = 0;
  long rhs_evals = 0;
  double seconds = 0.0;   ///< wall time of the integration
};

/// Excitation nodes over [0, duration] as a control on normalised time (tau = t / duration):
/// every muscle constant at `value` (in [0, 1]).
PiecewiseLinearControl constantExcitation(int num_muscles, double value);
/// Excitation nodes from a table (time column + one column per muscle named e/<muscle>,
/// <muscle> or /forceset/<muscle>), sampled at its rows inside (0, duration) and at both ends.
/// \throws InputError for missing muscles or values outside [0, 1] (file and column named)
PiecewiseLinearControl excitationFromTable(const Table& table, const std::string& file,
                                           const std::vector<std::string>& muscle_names,
                                           double duration,
                                           std::vector<std::string>* ignored_columns = nullptr);

/// Initial state from the first row of a table whose columns are named like the plant states
/// (q/..., v/..., a/..., ft/...); states not in the file keep `x`, and tendon forces not in
/// the file are set to the isometric equilibrium at the resulting pose and activations.
/// \throws InputError when no column names a state
Eigen::VectorXd initialStateFromTable(const MusculoskeletalSetup& setup, const Table& table,
                                      const std::string& file, Eigen::VectorXd x,
                                      std::vector<std::string>* ignored_columns = nullptr);

/// Integrates from x0 with the excitations u (normalised-time nodes over [0, duration]).
/// CVODES failures end the run early (completed = false) rather than throwing; so does
/// `stopRequested()` (checked between the progress chunks, interrupted = true).
SimulationResult simulate(const MusculoskeletalSetup& setup, const Eigen::VectorXd& x0,
                          const PiecewiseLinearControl& excitation,
                          const SimulationSettings& settings);

/// `dynopt simulate MODEL.yaml (--controls FILE | --constant VALUE) --duration T [-o DIR]
/// [--initial FILE] [--on-ground] [--step DT] [--rtol R] [--atol A] [--force]`; args exclude
/// "simulate".
/// \return 0 done, 3 the integration failed (partial results written); throws InputError for
///   bad input (nothing written)
int simulateMain(const std::vector<std::string>& args);

/// Usage text of `dynopt simulate`.
const char* simulateUsage();

}  // namespace dynopt::tasks
