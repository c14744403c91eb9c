/// Dual and Dual2 derivatives against finite differences.
#include <gtest/gtest.h>

#include "bodies/skeleton/skeleton_derivatives.hpp"
#include "tests/bodies/skeleton/skeleton_test_utils.hpp"

namespace dynopt::bodies::test {
namespace {

/// Forward dynamics as a function of the stacked x = (q, qd, tau).
VectorXd fdOf(const SkeletonModel& m, SkeletonWorkspace<double>& ws, const VectorXd& x) {
  const int n = m.numCoordinates();
  VectorXd qdd(n);
  forwardDynamics(m, ws, x.segment(0, n), x.segment(n, n), x.segment(2 * n, n), qdd);
  return qdd;
}

/// Jacobian of forward dynamics wrt x = (q, qd, tau) by chunked Dual AD (18 passes for nv = 23).
MatrixXd fdJacobianDual(const SkeletonModel& m, SkeletonWorkspace<Dual>& ws, const VectorXd& x) {
  const int n = m.numCoordinates();
  MatrixXd J(n, 3 * n);
  VectorX<Dual> qdd(n);
  for (int c0 = 0; c0 < 3 * n; c0 += kChunk) {
    const VectorX<Dual> xd = seeded(x, 0, c0);
    forwardDynamics(m, ws, xd.segment(0, n), xd.segment(n, n), xd.segment(2 * n, n), qdd);
    for (int k = 0; k < kChunk && c0 + k < 3 * n; ++k)
      for (int i = 0; i < n; ++i) J(i, c0 + k) = qdd(i).derivatives()(k);
  }
  return J;
}

/// Fourth-order central differences, (-f(x+2h) + 8 f(x+h) - 8 f(x-h) + f(x-2h)) / 12h.
template <class F>
MatrixXd centralDifferences(const F& f, const VectorXd& x, double h) {
  const MatrixXd f0 = f(x);
  MatrixXd J(f0.size(), x.size());
  for (int j = 0; j < x.size(); ++j) {
    const double hj = h * std::max(1.0, std::abs(x(j)));
    const auto at = [&](double d) {
      VectorXd y = x;
      y(j) += d;
      return MatrixXd(f(y));
    };
    const MatrixXd d = (-at(2 * hj) + 8 * at(hj) - 8 * at(-hj) + at(-2 * hj)) / (12 * hj);
    J.col(j) = Eigen::Map<const VectorXd>(d.data(), d.size());
  }
  return J;
}

VectorXd stacked(const State& s) {
  VectorXd x(3 * s.q.size());
  x << s.q, s.qd, s.tau;
  return x;
}

class AutoDiffModels : public ::testing::TestWithParam<bool> {
 protected:
  SkeletonModel model_ = makeGaitModel({.spline_knees = GetParam()});
};

TEST_P(AutoDiffModels, ValuesAgreeForAllScalarTypes) {
  const SkeletonModel& m = model_;
  const int n = m.numCoordinates();
  std::mt19937 rng(31);
  const State s = randomState(m, rng);
  SkeletonWorkspace<double> w0(m);
  SkeletonWorkspace<Dual> w1(m);
  SkeletonWorkspace<Dual2> w2(m);
  VectorXd a0(n);
  forwardDynamics(m, w0, s.q, s.qd, s.tau, a0);
  VectorX<Dual> a1(n);
  const VectorX<Dual> q1 = s.q.cast<Dual>(), qd1 = s.qd.cast<Dual>(), t1 = s.tau.cast<Dual>();
  forwardDynamics(m, w1, q1, qd1, t1, a1);
  VectorX<Dual2> a2(n);
  VectorX<Dual2> q2(n), qd2(n), t2(n);
  for (int i = 0; i < n; ++i) {
    q2(i) = Dual2(Dual(s.q(i)));
    qd2(i) = Dual2(Dual(s.qd(i)));
    t2(i) = Dual2(Dual(s.tau(i)));
  }
  forwardDynamics(m, w2, q2, qd2, t2, a2);
  // same operations up to Eigen's vectorised summation order in double, so agreement to
  // rounding amplified by cond(M)
  VectorXd v1(n), v2(n);
  for (int i = 0; i < n; ++i) {
    v1(i) = value(a1(i));
    v2(i) = value(a2(i));
  }
  EXPECT_LT(relErr(v1, a0), 1e-11);
  EXPECT_LT(relErr(v2, a0), 1e-11);
  EXPECT_EQ(v1, v2);
}

TEST_P(AutoDiffModels, ForwardDynamicsJacobianMatchesFiniteDifferences) {
  const SkeletonModel& m = model_;
  const int n = m.numCoordinates();
  SkeletonWorkspace<double> ws(m);
  SkeletonWorkspace<Dual> wd(m);
  ForwardDynamicsDerivatives deriv(m);
  std::mt19937 rng(37);
  double worst = 0, worst_id = 0;
  for (int t = 0; t < 5; ++t) {
    State s = randomState(m, rng);
    s.tau *= 0.1;
    const VectorXd x = stacked(s);
    const MatrixXd Jad = fdJacobianDual(m, wd, x);
    const MatrixXd Jfd = centralDifferences([&](const VectorXd& y) { return fdOf(m, ws, y); }, x, 1e-4);
    worst = std::max(worst, relErr(Jad, Jfd));
    deriv.compute(s.q, s.qd, s.tau);
    MatrixXd Jid(n, 3 * n);
    Jid << deriv.dqdd_dq(), deriv.dqdd_dqd(), deriv.dqdd_dtau();
    worst_id = std::max(worst_id, relErr(Jid, Jad));
    EXPECT_LT(relErr(deriv.qdd(), fdOf(m, ws, x)), 1e-15);
  }
  std::printf("  d qdd / d(q, qd, tau): Dual vs central FD %.2e; ID-based vs Dual %.2e\n", worst, worst_id);
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(worst_id, 1e-11);
}

TEST_P(AutoDiffModels, PointVelocityJacobianMatchesFiniteDifferences) {
  const SkeletonModel& m = model_;
  const int n = m.numCoordinates();
  SkeletonWorkspace<double> ws(m);
  SkeletonWorkspace<Dual> wd(m);
  std::mt19937 rng(41);
  const State s = randomState(m, rng);
  const int body = m.bodyIndex("toes_r");
  const Eigen::Vector3d p_B(0.02, 0.01, -0.01);
  VectorXd x(2 * n);
  x << s.q, s.qd;
  const auto f = [&](const VectorXd& y) -> VectorXd {
    forwardKinematics(m, ws, y.head(n), y.tail(n));
    return pointVelocity(ws, body, p_B);
  };
  MatrixXd Jad(3, 2 * n);
  for (int c0 = 0; c0 < 2 * n; c0 += kChunk) {
    const VectorX<Dual> xd = seeded(x, 0, c0);
    forwardKinematics(m, wd, xd.head(n), xd.tail(n));
    const Vector3<Dual> v = pointVelocity(wd, body, p_B);
    for (int k = 0; k < kChunk && c0 + k < 2 * n; ++k)
      for (int i = 0; i < 3; ++i) Jad(i, c0 + k) = v(i).derivatives()(k);
  }
  const MatrixXd Jfd = centralDifferences(f, x, 1e-4);
  const double err = relErr(Jad, Jfd);
  std::printf("  d v_point / d(q, qd): Dual vs central FD %.2e\n", err);
  EXPECT_LT(err, 1e-6);
  // d v / d qd is the point Jacobian
  MatrixXd Jp(3, n);
  forwardKinematics(m, ws, s.q, s.qd);
  pointJacobian(m, ws, body, p_B, Jp);
  EXPECT_LT(relErr(Jad.rightCols(n), Jp), 1e-14);
}

/// Dual2 second derivatives d2 qdd / dq_a dq_b against central differences of the Dual first
/// derivatives, for four coordinates including the (spline) knee and the pelvis rotation.
TEST_P(AutoDiffModels, SecondDerivativesMatchFiniteDifferencesOfDual) {
  const SkeletonModel& m = model_;
  const int n = m.numCoordinates();
  const std::array<int, kChunk> dirs{m.coordinateIndex("pelvis_list"), m.coordinateIndex("hip_flexion_r"),
                                     m.coordinateIndex("knee_angle_r"), m.coordinateIndex("lumbar_bending")};
  std::mt19937 rng(43);
  State s = randomState(m, rng);
  s.tau *= 0.1;
  SkeletonWorkspace<Dual2> w2(m);
  SkeletonWorkspace<Dual> w1(m);
  // Dual2 pass: inner and outer derivatives both seeded on dirs
  VectorX<Dual2> q2(n), qd2(n), tau2(n), a2(n);
  for (int i = 0; i < n; ++i) {
    Dual inner(s.q(i));
    for (int k = 0; k < kChunk; ++k)
      if (dirs[k] == i) inner.derivatives()(k) = 1.0;
    q2(i) = Dual2(inner);
    for (int k = 0; k < kChunk; ++k)
      q2(i).derivatives()(k) = Dual(dirs[k] == i ? 1.0 : 0.0);
    qd2(i) = Dual2(Dual(s.qd(i)));
    tau2(i) = Dual2(Dual(s.tau(i)));
  }
  forwardDynamics(m, w2, q2, qd2, tau2, a2);
  // first derivatives (Dual) at shifted points
  const auto grad = [&](const VectorXd& q) {
    VectorX<Dual> q1(n), a1(n);
    for (int i = 0; i < n; ++i) {
      q1(i) = Dual(q(i));
      for (int k = 0; k < kChunk; ++k)
        if (dirs[k] == i) q1(i).derivatives()(k) = 1.0;
    }
    const VectorX<Dual> qd1 = s.qd.cast<Dual>(), t1 = s.tau.cast<Dual>();
    forwardDynamics(m, w1, q1, qd1, t1, a1);
    MatrixXd G(n, kChunk);
    for (int i = 0; i < n; ++i) G.row(i) = a1(i).derivatives().transpose();
    return G;
  };
  const MatrixXd G0 = grad(s.q);
  double worst = 0, sym = 0, first = 0;
  const double h = 1e-3;  // larger steps: round-off dominates (cond(M) ~ 1e6)
  for (int b = 0; b < kChunk; ++b) {
    const auto at = [&](double d) {
      VectorXd y = s.q;
      y(dirs[b]) += d;
      return grad(y);
    };
    // n x kChunk: d/dq_b of d qdd / dq_a, fourth-order central differences
    const MatrixXd Hfd = (-at(2 * h) + 8 * at(h) - 8 * at(-h) + at(-2 * h)) / (12 * h);
    MatrixXd Had(n, kChunk), Hba(n, kChunk);
    for (int i = 0; i < n; ++i)
      for (int a = 0; a < kChunk; ++a) {
        Had(i, a) = a2(i).derivatives()(a).derivatives()(b);
        Hba(i, a) = a2(i).derivatives()(b).derivatives()(a);
      }
    worst = std::max(worst, relErr(Had, Hfd));
    sym = std::max(sym, relErr(Had, Hba));
  }
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < kChunk; ++a)
      first = std::max(first, std::abs(a2(i).derivatives()(a).value() - G0(i, a)) /
                                  (G0.cwiseAbs().maxCoeff()));
  std::printf("  Dual2 second derivatives vs FD of Dual: %.2e (symmetry %.1e, first order %.1e)\n",
              worst, sym, first);
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(sym, 1e-9);  // rounding, amplified by cond(M)
  EXPECT_LT(first, 1e-14);
}

INSTANTIATE_TEST_SUITE_P(Skeleton, AutoDiffModels, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "SplineKnees" : "HingeKnees"; });

}  // namespace
}  // namespace dynopt::bodies::test
