#pragma once
/// \file cvodes_integrator.hpp
/// `CvodesIntegrator`: forward integration of a plant over one shooting interval with CVODES
/// (SUNDIALS 6.4, BDF, dense direct linear solver, analytic Jacobian) and forward
/// sensitivities with a user-supplied sensitivity right-hand side.
///
/// **Normalised time.** With \f$T = t_f - t_0\f$ (s) and \f$t = t_0 + \tau T\f$ the integrator
/// solves, for \f$\tau \in [\tau_a, \tau_b] \subseteq [0, 1]\f$,
/// \f[ \frac{dx}{d\tau} = F(\tau, x; \theta) = T\, f\big(t_0 + \tau T,\ x,\ u(\tau),\ p\big),
///     \qquad x(\tau_a) = x_a, \f]
/// where f is the plant dynamics (a `PointFunction` of w = [t, x, u, p]) and u is the
/// piecewise-linear interpolant of control nodes \f$(\tau_m, U_m)\f$ (first-order hold).
///
/// **Quadratures.** Each output of each integrand function \f$L_c(w)\f$ adds a CVODES
/// quadrature \f$q_c' = T L_c(w)\f$, \f$q_c(\tau_a) = 0\f$, so \f$q_c(\tau_b) =
/// \int_{t(\tau_a)}^{t(\tau_b)} L_c\,dt\f$. Quadratures (CVodeQuadInit / CVodeQuadSensInit)
/// rather than augmented states: they never feed back into x, so CVODES integrates them
/// explicitly with the accepted steps and they stay out of the Newton system (dense LU of size
/// nx instead of nx + nq, no zero Jacobian columns); with `CVodeSetQuadErrCon` and
/// `CVodeSetQuadSensErrCon` they are still under local error control.
///
/// **Sensitivities.** The parameter vector is
/// \f$\theta = (x_a,\ U_{m_0}, \dots, U_{m_1},\ p,\ [T])\f$: the initial state, the values of
/// the control nodes whose hat functions overlap \f$(\tau_a, \tau_b)\f$ (node-major, nu per node,
/// or the free controls' values with `PiecewiseLinearControl::sources`),
/// the static parameters and, when requested, the duration T (for a free final time, since
/// \f$dT/dt_f = 1\f$). \f$S = \partial x / \partial\theta\f$ solves
/// \f[ S_j' = T f_x S_j + T f_u \frac{\partial u}{\partial\theta_j}
///           + T f_p \frac{\partial p}{\partial\theta_j}
///           + [\theta_j = T]\,\big(f + T \tau f_t\big), \qquad S(\tau_a) = [I\ 0], \f]
/// with all Jacobian blocks taken from `PointFunction::evalJacobian` of the dynamics (the same
/// values feed `CVodeSetJacFn`). The quadrature sensitivities use the integrands' Jacobians in
/// the same way. Sensitivities are error-controlled (`CVodeSensEEtolerances`,
/// `CVodeSetSensErrCon(SUNTRUE)`), staggered corrector by default.
///
/// **Breakpoints.** u is only C0 at the nodes, so the interval is integrated node sub-interval
/// by node sub-interval: the stop time is set to the next node (`CVodeSetStopTime`) and the
/// integrator is re-initialised there (`CVodeReInit`, `CVodeSensReInit`, `CVodeQuadReInit`,
/// `CVodeQuadSensReInit`) with the current state, quadratures and sensitivities, so no BDF step
/// and no interpolating polynomial ever spans a kink. Within a sub-interval CVODES steps in
/// CV_ONE_STEP mode; requested output times are served from the interpolant of the step that
/// covers them (`CVodeGetDky`, `CVodeGetSensDky`), so outputs never alter the step sequence and
/// the end values do not depend on which outputs were asked for.
///
/// **Errors.** A negative CVODES flag becomes a `CvodesError` carrying the flag name
/// (`CVodeGetReturnFlagName`) and CVODES's message (captured by an error handler, so nothing is
/// printed). Non-finite right-hand sides are reported to CVODES as recoverable failures (it cuts
/// the step); exceptions thrown by model code inside a callback are stored, CVODES is told to
/// stop, and the exception is rethrown after `CVode` returns.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "engine/function/point_function.hpp"

namespace dynopt {

/// A failed CVODES call. `flag()` is the CVODES return flag, `flagName()` e.g. "CV_TOO_MUCH_WORK".
class CvodesError : public std::runtime_error {
 public:
  CvodesError(int flag, const std::string& call, const std::string& detail);
  int flag() const { return flag_; }
  const std::string& flagName() const { return flag_name_; }

 private:
  int flag_;
  std::string flag_name_;
};

struct CvodesOptions {
  double rtol = 1e-8;        ///< relative tolerance (states, quadratures, sensitivities)
  double atol = 1e-10;       ///< absolute tolerance, in the units of each state / quadrature
  /// Steps allowed per node sub-interval (CVODES's own mxstep defaults to 500); exceeding it
  /// throws CvodesError with CV_TOO_MUCH_WORK.
  long max_steps = 200000;
  /// Smallest step in normalised time (CVodeSetMinStep). Steps below 1e-12 of the horizon are
  /// meaningless; the limit makes a doomed integration (finite-time blow-up at a bad NLP trial
  /// point) fail fast instead of halving h down to 1e-125.
  double min_step = 1e-12;
  int max_order = 5;         ///< BDF order limit (1..5)
  bool staggered = true;     ///< CV_STAGGERED sensitivity corrector, else CV_SIMULTANEOUS
  /// Sensitivities (and quadrature sensitivities) take part in the local error test
  /// (CVodeSetSensErrCon / CVodeSetQuadSensErrCon). Off, only states and quadratures choose the
  /// steps; the sensitivities are still solved to the corrector tolerance on those steps.
  bool sensitivity_error_control = true;
  /// Re-initialise CVODES at every control node (restart at order 1 across the kink). When
  /// false the integrator only stops at the nodes and keeps its BDF history (measured in
  /// bench_shooting; the default restart is the safe choice for a C0 right-hand side).
  bool restart_at_nodes = true;
};

/// Piecewise-linear control through the nodes (tau[m], values.row(m)) on normalised time.
///
/// With `sources` the node values are those of n_v free controls v, and the plant's control c
/// is \f$u_c(\tau) = \kappa_c\, v_{j_c}(\tau)\f$, \f$(j_c, \kappa_c)\f$ = sources[c] (tied
/// controls: `ControlLayout`); the sensitivity parameters are then the free node values,
/// \f$\partial u_c / \partial V_{m,j} = [j = j_c]\,\kappa_c\,\text{hat}_m(\tau)\f$.
struct PiecewiseLinearControl {
  struct Source {
    int column = 0;     ///< column of `values` (free control j_c)
    double coef = 1.0;  ///< kappa_c
  };
  std::vector<double> tau;      ///< node times, strictly increasing, at least two
  Eigen::MatrixXd values;       ///< nodes x nu (nodes x n_v with sources), physical units
  std::vector<Source> sources;  ///< empty (values are the plant's controls) or one per control
};

struct IntegrationRequest {
  double t0 = 0.0;        ///< initial time of the motion (s)
  double duration = 1.0;  ///< T = tf - t0 (s), > 0
  double tau_a = 0.0;     ///< start of the interval (normalised time)
  double tau_b = 1.0;     ///< end of the interval, > tau_a
  Eigen::VectorXd x_a;    ///< state at tau_a (nx)
  Eigen::VectorXd p;      ///< static parameters (np)
  /// Extra output times, sorted, in (tau_a, tau_b]; states (and sensitivities) are returned there.
  std::vector<double> output_tau;
  bool sensitivities = false;         ///< compute S = dx/dtheta (and dq/dtheta)
  bool duration_sensitivity = false;  ///< append the column d/dT to theta
};

/// Result of one interval integration; see the file comment for the layout of theta.
struct IntegrationResult {
  int nx = 0, nu = 0, np = 0;
  int nv = 0;          ///< control values per node in theta (nu, or n_v with control sources)
  int first_node = 0;  ///< first control node in theta
  int num_nodes = 0;   ///< number of control nodes in theta
  bool has_duration = false;
  Eigen::VectorXd x_b;  ///< state at tau_b
  Eigen::VectorXd q;    ///< quadratures over [tau_a, tau_b] (integral of L dt)
  Eigen::MatrixXd S_x;  ///< dx_b/dtheta (nx x numTheta), empty without sensitivities
  Eigen::MatrixXd S_q;  ///< dq/dtheta (nq x numTheta)
  std::vector<Eigen::VectorXd> x_out;  ///< states at output_tau
  std::vector<Eigen::MatrixXd> S_out;  ///< dx/dtheta at output_tau
  long steps = 0;      ///< CVODES steps (all sub-intervals)
  long rhs_evals = 0;  ///< right-hand-side evaluations (including sensitivity-related ones)
  int segments = 0;    ///< node sub-intervals integrated (= re-initialisations)

  int numTheta() const { return nx + num_nodes * nv + np + (has_duration ? 1 : 0); }
  int thetaState(int i) const { return i; }
  int thetaNode(int m, int j) const { return nx + (m - first_node) * nv + j; }
  int thetaParameter(int l) const { return nx + num_nodes * nv + l; }
  int thetaDuration() const { return nx + num_nodes * nv + np; }
};

/// Cumulative counters of an integrator (for benchmarks and `dynopt` reports).
struct IntegratorStats {
  long integrations = 0;  ///< calls to integrate()
  long failures = 0;      ///< of which threw
  long steps = 0;
  long rhs_evals = 0;
  double seconds = 0.0;   ///< wall time inside integrate()

  /// Adds another integrator's counters (seconds add up as time spent, not wall time).
  IntegratorStats& operator+=(const IntegratorStats& o) {
    integrations += o.integrations;
    failures += o.failures;
    steps += o.steps;
    rhs_evals += o.rhs_evals;
    seconds += o.seconds;
    return *this;
  }
};

class CvodesIntegrator {
 public:
  /// `dynamics`: f(w) with w = [t, x (nx), u (nu), p (np)] -> R^nx. `integrands`: point
  /// functions of the same w whose outputs are integrated as quadratures, in order.
  CvodesIntegrator(PointFunctionPtr dynamics, std::vector<PointFunctionPtr> integrands, int nx,
                   int nu, int np, CvodesOptions options = {});
  ~CvodesIntegrator();
  CvodesIntegrator(const CvodesIntegrator&) = delete;
  CvodesIntegrator& operator=(const CvodesIntegrator&) = delete;

  /// Integrates one interval. Throws CvodesError when CVODES fails and InputError for
  /// inconsistent sizes; rethrows exceptions from model code.
  IntegrationResult integrate(const IntegrationRequest& request,
                              const PiecewiseLinearControl& control);

  int numQuadratures() const;
  const CvodesOptions& options() const;
  const IntegratorStats& stats() const;

  /// The control nodes whose hat functions overlap (tau_a, tau_b): returns {first, count}.
  /// Nodes within 1e-12 of an interval end count as on it.
  static std::pair<int, int> nodeRange(const std::vector<double>& node_tau, double tau_a,
                                       double tau_b);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynopt
