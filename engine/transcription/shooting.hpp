#pragma once
/// \file shooting.hpp
/// Single and multiple shooting of a `Problem` with piecewise-linear control nodes and CVODES
/// forward sensitivities — the seed paper's own method (Pandy & Anderson: excitations as
/// linearly interpolated control nodes, forward integration of the dynamics).
///
/// **Controls.** Each control is the piecewise-linear interpolant of M nodes equally spaced in
/// normalised time \f$\tau_m = m/(M-1)\f$, shared by all shooting intervals (first-order hold).
/// Node bounds are the control's bounds, intersected with its initial / final bounds on the
/// first / last node. Tied controls (`Problem::control_ties`) have no nodes of their own: the
/// `ControlLayout` (control_layout.hpp, shared with collocation) maps them to their free control
/// and sign, and CVODES integrates with the free node values as sensitivity parameters
/// (`PiecewiseLinearControl::sources`).
///
/// **Shooting.** [0, 1] is split into K equal intervals \f$[\tau_k, \tau_{k+1}]\f$. Each is
/// integrated from its start state by `CvodesIntegrator` (BDF, tolerances rtol/atol) with
/// \f$dx/d\tau = T f(t_0 + \tau T, x, u(\tau), p)\f$, \f$T = t_f - t_0\f$, giving
/// \f$\Phi_k\f$ and \f$\partial\Phi_k / \partial(x_k, U, p, t_f)\f$. K = 1 is single shooting.
///
/// **NLP variables** (scaled from bounds exactly as in direct collocation, `scaling.hpp`):
/// [t_f if free] [x_0 .. x_{K-1}] [control nodes U_0 .. U_{M-1} of the free controls] [p]. x_0
/// carries the problem's initial bounds; x_k (k > 0) the whole-motion state bounds.
///
/// **Start point.** As in collocation (explicit guesses, else bound midpoints), except that the
/// interior shooting-node states x_1 .. x_{K-1} start from a forward simulation of the start
/// controls from x_0 (clamped to the bounds; where the simulation fails the midpoints stay), so
/// multiple shooting starts continuous. On the Goddard rocket with K = 4 this took Ipopt from
/// 116 to 44 iterations (bench_shooting). `setGuess` re-seeds, by simulation of the guessed
/// controls, the states the guess does not name.
///
/// **Infeasible guesses.** If the guessed controls drive the model out of its domain, the start
/// point itself fails to evaluate: single shooting cannot start (Ipopt stops at iteration 0),
/// multiple shooting usually still can (see the Goddard tests).
///
/// **Constraints**, in this order:
///  1. continuity defects \f$(x_{k+1} - \Phi_k)/s\f$, k = 0..K-2, s = the state's scale;
///  2. final-state bounds on \f$\Phi_{K-1}/s\f$ (the state's bounds intersected with its final
///     bounds; only for states where that interval has a finite end);
///  3. path constraints at `path_points_per_interval` equally spaced points of every interval
///     (its start included) and at the final time;
///  4. point constraints at their normalised time (any tau in [0, 1]: the state there is the
///     shooting-node variable, or CVODES's interpolated output with its sensitivities);
///  5. endpoint constraints on e = [t0, tf, x0, xf, u0, uf, p], with xf = \f$\Phi_{K-1}(1)\f$.
/// Whole-motion state bounds are enforced only where states are NLP variables and at the final
/// time; between shooting nodes add a path constraint if a bound matters there.
///
/// **Objective** \f$\sum_k w_k N_k / D_k\f$ as in collocation: integral terms by CVODES
/// quadratures \f$q' = T L(w)\f$ summed over the intervals (with sensitivities), endpoint
/// terms and displacements through e, D = t_f - t_0 for Normalisation::Duration; the gradient
/// includes the quotient rule.
///
/// **Derivatives.** Exact first derivatives from the forward sensitivities (up to the
/// integration tolerance); the Jacobian structure is fixed at construction (a dense block per
/// interval over its start state, the nodes touching it, p and t_f). There is **no exact
/// Hessian** (`hasHessian()` is false): it would need second-order sensitivities, which are out
/// of scope — solve with a limited-memory Hessian (`HessianMode::LimitedMemory`).
///
/// **Evaluation.** All intervals are integrated, with sensitivities, once per distinct z; the
/// objective, gradient, constraints and Jacobian are then served from that cache (Ipopt asks for
/// f, g, grad f and the Jacobian at the same z). If CVODES fails (too much work, repeated error
/// test failures, a non-finite right-hand side), the evaluation does not throw: the objective
/// and constraints are NaN, so `IpoptSolver` reports the evaluation as failed and Ipopt cuts the
/// step. `lastFailure()` tells why.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/integration/cvodes_integrator.hpp"
#include "engine/io/trajectory.hpp"
#include "engine/ocp/problem.hpp"
#include "engine/transcription/transcription.hpp"

namespace dynopt {

/// The options of a shooting transcription, and the keys of `transcription: { type:
/// single_shooting | multiple_shooting, ... }` in a task file (`visit`,
/// engine/config/config_io.hpp). `intervals` is not visited here: single shooting has one,
/// and multiple shooting's registered config adds the key (engine/components/transcriptions.hpp).
struct ShootingOptions {
  int intervals = 1;       ///< shooting intervals K; 1 = single shooting
  int control_nodes = 16;  ///< piecewise-linear nodes per control (>= 2)
  double rtol = 1e-8;      ///< CVODES relative tolerance
  double atol = 1e-10;     ///< CVODES absolute tolerance (state units)
  /// include the sensitivities in CVODES's local error test (CVodeSetSensErrCon); false lets
  /// the states alone choose the steps (sensitivities then follow that step sequence)
  bool sensitivity_error_control = true;
  bool staggered_corrector = true;  ///< CV_STAGGERED, else CV_SIMULTANEOUS
  /// re-initialise CVODES at every control node (CvodesOptions::restart_at_nodes)
  bool restart_at_nodes = true;
  /// path constraints checked at this many equally spaced points per shooting interval plus
  /// the final time
  int path_points_per_interval = 1;
  /// threads integrating the shooting intervals in parallel (each with its own CVODES memory
  /// and plant workspaces; results are identical for any count; capped at `intervals`)
  int threads = 1;

  template <class V>
  void visit(V& v) {
    v("control_nodes", control_nodes, "-", "piecewise-linear nodes per control",
      {.min = 2, .max = 1e5});
    v("rtol", rtol, "-", "CVODES relative tolerance", {.min = 0.0, .min_exclusive = true});
    v("atol", atol, "state units", "CVODES absolute tolerance",
      {.min = 0.0, .min_exclusive = true});
    v("path_points_per_interval", path_points_per_interval, "-",
      "points per shooting interval where path constraints are imposed", {.min = 1, .max = 1e4});
    v("sensitivity_error_control", sensitivity_error_control, "-",
      "sensitivities take part in CVODES's local error test (false: the states alone choose "
      "the steps; often several times faster, derivatives slightly less accurate)");
    v("staggered_corrector", staggered_corrector, "-",
      "CVODES staggered sensitivity corrector (false: simultaneous)");
    v("restart_at_nodes", restart_at_nodes, "-",
      "re-initialise CVODES at every control node, where the controls have a kink (false: "
      "only stop there and keep the BDF history)");
    v("threads", threads, "-",
      "threads that integrate the shooting intervals in parallel (results do not depend on "
      "it; in a sweep with jobs > 1 keep 1: the processes already share the cores)",
      {.min = 1, .max = 256});
  }
  bool operator==(const ShootingOptions&) const = default;
};

/// Counters of a shooting transcription (for benchmarks and reports).
struct ShootingStats {
  long evaluations = 0;       ///< distinct points z evaluated (each integrates all intervals)
  long failed_evaluations = 0;
  IntegratorStats integrator;  ///< CVODES calls, steps, right-hand sides, seconds
};

class ShootingTranscription final : public Transcription {
 public:
  ShootingTranscription(const Problem& problem, const ShootingOptions& options);
  ~ShootingTranscription() override;

  Nlp& nlp() override;
  /// States, controls and parameters on a fine grid: the shooting nodes plus 10 points per
  /// control-node interval. States are re-integrated with exactly the NLP's settings
  /// (quadratures and sensitivities included, at the cost of one NLP evaluation) so the step
  /// sequence is the same: the states at the shooting nodes and at the final time are
  /// bit-identical to those the optimiser saw; the other grid points come from CVODES's dense
  /// output. States of an interval whose integration fails are NaN.
  Trajectory unpack(const double* z) const override;
  /// Maps a trajectory onto the control nodes and the shooting-node states (linear
  /// interpolation in normalised time, clamped to bounds); missing controls and parameters keep
  /// their defaults, and shooting-node states the guess does not name are simulated from the
  /// resulting start controls (see "Start point").
  void setGuess(const Trajectory& guess) override;
  std::string layoutSummary() const override;
  /// Largest violation of constraint rows and variable bounds at z (scaled units); +inf when
  /// the integration fails.
  double maxViolation(const double* z) override;
  std::vector<std::pair<std::string, double>> costTerms(const double* z) override;
  double finalTime(const double* z) const override;

  const Problem& problem() const;
  const ShootingOptions& options() const;
  /// Normalised times of the shooting nodes (K + 1 values from 0 to 1).
  const std::vector<double>& shootingTau() const;
  /// Normalised times of the control nodes (M values from 0 to 1).
  const std::vector<double>& nodeTau() const;
  ShootingStats stats() const;
  /// stats() as named counters (summary.json "counters")
  std::vector<std::pair<std::string, double>> counters() const override;
  /// Message of the last failed integration inside an NLP evaluation ("" if none failed).
  const std::string& lastFailure() const;
  std::string lastEvaluationFailure() const override { return lastFailure(); }

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynopt
