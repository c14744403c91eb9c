#pragma once
/// \file skeleton_test_utils.hpp
/// Shared helpers of the skeleton tests: random states, error measures, AD seeding, and the
/// Lagrangian reference for inverse dynamics.
#include <random>

#include "bodies/skeleton/skeleton_algorithms.hpp"
#include "tests/support/example_models.hpp"

namespace dynopt::bodies::test {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct State {
  VectorXd q, qd, tau;
};

/// Random state inside moderate ranges: rotations +-0.6 rad (away from Euler singularities),
/// translations +-1 m (pelvis_ty in 0.5..1.5), knees in -1.5..0.1, speeds +-2, torques +-50.
inline State randomState(const SkeletonModel& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = m.numCoordinates();
  State s{VectorXd(n), VectorXd(n), VectorXd(n)};
  for (int j = 0; j < n; ++j) {
    const std::string& name = m.coordinate(j).name;
    double q = 0.6 * u(rng);
    if (name == "pelvis_tx" || name == "pelvis_tz") q = u(rng);
    if (name == "pelvis_ty") q = 1.0 + 0.5 * u(rng);
    if (name.rfind("knee_angle", 0) == 0) q = -0.7 + 0.8 * u(rng);
    s.q(j) = q;
    s.qd(j) = 2.0 * u(rng);
    s.tau(j) = 50.0 * u(rng);
  }
  return s;
}

/// max |a - b| / max |b|.
inline double relErr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const double den = b.cwiseAbs().maxCoeff();
  return (a - b).cwiseAbs().maxCoeff() / (den > 0 ? den : 1.0);
}

/// Dual vector of x with directions [c0, c0 + kChunk) of the stacked input seeded.
inline VectorX<Dual> seeded(const VectorXd& x, int offset, int c0) {
  VectorX<Dual> d(x.size());
  for (int i = 0; i < x.size(); ++i) {
    d(i) = Dual(x(i));
    const int k = offset + i - c0;
    if (k >= 0 && k < kChunk) d(i).derivatives()(k) = 1.0;
  }
  return d;
}

inline VectorXd values(const VectorX<Dual>& d) {
  VectorXd v(d.size());
  for (int i = 0; i < d.size(); ++i) v(i) = d(i).value();
  return v;
}

/// Inverse dynamics from Lagrange's equations,
/// tau = M qdd + Mdot qd - 1/2 d(qd^T M qd)/dq + dV/dq, with dM/dq and dV/dq by Dual AD of
/// the CRBA and the potential energy (independent of the RNEA recursion).
inline VectorXd lagrangianTorque(const SkeletonModel& m, const VectorXd& q, const VectorXd& qd,
                                 const VectorXd& qdd) {
  const int n = m.numCoordinates();
  SkeletonWorkspace<Dual> ws(m);
  MatrixX<Dual> Md(n, n);
  MatrixXd M(n, n), Mdot = MatrixXd::Zero(n, n);
  VectorXd dT = VectorXd::Zero(n), dV = VectorXd::Zero(n);
  for (int c0 = 0; c0 < n; c0 += kChunk) {
    const VectorX<Dual> qdual = seeded(q, 0, c0);
    massMatrix(m, ws, qdual, Md);
    const Dual V = potentialEnergy(m, ws);
    for (int k = 0; k < kChunk && c0 + k < n; ++k) {
      MatrixXd dM(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          dM(i, j) = Md(i, j).derivatives()(k);
          M(i, j) = Md(i, j).value();
        }
      Mdot += dM * qd(c0 + k);
      dT(c0 + k) = 0.5 * qd.dot(dM * qd);
      dV(c0 + k) = V.derivatives()(k);
    }
  }
  return M * qdd + Mdot * qd - dT + dV;
}

}  // namespace dynopt::bodies::test
