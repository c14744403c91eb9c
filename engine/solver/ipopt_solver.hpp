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
#include <array>
#include <atomic>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/enum_names.hpp"
#include "engine/core/named_list.hpp"
#include "engine/function/nlp.hpp"

namespace dynopt {

/// Second derivatives handed to Ipopt: exact (the NLP's Hessian of the Lagrangian) or
/// limited-memory quasi-Newton (L-BFGS).
enum class HessianMode { Exact, LimitedMemory };
template <>
struct EnumNames<HessianMode> {
  static constexpr std::array<std::pair<HessianMode, std::string_view>, 2> names{
      {{HessianMode::Exact, "exact"}, {HessianMode::LimitedMemory, "limited_memory"}}};
};

/// Ipopt's barrier parameter update (`mu_strategy`; the names are Ipopt's).
enum class MuStrategy { Adaptive, Monotone };
template <>
struct EnumNames<MuStrategy> {
  static constexpr std::array<std::pair<MuStrategy, std::string_view>, 2> names{
      {{MuStrategy::Adaptive, "adaptive"}, {MuStrategy::Monotone, "monotone"}}};
};

/// The solver's options, and the keys of `solver: { type: ipopt, ... }` in a task file
/// (`visit`, engine/config/config_io.hpp; the registered config adds only its cross-checks,
/// engine/components/transcriptions.hpp).
struct IpoptOptions {
  int max_iterations = 1000;
  double tolerance = 1e-8;
  double constraint_tolerance = 1e-6;
  double acceptable_tolerance = 1e-6;
  HessianMode hessian = HessianMode::Exact;
  MuStrategy mu_strategy = MuStrategy::Adaptive;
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
  int print_level = 0;
  bool progress = true;       ///< dynopt's one-line-per-iteration progress
  double max_wall_time = 0.0;  ///< s; 0 = none (implemented in the callback)
  /// MB (10^6 bytes) of peak resident memory (getrusage ru_maxrss) after which the solve stops
  /// at the end of the current iteration; 0 = none (checked in the callback)
  double max_memory_mb = 0.0;
  /// Any other Ipopt option, passed through in the order written (values as written: integers,
  /// reals or strings).
  NamedList<std::string> extra;

  template <class V>
  void visit(V& v) {
    v("max_iterations", max_iterations, "-", "Ipopt max_iter", {.min = 0});
    v("tolerance", tolerance, "-", "Ipopt tol (scaled NLP error)",
      {.min = 0.0, .min_exclusive = true});
    v("constraint_tolerance", constraint_tolerance, "scaled",
      "Ipopt constr_viol_tol (constraints in the NLP's scaled units)",
      {.min = 0.0, .min_exclusive = true});
    v("acceptable_tolerance", acceptable_tolerance, "-", "Ipopt acceptable_tol",
      {.min = 0.0, .min_exclusive = true});
    v("hessian", hessian, "-",
      "exact second derivatives or limited-memory (L-BFGS) approximation (shooting: "
      "limited_memory only)");
    v("mu_strategy", mu_strategy, "-", "barrier parameter update");
    v("bound_relax_factor", bound_relax_factor, "-", "Ipopt bound_relax_factor (0 = exact bounds)",
      {.min = 0.0});
    v("mumps_permuting_scaling", mumps_permuting_scaling, "-", "MUMPS permuting scaling",
      {.min = 0, .max = 7});
    v("mumps_scaling", mumps_scaling, "-", "MUMPS scaling", {.min = -2, .max = 77});
    v("mumps_pivot_order", mumps_pivot_order, "-", "MUMPS pivot order", {.min = 0, .max = 7});
    v("limited_memory_max_history", limited_memory_max_history, "-",
      "L-BFGS history (hessian: limited_memory)", {.min = 0});
    v("finite_difference_hessian", finite_difference_hessian, "-",
      "with hessian: exact, give plant functions that have no exact second derivatives (e.g. "
      "the musculoskeletal plant) a Hessian by forward differences of their exact Jacobians "
      "(one Jacobian evaluation per group of inputs that share no output)");
    v("print_level", print_level, "-", "Ipopt's own console output", {.min = 0, .max = 12});
    v("progress", progress, "-", "one progress line per iteration on stderr");
    v("max_wall_time", max_wall_time, "s", "stop after this wall time (0 = no limit)",
      {.min = 0.0});
    v("max_memory_mb", max_memory_mb, "MB",
      "stop after the iteration at which the process's peak resident memory exceeds this many "
      "megabytes (10^6 bytes; status memory_limit, results written; 0 = no limit)",
      {.min = 0.0});
    v("ipopt", extra, "-",
      "further Ipopt options, passed through unchanged (linear_solver: mumps only)");
  }
  bool operator==(const IpoptOptions&) const = default;
};

enum class SolveStatus {
  Converged,
  Acceptable,
  MaxIterations,
  Interrupted,
  WallTime,
  MemoryLimit,
  Infeasible,
  Failed
};
const char* toString(SolveStatus s);

/// Peak resident memory of this process so far, MB (10^6 bytes; getrusage ru_maxrss).
double peakResidentMegabytes();

struct IterationRecord {
  int iter;
  double objective, inf_pr, inf_du, mu, elapsed;
};

/// A primal-dual point of an NLP in the solver's variables: x, the multipliers of the lower and
/// upper variable bounds (>= 0) and of the constraints. A run writes its final point
/// (nlp_point.csv, engine/io/nlp_point_io.hpp); a later run of the same NLP can start Ipopt
/// from it (warm start), which keeps the active set and the barrier state of the solution.
struct NlpPoint {
  std::vector<double> x, z_lower, z_upper, lambda;
  bool empty() const { return x.empty(); }
};

struct NlpResult {
  SolveStatus status = SolveStatus::Failed;
  int ipopt_status = -100;     ///< Ipopt's ApplicationReturnStatus
  std::string ipopt_message;
  std::vector<double> z;       ///< final (or last) iterate, solver variables
  std::vector<double> lambda;  ///< constraint multipliers
  std::vector<double> z_lower, z_upper;  ///< bound multipliers at the end (empty: none)
  double objective = 0.0;
  double constraint_violation = 0.0;  ///< Ipopt's unscaled max violation at the end
  int iterations = 0;
  double wall_seconds = 0.0;
  double nlp_eval_seconds = 0.0;      ///< time inside the NLP callbacks
  std::string stop_reason;            ///< why dynopt stopped Ipopt early ("" otherwise)
  /// NLP evaluations (objective, gradient, constraints, Jacobian) that returned NaN or Inf;
  /// Ipopt cuts the step back on a failed trial point and stops when it cannot.
  long nonfinite_evaluations = 0;
  /// The last accepted iterate at which the objective and constraints were finite (solver
  /// variables; empty when there was none) and its iteration number.
  std::vector<double> last_finite_z;
  int last_finite_iteration = -1;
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
  /// Solves from `nlp.startPoint()`, or from `warm` (primal and dual, Ipopt's
  /// warm_start_init_point with bound pushes of 1e-9 unless `ipopt:` sets them; its sizes must
  /// match the NLP's). Throws InputError for options Ipopt rejects.
  NlpResult solve(Nlp& nlp, const NlpPoint* warm = nullptr) const;
  /// Sink for progress lines (default: stderr).
  std::function<void(const std::string&)> progress_sink;

 private:
  IpoptOptions opt_;
};

}  // namespace dynopt
