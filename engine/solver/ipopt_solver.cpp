#include "engine/solver/ipopt_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <malloc.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>

#include "engine/core/error.hpp"
#include "engine/core/timer.hpp"

namespace dynopt {

std::atomic<bool>& stopRequested() {
  static std::atomic<bool> flag{false};
  return flag;
}

double peakResidentMegabytes() {
  struct rusage ru {};
  if (::getrusage(RUSAGE_SELF, &ru) != 0) return 0.0;
  return static_cast<double>(ru.ru_maxrss) * 1024.0 / 1e6;  // Linux: ru_maxrss in KiB
}

const char* toString(SolveStatus s) {
  switch (s) {
    case SolveStatus::Converged: return "converged";
    case SolveStatus::Acceptable: return "converged_acceptable";
    case SolveStatus::MaxIterations: return "max_iterations";
    case SolveStatus::Interrupted: return "interrupted";
    case SolveStatus::WallTime: return "wall_time_limit";
    case SolveStatus::MemoryLimit: return "memory_limit";
    case SolveStatus::Infeasible: return "infeasible";
    case SolveStatus::Failed: return "failed";
  }
  return "unknown";
}

namespace {

using Ipopt::Index;
using Ipopt::Number;

class Adapter final : public Ipopt::TNLP {
 public:
  Adapter(Nlp& nlp, const IpoptOptions& opt, NlpResult& res,
          const std::function<void(const std::string&)>& sink)
      : nlp_(nlp), opt_(opt), res_(res), sink_(sink) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = nlp_.numVariables();
    m = nlp_.numConstraints();
    nnz_jac = static_cast<Index>(nlp_.jacobianStructure().size());
    nnz_h = nlp_.hasHessian() ? static_cast<Index>(nlp_.hessianStructure().size()) : 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl,
                       Number* gu) override {
    nlp_.bounds(xl, xu, gl, gu);
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L,
                          Number* z_U, Index m, bool init_lambda, Number* lambda) override {
    if (warm_) {
      if (init_x) std::copy(warm_->x.begin(), warm_->x.end(), x);
      if (init_z) {
        std::copy(warm_->z_lower.begin(), warm_->z_lower.end(), z_L);
        std::copy(warm_->z_upper.begin(), warm_->z_upper.end(), z_U);
      }
      if (init_lambda) std::copy(warm_->lambda.begin(), warm_->lambda.end(), lambda);
      return true;
    }
    if (init_x) nlp_.startPoint(x);
    return !init_z && !init_lambda;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    ScopedTimer t(eval_s_);
    f = nlp_.objective(x);
    if (!std::isfinite(f)) return failed();
    f_x_.assign(x, x + n);
    if (nlp_.numConstraints() == 0) g_x_ = f_x_;
    noteFinite(n, x);
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    ScopedTimer t(eval_s_);
    nlp_.gradient(x, g);
    return allFinite(g, n) || failed();
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    ScopedTimer t(eval_s_);
    nlp_.constraints(x, g);
    if (!allFinite(g, m)) return failed();
    g_x_.assign(x, x + n);
    noteFinite(n, x);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index nele, Index* iRow, Index* jCol,
                  Number* values) override {
    ScopedTimer t(eval_s_);
    if (!values) {
      const auto& s = nlp_.jacobianStructure();
      for (Index k = 0; k < nele; ++k) {
        iRow[k] = s[k].first;
        jCol[k] = s[k].second;
      }
    } else {
      nlp_.jacobianValues(x, values);
      if (!allFinite(values, nele)) return failed();
    }
    return true;
  }
  bool eval_h(Index, const Number* x, bool, Number sigma, Index, const Number* lambda, bool,
              Index nele, Index* iRow, Index* jCol, Number* values) override {
    ScopedTimer t(eval_s_);
    if (!nlp_.hasHessian()) return false;
    if (!values) {
      const auto& s = nlp_.hessianStructure();
      for (Index k = 0; k < nele; ++k) {
        iRow[k] = s[k].first;
        jCol[k] = s[k].second;
      }
    } else {
      nlp_.hessianValues(x, sigma, lambda, values);
    }
    return true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj, Number inf_pr,
                             Number inf_du, Number mu, Number, Number, Number, Number, Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    const double el = clock_.seconds();
    res_.log.push_back({iter, obj, inf_pr, inf_du, mu, el});
    // the accepted iterate is the last trial point evaluated (finite: Ipopt accepts no other)
    if (!finite_x_.empty()) {
      res_.last_finite_z = finite_x_;
      res_.last_finite_iteration = static_cast<int>(iter);
    }
    if (opt_.progress && sink_) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "  iter %4d  objective % .8e  infeasibility %.2e  dual %.2e  %7.2f s",
                    iter, obj, inf_pr, inf_du, el);
      sink_(buf);
    }
    if (stopRequested().load()) {
      interrupted_ = true;
      return false;
    }
    if (opt_.max_wall_time > 0.0 && el > opt_.max_wall_time) {
      wall_ = true;
      res_.stop_reason = "wall time " + std::to_string(el) + " s exceeds solver.max_wall_time";
      return false;
    }
    if (opt_.max_memory_mb > 0.0) {
      const double mb = peakResidentMegabytes();
      if (mb > opt_.max_memory_mb) {
        memory_ = true;
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "peak resident memory %.1f MB exceeds solver.max_memory_mb = %.1f MB "
                      "(stopped after iteration %d)",
                      mb, opt_.max_memory_mb, static_cast<int>(iter));
        res_.stop_reason = buf;
        return false;
      }
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda,
                         Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    res_.z.assign(x, x + n);
    res_.z_lower.assign(z_L, z_L + n);
    res_.z_upper.assign(z_U, z_U + n);
    res_.lambda.assign(lambda, lambda + m);
    res_.objective = obj;
  }

  const NlpPoint* warm_ = nullptr;
  double eval_s_ = 0.0;
  bool interrupted_ = false, wall_ = false, memory_ = false;
  Stopwatch clock_;

 private:
  static bool allFinite(const Number* v, Index k) {
    for (Index i = 0; i < k; ++i)
      if (!std::isfinite(v[i])) return false;
    return true;
  }
  bool failed() {
    ++res_.nonfinite_evaluations;
    return false;
  }
  /// x is fully evaluated (objective and constraints finite at the same point)
  void noteFinite(Index n, const Number* x) {
    if (f_x_.size() == static_cast<size_t>(n) && g_x_ == f_x_) finite_x_.assign(x, x + n);
  }
  std::vector<double> f_x_, g_x_, finite_x_;
  Nlp& nlp_;
  const IpoptOptions& opt_;
  NlpResult& res_;
  const std::function<void(const std::string&)>& sink_;
};

void setOption(Ipopt::OptionsList& o, const std::string& key, const std::string& value) {
  bool ok = false;
  char* end = nullptr;
  const long iv = std::strtol(value.c_str(), &end, 10);
  if (end && *end == '\0' && !value.empty()) {
    ok = o.SetIntegerValue(key, static_cast<Ipopt::Index>(iv));
    if (!ok) ok = o.SetNumericValue(key, static_cast<double>(iv));
  } else {
    const double dv = std::strtod(value.c_str(), &end);
    if (end && *end == '\0' && !value.empty())
      ok = o.SetNumericValue(key, dv);
    else
      ok = o.SetStringValue(key, value);
  }
  if (!ok) throw InputError("Ipopt rejected option " + key + " = " + value);
}

/// MUMPS allocates its factor workspace (several MB) before every numerical factorisation and
/// frees it afterwards. With glibc's default (dynamic) thresholds the block is sometimes served
/// by mmap or returned to the system by heap trimming, and every factorisation then faults in
/// fresh zeroed pages: on the 25-state jaw cycle this was 0.36 s of system time in 1.45 s of
/// KKT solves (200 iterations). A fixed mmap threshold of 32 MB (glibc's maximum) and a 512 MB
/// trim threshold keep the block on the heap between factorisations (process-wide, set once;
/// it only changes when memory is handed back to the system, not how much is used).
void keepSolverWorkspaceOnTheHeap() {
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  });
}

}  // namespace

NlpResult IpoptSolver::solve(Nlp& nlp, const NlpPoint* warm) const {
  if (warm) {
    const size_t n = nlp.numVariables(), m = nlp.numConstraints();
    if (warm->x.size() != n || warm->z_lower.size() != n || warm->z_upper.size() != n ||
        warm->lambda.size() != m)
      throw InternalError("IpoptSolver: the warm-start point does not match the NLP's sizes");
  }
  NlpResult res;
  Stopwatch wall;
  keepSolverWorkspaceOnTheHeap();
  for (const auto& [k, v] : opt_.extra.items)
    if (k == "linear_solver" && v != "mumps")
        throw InputError("solver.ipopt.linear_solver: only 'mumps' is available in Debian's "
                       "Ipopt 3.11 (the HSL solvers return Invalid_Option or abort the process)");
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->RethrowNonIpoptException(true);
  auto& o = *app->Options();
  auto num = [&](const char* k, double v) {
    if (!o.SetNumericValue(k, v)) throw InputError(std::string("Ipopt rejected option ") + k);
  };
  auto in = [&](const char* k, int v) {
    if (!o.SetIntegerValue(k, v)) throw InputError(std::string("Ipopt rejected option ") + k);
  };
  auto str = [&](const char* k, const std::string& v) {
    if (!o.SetStringValue(k, v))
      throw InputError(std::string("Ipopt rejected option ") + k + " = " + v);
  };
  str("sb", "yes");
  in("print_level", opt_.print_level);
  str("linear_solver", "mumps");
  in("max_iter", opt_.max_iterations);
  num("tol", opt_.tolerance);
  num("constr_viol_tol", opt_.constraint_tolerance);
  num("acceptable_tol", opt_.acceptable_tolerance);
  str("mu_strategy", std::string(enumName(opt_.mu_strategy)));
  num("bound_relax_factor", opt_.bound_relax_factor);
  in("mumps_permuting_scaling", opt_.mumps_permuting_scaling);
  in("mumps_scaling", opt_.mumps_scaling);
  in("mumps_pivot_order", opt_.mumps_pivot_order);
  const bool exact = opt_.hessian == HessianMode::Exact;
  if (exact && !nlp.hasHessian())
    throw InputError("solver.hessian: exact is not available for this transcription/plant; "
                     "use limited_memory");
  str("hessian_approximation", exact ? "exact" : "limited-memory");
  in("limited_memory_max_history", opt_.limited_memory_max_history);
  if (warm) {
    str("warm_start_init_point", "yes");
    for (const char* k : {"warm_start_bound_push", "warm_start_bound_frac",
                          "warm_start_slack_bound_push", "warm_start_slack_bound_frac",
                          "warm_start_mult_bound_push"})
      num(k, 1e-9);
  }
  for (const auto& [k, v] : opt_.extra.items) setOption(o, k, v);
  if (app->Initialize("") != Ipopt::Solve_Succeeded)
    throw InternalError("Ipopt failed to initialise");

  Ipopt::SmartPtr<Adapter> ad = new Adapter(nlp, opt_, res, progress_sink);
  ad->warm_ = warm;
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(Ipopt::GetRawPtr(ad));
  res.ipopt_status = static_cast<int>(st);
  switch (st) {
    case Ipopt::Solve_Succeeded: res.status = SolveStatus::Converged; break;
    case Ipopt::Solved_To_Acceptable_Level: res.status = SolveStatus::Acceptable; break;
    case Ipopt::Maximum_Iterations_Exceeded: res.status = SolveStatus::MaxIterations; break;
    case Ipopt::User_Requested_Stop:
      res.status = ad->wall_     ? SolveStatus::WallTime
                   : ad->memory_ ? SolveStatus::MemoryLimit
                                 : SolveStatus::Interrupted;
      break;
    case Ipopt::Infeasible_Problem_Detected: res.status = SolveStatus::Infeasible; break;
    default: res.status = SolveStatus::Failed; break;
  }
  static const std::map<int, const char*> msgs = {
      {0, "Solve_Succeeded"}, {1, "Solved_To_Acceptable_Level"},
      {2, "Infeasible_Problem_Detected"}, {3, "Search_Direction_Becomes_Too_Small"},
      {4, "Diverging_Iterates"}, {5, "User_Requested_Stop"}, {6, "Feasible_Point_Found"},
      {-1, "Maximum_Iterations_Exceeded"}, {-2, "Restoration_Failed"},
      {-3, "Error_In_Step_Computation"}, {-4, "Maximum_CpuTime_Exceeded"},
      {-10, "Not_Enough_Degrees_Of_Freedom"}, {-11, "Invalid_Problem_Definition"},
      {-12, "Invalid_Option"}, {-13, "Invalid_Number_Detected"},
      {-100, "Unrecoverable_Exception"}, {-101, "NonIpopt_Exception_Thrown"},
      {-102, "Insufficient_Memory"}, {-199, "Internal_Error"}};
  const auto it = msgs.find(res.ipopt_status);
  res.ipopt_message = it != msgs.end() ? it->second : "unknown";
  if (Ipopt::IsValid(app->Statistics())) {
    res.iterations = app->Statistics()->IterationCount();
    Number sdinf, scviol, scompl, skkt;  // scaled dual, primal, complementarity, overall
    app->Statistics()->Infeasibilities(sdinf, scviol, scompl, skkt);
    res.constraint_violation = scviol;
  }
  if (res.z.empty()) {  // Ipopt bailed before finalize_solution: report the start point
    res.z.resize(nlp.numVariables());
    nlp.startPoint(res.z.data());
  }
  res.nlp_eval_seconds = ad->eval_s_;
  res.wall_seconds = wall.seconds();
  return res;
}

}  // namespace dynopt
