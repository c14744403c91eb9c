/// Benchmark of the skeleton algorithms on the 23-dof gait model: medians over repeats, in µs.
///   bench_skeleton [repeats=41]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <vector>

#include "bodies/skeleton/bullet_multibody.hpp"
#include "bodies/skeleton/skeleton_algorithms.hpp"
#include "bodies/skeleton/skeleton_derivatives.hpp"
#include "tests/support/example_models.hpp"

using namespace dynopt;
using namespace dynopt::bodies;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

volatile double g_sink = 0;

struct Timing {
  double median, min;
};

/// Median (and minimum) over `repeats` batches of the time per call (µs); batches of ~1 ms.
/// On a shared machine the minimum is the better estimate of the uncontended cost.
Timing medianMicros(int repeats, const std::function<void()>& f) {
  using clock = std::chrono::steady_clock;
  f();
  const auto t0 = clock::now();
  f();
  const double one = std::chrono::duration<double, std::micro>(clock::now() - t0).count();
  const int batch = std::max(1, static_cast<int>(1000.0 / std::max(one, 1e-3)));
  std::vector<double> t(repeats);
  for (int r = 0; r < repeats; ++r) {
    const auto a = clock::now();
    for (int i = 0; i < batch; ++i) f();
    t[r] = std::chrono::duration<double, std::micro>(clock::now() - a).count() / batch;
  }
  std::sort(t.begin(), t.end());
  return {t[repeats / 2], t.front()};
}

void run(const char* name, const SkeletonModel& m, int repeats) {
  const int n = m.numCoordinates();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  VectorXd q = m.defaultCoordinates(), qd(n), tau(n), qdd(n), out(n);
  for (int j = 0; j < n; ++j) {
    q(j) += 0.4 * u(rng);
    qd(j) = u(rng);
    tau(j) = 10 * u(rng);
  }
  SkeletonWorkspace<double> ws(m);
  SkeletonWorkspace<Dual> wd(m);
  MatrixXd M(n, n);
  forwardDynamics(m, ws, q, qd, tau, qdd);
  std::printf("\n%s: %d bodies, %d dof, %d primitive axes; µs per call over %d repeats\n", name,
              m.numBodies(), n, m.numPrimitives(), repeats);
  std::printf("  %-52s %10s %10s\n", "", "median", "min");
  const auto report = [](const char* what, Timing t) {
    std::printf("  %-52s %10.2f %10.2f\n", what, t.median, t.min);
  };
  report("forward kinematics (q, qd)", medianMicros(repeats, [&] {
           forwardKinematics(m, ws, q, qd);
           g_sink = ws.p_WB[3](0);
         }));
  report("inverse dynamics, RNEA (incl. kinematics)", medianMicros(repeats, [&] {
           inverseDynamics(m, ws, q, qd, qdd, out);
           g_sink = out(0);
         }));
  report("mass matrix, CRBA (incl. kinematics)", medianMicros(repeats, [&] {
           massMatrix(m, ws, q, M);
           g_sink = M(0, 0);
         }));
  report("forward dynamics, RNEA + CRBA + LTDL", medianMicros(repeats, [&] {
           forwardDynamics(m, ws, q, qd, tau, out);
           g_sink = out(0);
         }));
  report("dense Eigen LDLT of M + solve (for comparison)", medianMicros(repeats, [&] {
           out = M.ldlt().solve(tau);
           g_sink = out(0);
         }));
#if defined(DYNOPT_WITH_BULLET) && DYNOPT_WITH_BULLET
  try {
    BulletMultiBody bullet(m);
    report("Bullet btMultiBody ABA (one link per axis)", medianMicros(repeats, [&] {
             bullet.forwardDynamics(q, qd, tau, out);
             g_sink = out(0);
           }));
  } catch (const std::exception&) {
    std::printf("  %-52s %10s\n", "Bullet btMultiBody ABA", "n/a (spline joints)");
  }
#endif
  // one Dual pass
  VectorX<Dual> qD = q.cast<Dual>(), qdD = qd.cast<Dual>(), tauD = tau.cast<Dual>(), outD(n);
  for (int k = 0; k < kChunk; ++k) qD(k).derivatives()(k) = 1.0;
  report("forward dynamics, one Dual pass (4 directions)", medianMicros(repeats, [&] {
           forwardDynamics(m, wd, qD, qdD, tauD, outD);
           g_sink = outD(0).derivatives()(0);
         }));
  report("inverse dynamics, one Dual pass (4 directions)", medianMicros(repeats, [&] {
           inverseDynamics(m, wd, qD, qdD, tauD, outD);
           g_sink = outD(0).derivatives()(0);
         }));
  // full Jacobian d qdd / d(q, qd, tau), 23 x 69, chunked Dual through forward dynamics
  MatrixXd J(n, 3 * n);
  VectorXd x(3 * n);
  x << q, qd, tau;
  VectorX<Dual> xD(3 * n);
  const auto jacobianDual = [&] {
    for (int c0 = 0; c0 < 3 * n; c0 += kChunk) {
      for (int i = 0; i < 3 * n; ++i) {
        xD(i) = Dual(x(i));
        if (i >= c0 && i < c0 + kChunk) xD(i).derivatives()(i - c0) = 1.0;
      }
      forwardDynamics(m, wd, xD.segment(0, n), xD.segment(n, n), xD.segment(2 * n, n), outD);
      for (int k = 0; k < kChunk && c0 + k < 3 * n; ++k)
        for (int i = 0; i < n; ++i) J(i, c0 + k) = outD(i).derivatives()(k);
    }
    g_sink = J(0, 0);
  };
  report("FD Jacobian 23x69, chunked Dual FD (18 passes)", medianMicros(repeats, jacobianDual));
  ForwardDynamicsDerivatives deriv(m);
  report("FD Jacobian 23x69, -M^-1 dID/dx by Dual (12 passes)", medianMicros(repeats, [&] {
           deriv.compute(q, qd, tau);
           g_sink = deriv.dqdd_dq()(0, 0);
         }));
  VectorXd xp(3 * n), fp(n), fm(n);
  report("FD Jacobian 23x69, central differences (138 FD)", medianMicros(repeats, [&] {
           for (int j = 0; j < 3 * n; ++j) {
             xp = x;
             xp(j) += 1e-6;
             forwardDynamics(m, ws, xp.segment(0, n), xp.segment(n, n), xp.segment(2 * n, n), fp);
             xp(j) -= 2e-6;
             forwardDynamics(m, ws, xp.segment(0, n), xp.segment(n, n), xp.segment(2 * n, n), fm);
             J.col(j) = (fp - fm) / 2e-6;
           }
           g_sink = J(0, 0);
         }));
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 41;
  run("gait model, hinge knees", makeGaitModel(), repeats);
  run("gait model, spline knees", makeGaitModel({.spline_knees = true}), repeats);
  return 0;
}
