/// Consistency of RNEA, CRBA and forward dynamics; Lagrangian reference; welds; energy.
#include <gtest/gtest.h>

#include <numbers>

#include "tests/bodies/skeleton/skeleton_test_utils.hpp"
#include "engine/core/error.hpp"

namespace dynopt::bodies::test {
namespace {

class GaitModels : public ::testing::TestWithParam<bool> {
 protected:
  SkeletonModel model_ = makeGaitModel({.spline_knees = GetParam()});
};

TEST_P(GaitModels, RneaCrbaAndForwardDynamicsAgree) {
  const SkeletonModel& m = model_;
  const int n = m.numCoordinates();
  SkeletonWorkspace<double> ws(m);
  std::mt19937 rng(7);
  double err_tau = 0, err_fd = 0, err_ldlt = 0, err_col = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const State s = randomState(m, rng);
    MatrixXd M(n, n);
    VectorXd h(n), qdd(n), tau(n);
    massMatrix(m, ws, s.q, M);
    EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
    biasForces(m, ws, s.q, s.qd, h);
    forwardDynamics(m, ws, s.q, s.qd, s.tau, qdd);
    {  // the overload at the kinematics already in the workspace gives the same qdd
      SkeletonWorkspace<double> ws2(m);
      VectorXd qdd2(n);
      forwardKinematics(m, ws2, s.q, s.qd);
      forwardDynamics(m, ws2, s.tau, qdd2);
      EXPECT_EQ(qdd2, qdd);
    }
    inverseDynamics(m, ws, s.q, s.qd, qdd, tau);
    err_tau = std::max(err_tau, relErr(tau, s.tau));          // ID(FD(tau)) = tau
    err_fd = std::max(err_fd, relErr(M * qdd + h, s.tau));     // M qdd + h = tau
    const VectorXd qdd_dense = M.ldlt().solve(s.tau - h);       // dense LDLT reference
    err_ldlt = std::max(err_ldlt, relErr(qdd, qdd_dense));
    // mass-matrix columns from RNEA differences: ID(e_k) - ID(0) = M e_k
    VectorXd t0(n), t1(n);
    const VectorXd zero = VectorXd::Zero(n);
    inverseDynamics(m, ws, s.q, s.qd, zero, t0);
    for (int k = 0; k < n; k += 5) {
      inverseDynamics(m, ws, s.q, s.qd, VectorXd::Unit(n, k), t1);
      err_col = std::max(err_col, relErr(t1 - t0, M.col(k)));
    }
  }
  RecordProperty("max_rel_err_id_of_fd", std::to_string(err_tau));
  std::printf("  ID(FD) %.2e  M qdd + h %.2e  LTDL vs dense LDLT %.2e  RNEA columns %.2e\n",
              err_tau, err_fd, err_ldlt, err_col);
  EXPECT_LT(err_tau, 1e-11);
  EXPECT_LT(err_fd, 1e-11);
  EXPECT_LT(err_ldlt, 1e-11);
  EXPECT_LT(err_col, 1e-11);
}

TEST_P(GaitModels, RneaMatchesLagrangesEquations) {
  const SkeletonModel& m = model_;
  const int n = m.numCoordinates();
  SkeletonWorkspace<double> ws(m);
  std::mt19937 rng(11);
  double err = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const State s = randomState(m, rng);
    const VectorXd qdd = s.tau / 10.0;
    VectorXd tau(n);
    inverseDynamics(m, ws, s.q, s.qd, qdd, tau);
    err = std::max(err, relErr(tau, lagrangianTorque(m, s.q, s.qd, qdd)));
  }
  std::printf("  RNEA vs Lagrange: %.2e\n", err);
  EXPECT_LT(err, 1e-10);
}

TEST_P(GaitModels, KineticEnergyIsHalfQdMQd) {
  const SkeletonModel& m = model_;
  const int n = m.numCoordinates();
  SkeletonWorkspace<double> ws(m);
  std::mt19937 rng(3);
  const State s = randomState(m, rng);
  MatrixXd M(n, n);
  massMatrix(m, ws, s.q, M);
  forwardKinematics(m, ws, s.q, s.qd);
  EXPECT_NEAR(kineticEnergy(m, ws), 0.5 * s.qd.dot(M * s.qd), 1e-12 * s.qd.dot(M * s.qd));
}

TEST_P(GaitModels, GravityAndFreeFall) {
  const SkeletonModel& m = model_;
  const int n = m.numCoordinates();
  SkeletonWorkspace<double> ws(m);
  std::mt19937 rng(5);
  const State s = randomState(m, rng);
  // With zero speeds and tau = 0 the floating model falls freely: COM acceleration = g.
  VectorXd qdd(n), zero = VectorXd::Zero(n);
  forwardDynamics(m, ws, s.q, zero, zero, qdd);
  // COM acceleration = d/dt(J_com qd) = J_com qdd at qd = 0; J_com by finite differences
  const double h = 1e-6;
  forwardKinematics(m, ws, VectorXd(s.q + h * qdd));
  const Eigen::Vector3d cp = centerOfMassPosition(m, ws);
  forwardKinematics(m, ws, VectorXd(s.q - h * qdd));
  const Eigen::Vector3d cm = centerOfMassPosition(m, ws);
  EXPECT_LT(((cp - cm) / (2 * h) - m.gravity()).norm(), 1e-7);
  // Static: torques of gravity = dV/dq
  VectorXd tau(n);
  inverseDynamics(m, ws, s.q, zero, zero, tau);
  for (int j = 0; j < n; ++j) {
    VectorXd qp = s.q, qm = s.q;
    qp(j) += h;
    qm(j) -= h;
    forwardKinematics(m, ws, qp);
    const double vp = potentialEnergy(m, ws);
    forwardKinematics(m, ws, qm);
    const double vm = potentialEnergy(m, ws);
    EXPECT_NEAR(tau(j), (vp - vm) / (2 * h), 1e-6 * (1.0 + std::abs(tau(j)))) << m.coordinate(j).name;
  }
  // pelvis_ty gravity force = total weight
  EXPECT_NEAR(tau(m.coordinateIndex("pelvis_ty")), -m.totalMass() * m.gravity()(1), 1e-9);
  EXPECT_NEAR(m.totalMass(), 75.1646, 1e-12);
}

TEST_P(GaitModels, ExternalForcesEnterAsJacobianTranspose) {
  const SkeletonModel& m = model_;
  const int n = m.numCoordinates();
  SkeletonWorkspace<double> ws(m);
  std::mt19937 rng(9);
  const State s = randomState(m, rng);
  const int calcn = m.bodyIndex("calcn_r"), torso = m.bodyIndex("torso");
  const Eigen::Vector3d p_B(0.14, -0.01, 0.04), F(30, 700, -20), Tq(1.5, -2, 3);
  VectorXd qdd = s.tau / 7.0, tau0(n), tau1(n);
  inverseDynamics(m, ws, s.q, s.qd, qdd, tau0);
  const Eigen::Vector3d p_W = pointPosition(ws, calcn, p_B);
  BodyForces<double> ext(m);
  ext.addForceAtPoint(calcn, p_W, F);
  ext.addTorque(torso, Tq);
  inverseDynamics(m, ws, s.q, s.qd, qdd, tau1, &ext);
  VectorXd Q = VectorXd::Zero(n);
  generalizedForceFromPointForce(m, ws, calcn, p_W, F, Q);
  MatrixXd Jp(3, n);
  pointJacobian(m, ws, calcn, p_B, Jp);
  EXPECT_LT(relErr(Q, Jp.transpose() * F), 1e-13);
  // torque: J_omega^T Tq, with the angular Jacobian from finite differences of the orientation
  VectorXd Qt = VectorXd::Zero(n);
  const Eigen::Matrix3d R0 = ws.R_WB[torso];
  SkeletonWorkspace<double> w2(m);
  for (int j = 0; j < n; ++j) {
    const double h = 1e-7;
    VectorXd qp = s.q, qm = s.q;
    qp(j) += h;
    qm(j) -= h;
    forwardKinematics(m, w2, qp);
    const Eigen::Matrix3d Rp = w2.R_WB[torso];
    forwardKinematics(m, w2, qm);
    const Eigen::Matrix3d W = (Rp - w2.R_WB[torso]) / (2 * h) * R0.transpose();  // [w]x
    Qt(j) = Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0)).dot(Tq);
  }
  EXPECT_LT(relErr(tau0 - tau1, Q + Qt), 1e-7);
  // forward dynamics with the same forces
  VectorXd a1(n);
  forwardDynamics(m, ws, s.q, s.qd, tau1, a1, &ext);
  EXPECT_LT(relErr(a1, qdd), 1e-10);
}

INSTANTIATE_TEST_SUITE_P(Skeleton, GaitModels, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "SplineKnees" : "HingeKnees"; });

/// A welded child behaves as if its mass were merged into the parent.
TEST(SkeletonDynamics, WeldEqualsMergedBody) {
  const BodySpec a{"a", 2.0, Eigen::Vector3d(0.1, -0.2, 0.05),
                   Eigen::Vector3d(0.02, 0.03, 0.04).asDiagonal()};
  BodySpec c{"c", 1.5, Eigen::Vector3d(0.0, 0.1, 0.2), Eigen::Matrix3d::Zero()};
  c.inertia << 0.01, 0.002, 0.0, 0.002, 0.02, 0.001, 0.0, 0.001, 0.015;
  const RigidTransform X_AM = RigidTransform::fromXYZ(Eigen::Vector3d(0.3, -0.2, 0.5), Eigen::Vector3d(0.2, 0.1, -0.3));
  const RigidTransform X_CM = RigidTransform::fromXYZ(Eigen::Vector3d(-0.1, 0.4, 0.2), Eigen::Vector3d(0.05, 0.0, 0.1));
  const RigidTransform X_AC = X_AM * X_CM.inverse();
  const JointSpec root = JointSpec::free("root", {"x", "y", "z", "r1", "r2", "r3"});
  SkeletonBuilder b1;
  const int ia = b1.addBody(a, -1, root);
  b1.addBody(c, ia, JointSpec::weld("w").setParentFrame(X_AM).setChildFrame(X_CM));
  const SkeletonModel m1 = b1.build();
  // merged body
  BodySpec ab{"ab", a.mass + c.mass, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()};
  const Eigen::Vector3d cc = X_AC * c.com;
  ab.com = (a.mass * a.com + c.mass * cc) / ab.mass;
  const auto shift = [](double m, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  ab.inertia = a.inertia + shift(a.mass, a.com - ab.com) +
               X_AC.rotation * c.inertia * X_AC.rotation.transpose() + shift(c.mass, cc - ab.com);
  SkeletonBuilder b2;
  b2.addBody(ab, -1, root);
  const SkeletonModel m2 = b2.build();
  SkeletonWorkspace<double> w1(m1), w2(m2);
  std::mt19937 rng(1);
  const State s = randomState(m1, rng);
  VectorXd a1(6), a2(6);
  forwardDynamics(m1, w1, s.q, s.qd, s.tau, a1);
  forwardDynamics(m2, w2, s.q, s.qd, s.tau, a2);
  EXPECT_LT(relErr(a1, a2), 1e-12);
  EXPECT_NEAR(kineticEnergy(m1, w1), kineticEnergy(m2, w2), 1e-12);
}

/// A single pendulum (hinge about z, point-like mass) against its closed form.
TEST(SkeletonDynamics, PendulumClosedForm) {
  SkeletonBuilder b;
  const double mass = 2.0, l = 0.7, I0 = 0.01;
  b.addBody({"bob", mass, Eigen::Vector3d(0, -l, 0), I0 * Eigen::Matrix3d::Identity()}, -1,
            JointSpec::hinge("pin", "theta"));
  const SkeletonModel m = b.build();
  SkeletonWorkspace<double> ws(m);
  const double th = 0.4, thd = 1.3, tq = 0.8, g = 9.80665;
  VectorXd qdd(1);
  forwardDynamics(m, ws, VectorXd::Constant(1, th), VectorXd::Constant(1, thd), VectorXd::Constant(1, tq), qdd);
  EXPECT_NEAR(qdd(0), (tq - mass * g * l * std::sin(th)) / (I0 + mass * l * l), 1e-13);
}

/// Linear and constant axis functions: theta = a q + b, and constant offsets.
TEST(SkeletonDynamics, LinearAndConstantFunctionsMatchLagrange) {
  SkeletonBuilder b;
  JointSpec j = JointSpec::custom(
      "j", {Coordinate{"u", -1, 1, 0}, Coordinate{"v", -1, 1, 0}},
      {TransformAxis::translation(Eigen::Vector3d(1, 1, 0), 0, AxisFunction::linear(0.5, 0.1)),
       TransformAxis::rotation(Eigen::Vector3d::UnitX(), -1, AxisFunction::constant(0.3)),
       TransformAxis::rotation(Eigen::Vector3d(0, 0.6, 0.8), 1, AxisFunction::linear(-2.0, 0.2)),
       TransformAxis::rotation(Eigen::Vector3d::UnitZ(), 0)});
  BodySpec body{"b", 3.0, Eigen::Vector3d(0.1, 0.4, -0.2), Eigen::Matrix3d::Zero()};
  body.inertia << 0.05, 0.01, 0.0, 0.01, 0.04, -0.005, 0.0, -0.005, 0.03;
  const int b0 = b.addBody(body, -1, j);
  b.addBody({"c", 1.0, Eigen::Vector3d(0, -0.3, 0), 0.01 * Eigen::Matrix3d::Identity()}, b0,
            JointSpec::universal("uj", {"w1", "w2"}, Eigen::Vector3d(1, 0, 1), Eigen::Vector3d::UnitY())
                .setParentFrame(RigidTransform::fromTranslation(Eigen::Vector3d(0, -0.5, 0))));
  const SkeletonModel m = b.build();
  SkeletonWorkspace<double> ws(m);
  std::mt19937 rng(2);
  for (int t = 0; t < 5; ++t) {
    const State s = randomState(m, rng);
    VectorXd tau(4);
    inverseDynamics(m, ws, s.q, s.qd, s.tau, tau);
    EXPECT_LT(relErr(tau, lagrangianTorque(m, s.q, s.qd, s.tau)), 1e-11);
  }
}

TEST(SkeletonModelValidation, RejectsBadInput) {
  const BodySpec ok{"b", 1.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity() * 0.1};
  {
    SkeletonBuilder b;
    BodySpec bad = ok;
    bad.inertia(0, 1) = 0.05;  // not symmetric
    b.addBody(bad, -1, JointSpec::hinge("h", "q"));
    EXPECT_THROW(b.build(), InputError);
  }
  {
    SkeletonBuilder b;
    b.addBody(ok, -1, JointSpec::hinge("h", "q"));
    b.addBody({"b2", 1.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()}, 0, JointSpec::hinge("h2", "q"));
    EXPECT_THROW(b.build(), InputError);  // duplicate coordinate name
  }
  {
    SkeletonBuilder b;
    EXPECT_THROW(b.addBody(ok, 3, JointSpec::weld("w")), InputError);
    EXPECT_THROW(b.addBody(ok, "nobody", JointSpec::weld("w")), InputError);
  }
  {
    SkeletonBuilder b;
    JointSpec j = JointSpec::hinge("h", "q");
    j.coordinates.push_back({"unused", -1, 1, 0});
    b.addBody(ok, -1, j);
    EXPECT_THROW(b.build(), InputError);
  }
  const SkeletonModel m = makeGaitModel();
  EXPECT_THROW(m.coordinateIndex("knee"), InputError);
  EXPECT_EQ(m.coordinateIndex("knee_angle_l"), m.coordinateIndex("hip_rotation_l") + 1);
  EXPECT_DOUBLE_EQ(m.defaultCoordinates()(m.coordinateIndex("pelvis_ty")), 0.95);
}

}  // namespace
}  // namespace dynopt::bodies::test
