#include "engine/components/transcriptions.hpp"

#include <IpIpoptApplication.hpp>
#include <IpRegOptions.hpp>
#include <cstdlib>
#include <filesystem>

#include "engine/config/registry.hpp"

namespace dynopt {

namespace {

CollocationOptions collocationOptions(const CollocationConfig& c, CollocationScheme s) {
  CollocationOptions o;
  o.scheme = s;
  o.intervals = c.intervals;
  o.controls = c.controls;
  o.control_nodes = c.control_nodes;
  return o;
}

void requireLimitedMemory(const char* type, const TranscriptionContext& ctx) {
  if (ctx.hessian != HessianMode::Exact) return;
  const std::string what = std::string(type) +
                           " has no exact Hessian (it would need second-order sensitivities); "
                           "set solver.hessian: limited_memory";
  if (ctx.marks && ctx.marks->has("solver.hessian")) ctx.marks->fail("solver.hessian", what);
  ctx.fail("type", what);
}

ShootingOptions shootingOptions(const ShootingConfig& c, int intervals) {
  ShootingOptions o;
  o.intervals = intervals;
  o.control_nodes = c.control_nodes;
  o.rtol = c.rtol;
  o.atol = c.atol;
  o.path_points_per_interval = c.path_points_per_interval;
  o.sensitivity_error_control = c.sensitivity_error_control;
  o.staggered_corrector = c.staggered_corrector;
  o.restart_at_nodes = c.restart_at_nodes;
  o.threads = c.threads;
  return o;
}

}  // namespace

TranscriptionPtr buildTrapezoidal(const CollocationConfig& c, const TranscriptionContext& ctx) {
  return std::make_unique<DirectCollocation>(*ctx.problem,
                                             collocationOptions(c, CollocationScheme::Trapezoidal));
}

TranscriptionPtr buildHermiteSimpson(const HermiteSimpsonConfig& c,
                                     const TranscriptionContext& ctx) {
  CollocationOptions o = collocationOptions(c, CollocationScheme::HermiteSimpson);
  o.interpolate_control_midpoints = c.interpolate_control_midpoints;
  return std::make_unique<DirectCollocation>(*ctx.problem, o);
}

TranscriptionPtr buildSingleShooting(const ShootingConfig& c, const TranscriptionContext& ctx) {
  requireLimitedMemory("single_shooting", ctx);
  return std::make_unique<ShootingTranscription>(*ctx.problem, shootingOptions(c, 1));
}

TranscriptionPtr buildMultipleShooting(const MultipleShootingConfig& c,
                                       const TranscriptionContext& ctx) {
  requireLimitedMemory("multiple_shooting", ctx);
  return std::make_unique<ShootingTranscription>(*ctx.problem, shootingOptions(c, c.intervals));
}

// ---------------------------------------------------------------------------------------------

void IpoptConfig::validate(const ConfigChecker& c) const {
  for (const auto& [k, v] : ipopt.items) {
    if (k == "linear_solver" && v != "mumps") {
      const bool aborts = v == "ma97";
      c.fail("ipopt.linear_solver",
             "'" + v + "' is not available: Debian's Ipopt 3.11 has only MUMPS (" +
                 (aborts ? std::string("ma97 even aborts the process without libhsl.so")
                         : std::string("the HSL and Pardiso solvers return Invalid_Option")) +
                 "); use linear_solver: mumps or leave it out");
    }
    if (k == "hessian_approximation")
      c.fail("ipopt.hessian_approximation", "use solver.hessian (exact | limited_memory)");
    static const std::pair<const char*, const char*> typed[] = {
        {"max_iter", "max_iterations"},
        {"tol", "tolerance"},
        {"constr_viol_tol", "constraint_tolerance"},
        {"acceptable_tol", "acceptable_tolerance"},
        {"mu_strategy", "mu_strategy"},
        {"bound_relax_factor", "bound_relax_factor"},
        {"mumps_permuting_scaling", "mumps_permuting_scaling"},
        {"mumps_scaling", "mumps_scaling"},
        {"mumps_pivot_order", "mumps_pivot_order"},
        {"limited_memory_max_history", "limited_memory_max_history"},
        {"print_level", "print_level"}};
    for (const auto& [ip, key] : typed)
      if (k == ip)
        c.fail("ipopt." + k, std::string("set it with the typed key solver.") + key + " instead");
  }
}

IpoptOptions IpoptConfig::options() const {
  IpoptOptions o;
  o.max_iterations = max_iterations;
  o.tolerance = tolerance;
  o.constraint_tolerance = constraint_tolerance;
  o.acceptable_tolerance = acceptable_tolerance;
  o.hessian = hessian;
  o.print_level = print_level;
  o.progress = progress;
  o.max_wall_time = max_wall_time;
  o.mu_strategy = std::string(enumName(mu_strategy));
  o.bound_relax_factor = bound_relax_factor;
  o.mumps_permuting_scaling = mumps_permuting_scaling;
  o.mumps_scaling = mumps_scaling;
  o.mumps_pivot_order = mumps_pivot_order;
  o.limited_memory_max_history = limited_memory_max_history;
  o.finite_difference_hessian = finite_difference_hessian;
  for (const auto& [k, v] : ipopt.items) o.extra[k] = v;
  return o;
}

IpoptOptions buildIpopt(const IpoptConfig& c, const SolverContext& ctx) {
  if (!c.ipopt.empty()) {
    // Check the pass-through options against Ipopt's registry with a silent journalist.
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    Ipopt::SmartPtr<Ipopt::Journalist> quiet = new Ipopt::Journalist();
    Ipopt::OptionsList list(app->RegOptions(), quiet);
    std::vector<std::string> known;
    for (const auto& [name, opt] : app->RegOptions()->RegisteredOptionsList())
      known.push_back(name);
    for (const auto& [k, v] : c.ipopt.items) {
      const std::string key = "ipopt." + k;
      const auto opt = app->RegOptions()->GetOption(k);
      if (!Ipopt::IsValid(opt))
        ctx.fail(key, "Ipopt has no option '" + k + "'" + didYouMean(k, known));
      bool ok = false;
      char* end = nullptr;
      switch (opt->Type()) {
        case Ipopt::OT_Integer: {
          const long x = std::strtol(v.c_str(), &end, 10);
          ok = end && *end == '\0' && !v.empty() && list.SetIntegerValue(k, static_cast<int>(x));
          break;
        }
        case Ipopt::OT_Number: {
          const double x = std::strtod(v.c_str(), &end);
          ok = end && *end == '\0' && !v.empty() && list.SetNumericValue(k, x);
          break;
        }
        default:
          ok = list.SetStringValue(k, v);
          break;
      }
      if (!ok) {
        std::string want;
        if (opt->Type() == Ipopt::OT_Integer) want = "an integer";
        if (opt->Type() == Ipopt::OT_Number) want = "a number";
        if (opt->Type() == Ipopt::OT_String) {
          for (const auto& s : opt->GetValidStrings())
            want += (want.empty() ? "" : " | ") + s.value_;
        }
        ctx.fail(key, "Ipopt rejects the value '" + v + "'" +
                          (want.empty() ? std::string() : " (expected " + want + ")"));
      }
    }
  }
  return c.options();
}

// ---------------------------------------------------------------------------------------------

void registerTranscriptions(RegistrySet& reg) {
  auto& t = transcriptionRegistry(reg);
  t.add<CollocationConfig>("trapezoidal",
                           "direct collocation, trapezoidal defects and quadrature (2nd order)",
                           buildTrapezoidal);
  t.add<HermiteSimpsonConfig>("hermite_simpson",
                              "direct collocation, separated Hermite-Simpson (4th order)",
                              buildHermiteSimpson, {"hs"});
  t.add<ShootingConfig>("single_shooting",
                        "one CVODES shooting interval, piecewise-linear control nodes "
                        "(limited-memory Hessian only)",
                        buildSingleShooting);
  t.add<MultipleShootingConfig>("multiple_shooting",
                                "CVODES multiple shooting with continuity defects, "
                                "piecewise-linear control nodes (limited-memory Hessian only)",
                                buildMultipleShooting);
  solverRegistry(reg).add<IpoptConfig>("ipopt", "Ipopt 3.11 interior point with MUMPS", buildIpopt);
}

}  // namespace dynopt
