#pragma once
/// \file solution.hpp
/// `Solution`: everything one run produced — status, objective and its terms, violation,
/// timings, problem size, the trajectory and the iteration log.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/function/derivative_check.hpp"
#include "engine/function/stationarity.hpp"
#include "engine/io/nlp_point_io.hpp"
#include "engine/io/trajectory.hpp"
#include "engine/solver/ipopt_solver.hpp"

namespace dynopt {

/// Size of the NLP handed to the solver.
struct ProblemSize {
  int variables = 0;
  int constraints = 0;
  long jacobian_nonzeros = 0;
  long hessian_nonzeros = 0;  ///< lower triangle; 0 with a limited-memory Hessian
};

struct Solution {
  std::string name;    ///< task name
  std::string status;  ///< toString(SolveStatus): converged, max_iterations, interrupted...
  bool converged = false;
  int ipopt_status = 0;  ///< Ipopt ApplicationReturnStatus code
  std::string ipopt_status_name;
  double objective = 0.0;  ///< sum of the weighted, normalised cost terms
  std::vector<std::pair<std::string, double>> cost_terms;
  double max_constraint_violation = 0.0;    ///< constraints and bounds, NLP scaled units
  double ipopt_constraint_violation = 0.0;  ///< Ipopt's own (scaled) final violation
  int iterations = 0;
  double solve_seconds = 0.0;  ///< wall time of the solve
  double eval_seconds = 0.0;   ///< time spent in NLP evaluations
  double setup_seconds = 0.0;  ///< building plant, problem, transcription and guess
  double peak_rss_mb = 0.0;    ///< peak resident memory of the process, MB (10^6 bytes)
  std::string stop_reason;     ///< why the solve stopped early or failed ("" otherwise)
  /// Which iterate the results hold: "final" (Ipopt's last), "last_finite" (the last accepted
  /// iterate with finite values, when Ipopt ended on NaN/Inf) or "start_point".
  std::string iterate = "final";
  long nonfinite_evaluations = 0;  ///< NLP evaluations that returned NaN or Inf
  double final_time = 0.0;     ///< s
  ProblemSize size;
  std::string plant, transcription, hessian;
  std::string task_file;
  Trajectory trajectory;
  std::vector<IterationRecord> log;
  /// transcription work counters (Transcription::counters), in summary.json "counters"
  std::vector<std::pair<std::string, double>> counters;
  std::optional<DerivativeReport> derivative_check;
  /// Ipopt's final primal-dual point with the NLP's names (nlp_point.csv; absent when Ipopt
  /// ended before reporting one, or the results are not its final iterate)
  std::optional<NamedNlpPoint> nlp_point;
  /// the stationarity residual at Ipopt's final primal-dual point (summary.json
  /// "stationarity"; absent when there is no such point)
  std::optional<StationarityReport> stationarity;
};

}  // namespace dynopt
