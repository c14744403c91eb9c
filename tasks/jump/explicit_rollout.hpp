#pragma once
/// \file explicit_rollout.hpp
/// Forward simulation of a task's musculoskeletal plant with its reserves (CVODES), shared by
/// the jump guess (jump_guess.hpp) and the re-simulation of a solved jump
/// (jump_resimulation.hpp).
///
/// `explicitTaskSetup` builds the plant of a task's `plant:` section with forward dynamics
/// (implicit_multibody off: states q, v, a, ft; controls e/ and tau/ as in the task), so that a
/// task solved with the implicit formulation can be integrated too. `rollout` integrates
/// \f$\dot x = f(t, x, u(t))\f$ from x0 with piecewise-linear controls u on [0, T], writing a
/// row every `step` seconds (and at T), and stops early when `stop(t, w)` says so at a row
/// (w = [t, x, u], the plant's point layout).
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "engine/config/task_config.hpp"
#include "engine/integration/cvodes_integrator.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"

namespace dynopt::tasks {

/// The task's plant with forward dynamics; model files resolve against `base_dir`.
/// \throws ConfigError at plant.type when the plant is not musculoskeletal
MusculoskeletalSetup explicitTaskSetup(const LoadedTask& task,
                                       const std::filesystem::path& base_dir);

struct Rollout {
  std::vector<double> time;            ///< s
  std::vector<Eigen::VectorXd> x;      ///< states at `time`
  std::vector<Eigen::VectorXd> u;      ///< controls at `time`
  std::vector<Eigen::VectorXd> xdot;   ///< f(t, x, u) at `time`
  bool stopped = false;                ///< `stop` ended it before T
  bool failed = false;                 ///< CVODES failed (rows up to there are kept)
  std::string failure;
};

using RolloutStop = std::function<bool(double t, const std::vector<double>& w)>;

/// \param u controls on normalised time tau = t / T (one column per plant control)
Rollout rollout(const bodies::MusculoskeletalPlant& plant, const Eigen::VectorXd& x0,
                const PiecewiseLinearControl& u, double T, double step,
                const RolloutStop& stop = {});

/// Linear interpolation of piecewise-linear controls at normalised time tau (clamped).
Eigen::VectorXd controlAt(const PiecewiseLinearControl& u, double tau);

}  // namespace dynopt::tasks
