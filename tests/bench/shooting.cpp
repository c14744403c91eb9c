// bench_shooting: solve times and iteration counts of single vs multiple shooting (CVODES
// forward sensitivities, 16 piecewise-linear control nodes, Ipopt with a limited-memory Hessian)
// on the three known-answer problems, medians of a few repeats; plus the cost of one NLP
// evaluation, the effect of restarting CVODES at the control nodes and of the start point, and
// the Goddard optimum against the number of control nodes.
//
// Usage: bench_shooting [repeats=5] [integrator|nodes]   (only the CVODES / node-count table)
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/core/timer.hpp"
#include "engine/integration/cvodes_integrator.hpp"
#include "engine/solver/ipopt_solver.hpp"
#include "engine/transcription/collocation.hpp"
#include "engine/transcription/scaling.hpp"
#include "engine/transcription/shooting.hpp"
#include "tests/support/shooting_problems.hpp"

using namespace dynopt;
using namespace dynopt::shooting_test;

namespace {

/// Process CPU time (s): the machine is shared, so wall time alone overstates the cost.
double cpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Row {
  std::string problem, method;
  double objective = 0, seconds = 0, cpu = 0, per_eval_ms = 0, eval_share = 0;
  int iterations = 0;
  long evaluations = 0, steps = 0;
  bool converged = true;
};

void print(const Row& r) {
  std::printf("%-16s %-26s %14.9f %6d %7ld %9ld %9.3f %9.3f %9.2f %6.0f%% %s\n",
              r.problem.c_str(), r.method.c_str(), r.objective, r.iterations, r.evaluations,
              r.steps, r.seconds, r.cpu, r.per_eval_ms, 100.0 * r.eval_share,
              r.converged ? "" : "NOT CONVERGED");
}

/// `midpoint_start`: start the interior shooting-node states from the bound midpoints (as
/// collocation does) instead of the default simulation of the start controls, by handing
/// setGuess a state trajectory of those midpoint guesses.
Row benchShooting(const char* name, const Problem& p, int K, int repeats,
                  bool midpoint_start = false) {
  std::vector<double> secs, cpus, evals_s, per_eval;
  Row row;
  row.problem = name;
  row.method = K == 1 ? "single shooting" : "multiple shooting K=" + std::to_string(K);
  if (midpoint_start) row.method += " mid";
  for (int r = 0; r < repeats; ++r) {
    ShootingOptions o;
    o.intervals = K;
    ShootingTranscription st(p, o);
    Stopwatch clock;
    const double c0 = cpuSeconds();
    if (midpoint_start) {
      Trajectory g;
      g.time = {p.time.initial, p.time.guess()};
      g.states.resize(2, p.nx());
      for (int i = 0; i < p.nx(); ++i) {
        g.state_names.push_back(p.states[i].name);
        g.states(0, i) = midpointGuess(p.states[i], 0.0);
        g.states(1, i) = midpointGuess(p.states[i], 1.0);
      }
      st.setGuess(g);
    }
    const NlpResult res = IpoptSolver(lbfgs()).solve(st.nlp());
    cpus.push_back(cpuSeconds() - c0);
    secs.push_back(clock.seconds());
    evals_s.push_back(res.nlp_eval_seconds);
    const auto s = st.stats();
    row.objective = res.objective;
    row.iterations = res.iterations;
    row.evaluations = s.evaluations;
    row.steps = s.integrator.steps;
    row.converged = row.converged && res.converged();
    per_eval.push_back(1e3 * s.integrator.seconds / std::max(1L, s.evaluations));
  }
  row.per_eval_ms = median(per_eval);
  row.cpu = median(cpus);
  row.seconds = median(secs);
  row.eval_share = median(evals_s) / row.seconds;
  return row;
}

Row benchCollocation(const char* name, const Problem& p, int repeats) {
  std::vector<double> secs, cpus, evals_s;
  Row row;
  row.problem = name;
  row.method = "HS collocation N=50";
  for (int r = 0; r < repeats; ++r) {
    CollocationOptions o;
    o.scheme = CollocationScheme::HermiteSimpson;
    o.intervals = 50;
    o.controls = ControlMode::Nodes;
    o.control_nodes = 16;
    DirectCollocation dc(p, o);
    Stopwatch clock;
    const double c0 = cpuSeconds();
    const NlpResult res = IpoptSolver(lbfgs()).solve(dc.nlp());
    cpus.push_back(cpuSeconds() - c0);
    secs.push_back(clock.seconds());
    evals_s.push_back(res.nlp_eval_seconds);
    row.objective = res.objective;
    row.iterations = res.iterations;
    row.converged = row.converged && res.converged();
  }
  row.cpu = median(cpus);
  row.seconds = median(secs);
  row.eval_share = median(evals_s) / row.seconds;
  return row;
}

/// Goddard: one interval over [0, 1] with 16 thrust nodes (bang-ish profile), with and
/// without sensitivities, with and without restarts at the nodes; error against rtol 1e-13.
void benchIntegrator(int repeats) {
  auto plant = tasks::makeGoddard();
  PiecewiseLinearControl u;
  const int M = 16;
  u.values.resize(M, 1);
  for (int m = 0; m < M; ++m) {
    u.tau.push_back(m / double(M - 1));
    u.values(m, 0) = m < 4 ? 3.5 : (m < 11 ? 2.0 - 0.2 * (m - 4) : 0.0);
  }
  IntegrationRequest rq;
  rq.duration = 0.2;
  rq.x_a = Eigen::Vector3d(1.0, 0.0, 1.0);
  rq.p.resize(0);
  rq.duration_sensitivity = true;
  CvodesOptions ref_o;
  ref_o.rtol = 1e-13;
  ref_o.atol = 1e-15;
  CvodesIntegrator ref(plant->dynamics(), {}, 3, 1, 0, ref_o);
  rq.sensitivities = true;
  const auto xr = ref.integrate(rq, u);
  std::printf("\nCVODES on the Goddard rocket, 16 nodes, one interval (median of %d):\n", repeats);
  std::printf("%-40s %7s %8s %10s %10s %10s\n", "variant (20 sensitivities)", "steps", "rhs",
              "cpu [ms]", "err x", "err S");
  struct Variant {
    const char* name;
    bool restart, sens, staggered;
  };
  const Variant variants[] = {{"restart, no sens", true, false, true},
                              {"restart, sens staggered", true, true, true},
                              {"restart, sens simultaneous", true, true, false},
                              {"stop only, no sens", false, false, true},
                              {"stop only, sens staggered", false, true, true}};
  for (const auto& v : variants)
    for (double rtol : {1e-6, 1e-8, 1e-10}) {
      CvodesOptions o;
      o.rtol = rtol;
      o.atol = rtol * 1e-2;
      o.restart_at_nodes = v.restart;
      o.staggered = v.staggered;
      CvodesIntegrator integ(plant->dynamics(), {}, 3, 1, 0, o);
      rq.sensitivities = v.sens;
      std::vector<double> t;
      IntegrationResult r;
      for (int k = 0; k < std::max(3, repeats); ++k) {
        const double c0 = cpuSeconds();
        r = integ.integrate(rq, u);
        t.push_back(1e3 * (cpuSeconds() - c0));
      }
      const double ex = (r.x_b - xr.x_b).cwiseAbs().maxCoeff();
      const double es = v.sens ? (r.S_x - xr.S_x).cwiseAbs().maxCoeff() /
                                     std::max(1.0, xr.S_x.cwiseAbs().maxCoeff())
                               : 0.0;
      char label[80];
      std::snprintf(label, sizeof label, "%s, rtol %.0e", v.name, rtol);
      std::printf("%-40s %7ld %8ld %10.3f %10.1e %10.1e\n", label, r.steps, r.rhs_evals,
                  median(t), ex, es);
    }
}

/// Goddard h(tf) against the number of thrust nodes (single shooting): how close piecewise-linear
/// thrust gets to the COPS optimum 1.01283 (bang-singular-bang).
void benchGoddardNodes() {
  std::printf("\nGoddard, single shooting: h(tf) vs control nodes (COPS 3.0: 1.01283)\n");
  std::printf("%6s %12s %10s %8s %6s %9s\n", "nodes", "h(tf)", "gap", "tf", "iter", "cpu [s]");
  for (int M : {4, 8, 16, 32}) {
    ShootingOptions o;
    o.control_nodes = M;
    ShootingTranscription st(goddard(), o);
    const double c0 = cpuSeconds();
    const NlpResult r = IpoptSolver(lbfgs()).solve(st.nlp());
    const double h = -r.objective;
    std::printf("%6d %12.7f %10.2e %8.5f %6d %9.3f %s\n", M, h, (1.01283 - h) / 1.01283,
                st.finalTime(r.z.data()), r.iterations, cpuSeconds() - c0,
                r.converged() ? "" : "NOT CONVERGED");
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  if (argc > 2 && std::string(argv[2]) == "integrator") {
    benchIntegrator(repeats);
    return 0;
  }
  if (argc > 2 && std::string(argv[2]) == "nodes") {
    benchGoddardNodes();
    return 0;
  }
  struct P {
    const char* name;
    Problem p;
  };
  const std::vector<P> problems = {{"double_integr.", doubleIntegrator()},
                                   {"brachistochrone", brachistochrone()},
                                   {"goddard", goddard()}};
  std::printf("Ipopt L-BFGS, tol 1e-9; CVODES BDF rtol 1e-8, atol 1e-10; 16 control nodes; "
              "median of %d solves\n",
              repeats);
  std::printf("%-16s %-26s %14s %6s %7s %9s %9s %9s %9s %7s\n", "problem", "method",
              "objective", "iter", "evals", "steps", "wall [s]", "cpu [s]", "ms/eval", "in NLP");
  for (const auto& pr : problems) {
    for (int K : {1, 4, 8}) print(benchShooting(pr.name, pr.p, K, repeats));
    print(benchShooting(pr.name, pr.p, 4, repeats, true));
    print(benchCollocation(pr.name, pr.p, repeats));
  }
  benchIntegrator(repeats);
  benchGoddardNodes();
  return 0;
}
