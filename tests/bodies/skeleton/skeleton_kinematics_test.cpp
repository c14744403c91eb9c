/// Forward kinematics, point velocities and Jacobians, centre of mass.
#include <gtest/gtest.h>

#include <numbers>

#include "tests/bodies/skeleton/skeleton_test_utils.hpp"

namespace dynopt::bodies::test {
namespace {

/// Pose of body b by composing the joint transforms explicitly (independent of the recursion).
RigidTransform referencePose(const SkeletonModel& m, int b, const VectorXd& q) {
  const SkeletonModel::Body& B = m.body(b);
  RigidTransform X = B.parent < 0 ? RigidTransform::identity() : referencePose(m, B.parent, q);
  X = X * B.joint.parent_frame;
  for (const TransformAxis& a : B.joint.axes) {
    double th, d, dd;
    const double qj = a.coordinate >= 0 ? q(B.first_coordinate + a.coordinate) : 0.0;
    a.function.evaluate(qj, th, d, dd);
    if (a.motion == TransformAxis::Motion::Rotation)
      X = X * RigidTransform::fromRotation(Eigen::AngleAxisd(th, a.axis.normalized()).toRotationMatrix());
    else
      X = X * RigidTransform::fromTranslation(th * a.axis.normalized());
  }
  return X * B.joint.child_frame.inverse();
}

TEST(SkeletonKinematics, PosesMatchExplicitComposition) {
  for (bool spline : {false, true}) {
    const SkeletonModel m = makeGaitModel({.spline_knees = spline});
    SkeletonWorkspace<double> ws(m);
    std::mt19937 rng(17);
    for (int t = 0; t < 10; ++t) {
      const State s = randomState(m, rng);
      forwardKinematics(m, ws, s.q);
      for (int b = 0; b < m.numBodies(); ++b) {
        const RigidTransform X = referencePose(m, b, s.q);
        EXPECT_LT((X.rotation - ws.R_WB[b]).cwiseAbs().maxCoeff(), 1e-14);
        EXPECT_LT((X.translation - ws.p_WB[b]).cwiseAbs().maxCoeff(), 1e-14);
      }
    }
  }
}

TEST(SkeletonKinematics, ZeroPoseOfGaitModelIsStanding) {
  const SkeletonModel m = makeGaitModel({.spline_knees = true, .non_diagonal_inertia = false,
                                          .offset_frames = false});
  SkeletonWorkspace<double> ws(m);
  forwardKinematics(m, ws, m.defaultCoordinates());
  const Eigen::Vector3d heel = pointPosition(ws, m.bodyIndex("calcn_r"), Eigen::Vector3d::Zero());
  // models.md: with q = 0 and pelvis_ty = 0.95 the calcaneus origin is about 0.016 m up
  EXPECT_NEAR(heel.y(), 0.016, 0.01);
  EXPECT_NEAR(heel.z(), 0.0835 + 0.00792, 1e-3);
}

/// Point velocity = d/dt of its position along q(t) = q0 + t qd, checked on the spline knee
/// (tibia translating along splines of knee angle) and every other body.
TEST(SkeletonKinematics, PointVelocityIsTimeDerivativeOfPosition) {
  const SkeletonModel m = makeGaitModel({.spline_knees = true});
  SkeletonWorkspace<double> ws(m);
  std::mt19937 rng(23);
  const Eigen::Vector3d p_B(0.03, -0.2, 0.01);
  double worst = 0;
  for (int t = 0; t < 20; ++t) {
    State s = randomState(m, rng);
    // knee angle across the whole spline range, including the flexed knots
    s.q(m.coordinateIndex("knee_angle_r")) = -2.0 + 0.1 * t;
    for (int b = 0; b < m.numBodies(); ++b) {
      forwardKinematics(m, ws, s.q, s.qd);
      const Eigen::Vector3d v = pointVelocity(ws, b, p_B);
      MatrixXd Jp(3, m.numCoordinates());
      pointJacobian(m, ws, b, p_B, Jp);
      EXPECT_LT((Jp * s.qd - v).norm(), 1e-13 * (1 + v.norm()));
      const double h = 1e-6;
      forwardKinematics(m, ws, VectorXd(s.q + h * s.qd));
      const Eigen::Vector3d pp = pointPosition(ws, b, p_B);
      forwardKinematics(m, ws, VectorXd(s.q - h * s.qd));
      const Eigen::Vector3d pm = pointPosition(ws, b, p_B);
      const Eigen::Vector3d fd = (pp - pm) / (2 * h);
      worst = std::max(worst, (fd - v).norm() / (1.0 + v.norm()));
    }
  }
  std::printf("  point velocity vs FD of position: %.2e\n", worst);
  EXPECT_LT(worst, 1e-8);
}

TEST(SkeletonKinematics, TibiaFollowsKneeSplines) {
  const SkeletonModel m = makeGaitModel({.spline_knees = true, .non_diagonal_inertia = false,
                                          .offset_frames = false});
  SkeletonWorkspace<double> ws(m);
  VectorXd q = VectorXd::Zero(m.numCoordinates());
  const int knee = m.coordinateIndex("knee_angle_l");
  const int femur = m.bodyIndex("femur_l"), tibia = m.bodyIndex("tibia_l");
  const NaturalCubicSpline& sx = m.body(tibia).joint.axes[0].function.spline;
  const NaturalCubicSpline& sy = m.body(tibia).joint.axes[1].function.spline;
  for (double a : {-2.0944, -1.3, -0.6, 0.0, 0.15}) {
    q(knee) = a;
    forwardKinematics(m, ws, q);
    const Eigen::Vector3d rel = ws.R_WB[femur].transpose() * (ws.p_WB[tibia] - ws.p_WB[femur]);
    EXPECT_NEAR(rel.x(), sx(a), 1e-15);
    EXPECT_NEAR(rel.y(), sy(a), 1e-15);
    EXPECT_NEAR(rel.z(), 0.0, 1e-15);
  }
  q(knee) = -2.0944;
  forwardKinematics(m, ws, q);
  EXPECT_NEAR((ws.p_WB[tibia] - ws.p_WB[femur]).norm(), std::hypot(-0.0032, -0.4226), 1e-12);
}

TEST(SkeletonKinematics, CentreOfMassPositionAndVelocity) {
  const SkeletonModel m = makeGaitModel({.spline_knees = true});
  SkeletonWorkspace<double> ws(m);
  std::mt19937 rng(29);
  const State s = randomState(m, rng);
  forwardKinematics(m, ws, s.q, s.qd);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int b = 0; b < m.numBodies(); ++b)
    c += m.body(b).spec.mass * pointPosition(ws, b, m.body(b).spec.com);
  c /= m.totalMass();
  EXPECT_LT((centerOfMassPosition(m, ws) - c).norm(), 1e-15);
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int b = 0; b < m.numBodies(); ++b)
    v += m.body(b).spec.mass * pointVelocity(ws, b, m.body(b).spec.com);
  v /= m.totalMass();
  EXPECT_LT((centerOfMassVelocity(m, ws) - v).norm(), 1e-13);
  const double h = 1e-6;
  forwardKinematics(m, ws, VectorXd(s.q + h * s.qd));
  const Eigen::Vector3d cp = centerOfMassPosition(m, ws);
  forwardKinematics(m, ws, VectorXd(s.q - h * s.qd));
  EXPECT_LT(((cp - centerOfMassPosition(m, ws)) / (2 * h) - v).norm(), 1e-8);
}

}  // namespace
}  // namespace dynopt::bodies::test
