// Benchmark: direct collocation on the known-answer problems at N = 50, 500, 5000.
// Prints, per problem/scheme/N: NLP evaluation times per mesh point (constraints, Jacobian,
// Hessian), and the total solve time (median of repeats) with iterations and the share of time
// spent in NLP evaluations.
// Usage: bench_collocation [repeats=3] [filter-substring]
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "engine/core/timer.hpp"
#include "engine/solver/ipopt_solver.hpp"
#include "engine/transcription/collocation.hpp"
#include "tests/support/example_problems.hpp"

using namespace dynopt;

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <class F>
double timePerCall(F&& f, double min_seconds = 0.05) {
  int reps = 0;
  Stopwatch sw;
  do {
    f();
    ++reps;
  } while (sw.seconds() < min_seconds);
  return sw.seconds() / reps;
}
}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 3;
  const std::string filter = argc > 2 ? argv[2] : "";
  struct Case {
    const char* name;
    Problem (*make)();
    CollocationScheme scheme;
    HessianMode hessian;
  };
  const Case cases[] = {
      {"double_integrator/trapezoidal/exact", known::doubleIntegrator, CollocationScheme::Trapezoidal, HessianMode::Exact},
      {"double_integrator/hermite_simpson/exact", known::doubleIntegrator, CollocationScheme::HermiteSimpson, HessianMode::Exact},
      {"double_integrator/trapezoidal/lbfgs", known::doubleIntegrator, CollocationScheme::Trapezoidal, HessianMode::LimitedMemory},
      {"brachistochrone/trapezoidal/exact", known::brachistochrone, CollocationScheme::Trapezoidal, HessianMode::Exact},
      {"brachistochrone/hermite_simpson/exact", known::brachistochrone, CollocationScheme::HermiteSimpson, HessianMode::Exact},
      {"goddard/trapezoidal/exact", known::goddard, CollocationScheme::Trapezoidal, HessianMode::Exact},
      {"bryson_denham/trapezoidal/exact", known::brysonDenham, CollocationScheme::Trapezoidal, HessianMode::Exact},
  };
  std::printf("%-42s %6s %9s %9s %9s %9s %5s %9s %7s %s\n", "case", "N", "g us/pt", "jac us/pt",
              "hes us/pt", "solve s", "iter", "eval s", "eval%", "objective");
  for (const auto& c : cases) {
    if (!filter.empty() && std::string(c.name).find(filter) == std::string::npos) continue;
    for (int N : {50, 500, 5000}) {
      const Problem p = c.make();
      DirectCollocation dc(p, {c.scheme, N});
      AffineNlp& nlp = dc.affineNlp();
      std::vector<double> z(nlp.numVariables()), g(nlp.numConstraints()),
          jv(nlp.jacobianStructure().size()), hv(nlp.hessianStructure().size()),
          lam(nlp.numConstraints(), 0.5);
      nlp.startPoint(z.data());
      const int pts = static_cast<int>(dc.pointTau().size());
      // force re-evaluation each call by nudging one variable
      double eps = 0.0;
      auto nudge = [&] { z[0] += (eps = -eps + 1e-12); };
      eps = 1e-12;
      const double tg = timePerCall([&] { nudge(); nlp.constraints(z.data(), g.data()); }) / pts;
      const double tj = timePerCall([&] { nudge(); nlp.jacobianValues(z.data(), jv.data()); }) / pts;
      const double th = nlp.hasHessian() ? timePerCall([&] {
        nudge();
        nlp.hessianValues(z.data(), 1.0, lam.data(), hv.data());
      }) / pts : 0.0;
      std::vector<double> solve_s, eval_s;
      int iters = 0;
      double obj = 0;
      for (int r = 0; r < repeats; ++r) {
        DirectCollocation d2(p, {c.scheme, N});
        IpoptOptions o;
        o.hessian = c.hessian;
        o.progress = false;
        o.tolerance = 1e-8;
        Stopwatch sw;
        const auto res = IpoptSolver(o).solve(d2.nlp());
        solve_s.push_back(sw.seconds());
        eval_s.push_back(res.nlp_eval_seconds);
        iters = res.iterations;
        obj = res.objective;
      }
      const double ts = median(solve_s), te = median(eval_s);
      std::printf("%-42s %6d %9.3f %9.3f %9.3f %9.4f %5d %9.4f %6.1f%% %.10g\n", c.name, N,
                  tg * 1e6, tj * 1e6, th * 1e6, ts, iters, te, 100.0 * te / ts, obj);
      std::fflush(stdout);
    }
  }
  return 0;
}
