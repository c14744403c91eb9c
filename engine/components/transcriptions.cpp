#include "engine/components/transcriptions.hpp"

#include <IpIpoptApplication.hpp>
#include <IpRegOptions.hpp>
#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "engine/config/registry.hpp"
#include "engine/core/names.hpp"
#include "engine/transcription/control_layout.hpp"

namespace dynopt {

namespace {

void requireLimitedMemory(const char* type, const TranscriptionContext& ctx) {
  if (ctx.hessian != HessianMode::Exact) return;
  const std::string what = std::string(type) +
                           " has no exact Hessian (it would need second-order sensitivities); "
                           "set solver.hessian: limited_memory";
  if (ctx.marks && ctx.marks->has("solver.hessian")) ctx.marks->fail("solver.hessian", what);
  ctx.fail("type", what);
}

}  // namespace

TranscriptionPtr buildCollocation(const CollocationOptions& c, const TranscriptionContext& ctx) {
  if (!c.mesh_controls.empty() && c.controls != ControlMode::Nodes)
    ctx.fail("mesh_controls", "is only used with controls: nodes (with controls: mesh every "
                              "control already has a value at every collocation point)");
  for (std::size_t k = 0; k < c.mesh_controls.size(); ++k) {
    const auto& g = c.mesh_controls[k];
    const auto& u = ctx.problem->controls;
    auto matches = [&](const VariableInfo& v) { return globMatch(g, v.name); };
    if (std::none_of(u.begin(), u.end(), matches))
      ctx.fail("mesh_controls[" + std::to_string(k) + "]",
               "'" + g + "' matches no control of this task (dynopt check lists them)");
  }
  if (const ControlTie* t =
          ControlLayout::tieAcrossKinds(*ctx.problem, controlsOnPoints(*ctx.problem, c)))
    ctx.fail("mesh_controls", "'" + ctx.problem->controls[t->to].name + "' is tied to '" +
                                  ctx.problem->controls[t->from].name +
                                  "', but only one of the two is listed here: tied controls "
                                  "share one parameterisation");
  return std::make_unique<DirectCollocation>(*ctx.problem, c);
}

TranscriptionPtr buildSingleShooting(const SingleShootingConfig& c,
                                     const TranscriptionContext& ctx) {
  requireLimitedMemory("single_shooting", ctx);
  return std::make_unique<ShootingTranscription>(*ctx.problem, c);
}

TranscriptionPtr buildMultipleShooting(const MultipleShootingConfig& c,
                                       const TranscriptionContext& ctx) {
  requireLimitedMemory("multiple_shooting", ctx);
  return std::make_unique<ShootingTranscription>(*ctx.problem, c);
}

// ---------------------------------------------------------------------------------------------

void IpoptConfig::validate(const ConfigChecker& c) const {
  for (const auto& [k, v] : extra.items) {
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

IpoptOptions buildIpopt(const IpoptConfig& c, const SolverContext& ctx) {
  if (!c.extra.empty()) {
    // Check the pass-through options against Ipopt's registry with a silent journalist.
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    Ipopt::SmartPtr<Ipopt::Journalist> quiet = new Ipopt::Journalist();
    Ipopt::OptionsList list(app->RegOptions(), quiet);
    std::vector<std::string> known;
    for (const auto& [name, opt] : app->RegOptions()->RegisteredOptionsList())
      known.push_back(name);
    for (const auto& [k, v] : c.extra.items) {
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
  return c;
}

// ---------------------------------------------------------------------------------------------

void registerTranscriptions(RegistrySet& reg) {
  auto& t = transcriptionRegistry(reg);
  t.add<TrapezoidalConfig>("trapezoidal",
                           "direct collocation, trapezoidal defects and quadrature (2nd order)",
                           buildCollocation);
  t.add<HermiteSimpsonConfig>("hermite_simpson",
                              "direct collocation, separated Hermite-Simpson (4th order)",
                              buildCollocation, {"hs"});
  t.add<SingleShootingConfig>("single_shooting",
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
