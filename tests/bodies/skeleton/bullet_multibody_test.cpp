/// Cross-check against Bullet's btMultiBody (independent ABA implementation).
#include "bodies/skeleton/bullet_multibody.hpp"

#include <gtest/gtest.h>

#include "tests/bodies/skeleton/skeleton_test_utils.hpp"
#include "engine/core/error.hpp"

#if defined(DYNOPT_WITH_BULLET) && DYNOPT_WITH_BULLET

namespace dynopt::bodies::test {
namespace {

TEST(BulletMultiBody, GaitModelAccelerationsTorquesAndPosesAgree) {
  const SkeletonModel m = makeGaitModel();  // non-diagonal inertias, offset joint frames
  const int n = m.numCoordinates();
  ASSERT_EQ(n, 23);
  BulletMultiBody bullet(m);
  EXPECT_EQ(bullet.numLinks(), 6 + 2 * (3 + 4) + 3);
  SkeletonWorkspace<double> ws(m);
  std::mt19937 rng(2024);
  double err_qdd = 0, err_tau = 0, err_pose = 0, max_qdd = 0, err_comp = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const State s = randomState(m, rng);
    VectorXd qdd_bt(n), qdd(n), tau(n);
    bullet.forwardDynamics(s.q, s.qd, s.tau, qdd_bt);
    forwardDynamics(m, ws, s.q, s.qd, s.tau, qdd);
    err_qdd = std::max(err_qdd, relErr(qdd, qdd_bt));
    max_qdd = std::max(max_qdd, qdd_bt.cwiseAbs().maxCoeff());
    // component-wise, so that the light toes cannot hide errors elsewhere
    for (int i = 0; i < n; ++i)
      err_comp = std::max(err_comp, std::abs(qdd(i) - qdd_bt(i)) / std::max(1.0, std::abs(qdd_bt(i))));
    // inverse dynamics of Bullet's accelerations reproduces the applied torques
    inverseDynamics(m, ws, s.q, s.qd, qdd_bt, tau);
    err_tau = std::max(err_tau, relErr(tau, s.tau));
    for (int b = 0; b < m.numBodies(); ++b) {
      Eigen::Matrix3d R;
      Eigen::Vector3d p;
      bullet.bodyPose(b, R, p);
      err_pose = std::max({err_pose, (R - ws.R_WB[b]).cwiseAbs().maxCoeff(),
                           (p - ws.p_WB[b]).cwiseAbs().maxCoeff()});
    }
  }
  std::printf("  Bullet: qdd rel %.2e (max |qdd| %.0f; per component %.2e), tau rel %.2e, pose %.2e\n",
              err_qdd, max_qdd, err_comp, err_tau, err_pose);
  EXPECT_LT(err_qdd, 1e-8);
  EXPECT_LT(err_comp, 1e-8);
  EXPECT_LT(err_tau, 1e-8);
  EXPECT_LT(err_pose, 1e-12);
}

TEST(BulletMultiBody, DiagonalInertiaAndWeldsToo) {
  // diagonal inertias, plain frames, plus a welded head on the torso and a slider
  SkeletonBuilder b;
  const JointSpec root = JointSpec::free("root", {"x", "y", "z", "a", "bb", "c"});
  const int r = b.addBody({"base", 5.0, Eigen::Vector3d(0.0, 0.1, 0.0), Eigen::Vector3d(0.1, 0.2, 0.15).asDiagonal()}, -1, root);
  const int s = b.addBody({"sled", 1.0, Eigen::Vector3d(0.05, 0, 0), Eigen::Vector3d(0.01, 0.02, 0.01).asDiagonal()}, r,
                          JointSpec::slider("sl", "d", Eigen::Vector3d(1, 2, 0))
                              .setParentFrame(RigidTransform::fromXYZ(Eigen::Vector3d(0.2, 0, 0.1), Eigen::Vector3d(0, 0.3, 0))));
  b.addBody({"head", 2.0, Eigen::Vector3d(0.0, 0.1, 0.02), Eigen::Vector3d(0.02, 0.01, 0.02).asDiagonal()}, s,
            JointSpec::weld("w").setParentFrame(RigidTransform::fromXYZ(Eigen::Vector3d(0.3, 0.1, 0), Eigen::Vector3d(0, 0.2, 0))));
  b.addBody({"arm", 1.0, Eigen::Vector3d(0.0, -0.2, 0.0), Eigen::Vector3d(0.02, 0.003, 0.02).asDiagonal()}, r,
            JointSpec::universal("u", {"u1", "u2"}, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1)));
  const SkeletonModel m = b.build();
  BulletMultiBody bullet(m);
  SkeletonWorkspace<double> ws(m);
  std::mt19937 rng(4);
  for (int t = 0; t < 20; ++t) {
    const State st = randomState(m, rng);
    VectorXd a_bt(m.numCoordinates()), a(m.numCoordinates());
    bullet.forwardDynamics(st.q, st.qd, st.tau, a_bt);
    forwardDynamics(m, ws, st.q, st.qd, st.tau, a);
    EXPECT_LT(relErr(a, a_bt), 1e-9);
  }
}

TEST(BulletMultiBody, RejectsSplineJoints) {
  EXPECT_THROW(BulletMultiBody(makeGaitModel({.spline_knees = true})), InputError);
}

}  // namespace
}  // namespace dynopt::bodies::test

#endif
