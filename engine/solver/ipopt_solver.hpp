#pragma once
/// \file ipopt_solver.hpp
/// `IpoptSolver`: solves an `Nlp` with Ipopt 3.11 (MUMPS). The Ipopt TNLP adapter is private.
///
/// Banner off (`sb yes`), `Initialize("")` so no stray `ipopt.opt` is read, every option
/// checked (Ipopt only returns false on a bad value and then carries on), one compact progress
/// line per iteration through the intermediate callback, and a cooperative stop flag (set by the
/// SIGINT handler of the command-line tool) that ends the solve after the current iteration and
/// returns the current iterate flagged as interrupted. Ipopt 3.11 with MUMPS is not thread-safe:
/// run parallel solves in separate processes.
#include <atomic>
#include <functional>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "engine/transcription/nlp.hpp"

namespace dynopt {

enum class HessianMode { Exact, LimitedMemory };

struct IpoptOptions {
  int max_iterations = 1000;
  double tolerance = 1e-8;               ///< Ipopt `tol` (scaled NLP error)
  double constraint_tolerance = 1e-6;    ///< `constr_viol_tol` (absolute, scaled units)
  double acceptable_tolerance = 1e-6;
  HessianMode hessian = HessianMode::Exact;
  int print_level = 0;                   ///< Ipopt's own output 0..12
  bool progress = true;                  ///< dynopt's one-line-per-iteration progress
  double max_wall_time = 0.0;            ///< s; 0 = none (implemented in the callback)
  std::string mu_strategy = "adaptive";
  double bound_relax_factor = 1e-8;
  /// MUMPS options: permuting scaling 0 and scaling 0 were 2.6x faster on banded collocation
  int mumps_permuting_scaling = 0;
  int mumps_scaling = 0;
  int mumps_pivot_order = 7;
  int limited_memory_max_history = 6;
  /// With hessian Exact: point functions without exact second derivatives get a
  /// finite-difference Hessian of their exact Jacobians (engine/function/fd_hessian.hpp); the
  /// solver itself does not use it, the Study wraps the plant (FiniteDifferenceHessianPlant).
  bool finite_difference_hessian = false;
  /// Any other Ipopt option, passed through (values as written: integers, reals or strings).
  std::map<std::string, std::string> extra;
};

enum class SolveStatus { Converged, Acceptable, MaxIterations, Interrupted, WallTime, Infeasible, Failed };
const char* toString(SolveStatus s);

struct IterationRecord {
  int iter;
  double objective, inf_pr, inf_du, mu, elapsed;
};

struct NlpResult {
  SolveStatus status = SolveStatus::Failed;
  int ipopt_status = -100;     ///< Ipopt's ApplicationReturnStatus
  std::string ipopt_message;
  std::vector<double> z;       ///< final (or last) iterate, solver variables
  std::vector<double> lambda;  ///< constraint multipliers
  double objective = 0.0;
  double constraint_violation = 0.0;  ///< Ipopt's unscaled max violation at the end
  int iterations = 0;
  double wall_seconds = 0.0;
  double nlp_eval_seconds = 0.0;      ///< time inside the NLP callbacks
  std::vector<IterationRecord> log;
  bool converged() const {
    return status == SolveStatus::Converged || status == SolveStatus::Acceptable;
  }
};

/// Set by a signal handler to request a clean stop after the current iteration.
std::atomic<bool>& stopRequested();

class IpoptSolver {
 public:
  explicit IpoptSolver(IpoptOptions opt) : opt_(std::move(opt)) {}
  /// Solves from `nlp.startPoint()`. Throws InputError for options Ipopt rejects.
  NlpResult solve(Nlp& nlp) const;
  /// Sink for progress lines (default: stderr).
  std::function<void(const std::string&)> progress_sink;

 private:
  IpoptOptions opt_;
};

}  // namespace dynopt
