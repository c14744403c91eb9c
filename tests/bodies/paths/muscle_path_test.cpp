// Tests of the exact muscle path geometry (bodies/paths/muscle_path.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "bodies/paths/muscle_path.hpp"
#include "bodies/skeleton/skeleton_algorithms.hpp"
#include "engine/core/error.hpp"
#include "tests/support/example_models.hpp"

namespace dynopt::bodies {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

/// Two links hanging from ground: "thigh" hinged at the origin (q0, about z), "shank" hinged
/// at (0, -0.4, 0) of the thigh (q1, about z).
SkeletonModel twoLinks() {
  SkeletonBuilder b;
  BodySpec thigh{"thigh", 5.0, Vector3d(0, -0.2, 0), Eigen::Matrix3d::Identity() * 0.1};
  BodySpec shank{"shank", 3.0, Vector3d(0, -0.2, 0), Eigen::Matrix3d::Identity() * 0.05};
  JointSpec hip = JointSpec::hinge("hip", "q0", Vector3d::UnitZ());
  hip.coordinates[0].min_value = -2.0;
  hip.coordinates[0].max_value = 2.0;
  JointSpec knee = JointSpec::hinge("knee", "q1", Vector3d::UnitZ());
  knee.coordinates[0].min_value = -2.0;
  knee.coordinates[0].max_value = 0.2;
  knee.setParentFrame(RigidTransform::fromTranslation(Vector3d(0, -0.4, 0)));
  b.addBody(thigh, -1, hip);
  b.addBody(shank, "thigh", knee);
  return b.build();
}

Eigen::Matrix3d rotZ(double a) {
  return Eigen::AngleAxisd(a, Vector3d::UnitZ()).toRotationMatrix();
}

PathPointSpec fixedPoint(const std::string& body, const Vector3d& p) {
  PathPointSpec s;
  s.body = body;
  s.location = p;
  return s;
}

double lengthAt(const SkeletonModel& m, const MusclePath& path, const VectorXd& q) {
  SkeletonWorkspace<double> ws(m);
  return path.lengthAt(m, ws, q);
}

TEST(MusclePath, TwoPointLengthMatchesHandCalculation) {
  const SkeletonModel m = twoLinks();
  const Vector3d a(0.05, -0.1, 0.01), b(0.03, -0.12, -0.02);
  const MusclePath path(m, {fixedPoint("thigh", a), fixedPoint("shank", b)}, "test");
  EXPECT_EQ(path.spannedCoordinates(), std::vector<int>({1}));  // only the knee
  for (double q1 : {-1.7, -0.6, 0.0, 0.15}) {
    VectorXd q(2);
    q << 0.37, q1;
    // in the thigh frame: p_a = a, p_b = (0, -0.4, 0) + Rz(q1) b
    const Vector3d pb = Vector3d(0, -0.4, 0) + rotZ(q1) * b;
    EXPECT_NEAR(lengthAt(m, path, q), (pb - a).norm(), 1e-14);
  }
}

TEST(MusclePath, LengtheningSpeedAndMomentArmsMatchFiniteDifferences) {
  const SkeletonModel m = twoLinks();
  const MusclePath path(m,
                        {fixedPoint("thigh", Vector3d(0.05, -0.1, 0.01)),
                         fixedPoint("thigh", Vector3d(0.04, -0.38, 0.0)),
                         fixedPoint("shank", Vector3d(0.03, -0.12, -0.02))},
                        "three");
  SkeletonWorkspace<double> ws(m);
  VectorXd q(2), qd(2);
  q << 0.3, -0.8;
  qd << 1.3, -2.1;
  forwardKinematics<double>(m, ws, q, qd);
  const double speed = path.lengtheningSpeed<double>(ws, q, qd);
  const double h = 1e-6;
  const double fd = (lengthAt(m, path, q + h * qd) - lengthAt(m, path, q - h * qd)) / (2 * h);
  EXPECT_NEAR(speed, fd, 1e-8);
  VectorXd r(2);
  path.momentArms<double>(m, ws, q, r);
  for (int j = 0; j < 2; ++j) {
    VectorXd e = VectorXd::Zero(2);
    e(j) = h;
    const double d = (lengthAt(m, path, q + e) - lengthAt(m, path, q - e)) / (2 * h);
    EXPECT_NEAR(r(j), -d, 1e-8) << j;
  }
  EXPECT_NEAR(r(0), 0.0, 1e-12);  // rigid motion of the whole path
}

TEST(MusclePath, ConditionalPointSwitchesWithItsCoordinate) {
  const SkeletonModel m = twoLinks();
  PathPointSpec via = fixedPoint("thigh", Vector3d(0.06, -0.39, 0.0));
  via.conditional = true;
  via.coordinate = "q1";
  via.range_min = -2.0;
  via.range_max = -1.0;  // present only in deep flexion
  const Vector3d a(0.05, -0.1, 0.0), b(0.04, -0.1, 0.0);
  const MusclePath path(m, {fixedPoint("thigh", a), via, fixedPoint("shank", b)}, "cond");
  ASSERT_EQ(path.switches().size(), 2u);
  for (double q1 : {-1.5, -1.0, -0.999, 0.0}) {
    VectorXd q(2);
    q << 0.0, q1;
    const Vector3d pb = Vector3d(0, -0.4, 0) + rotZ(q1) * b;
    const bool active = q1 <= -1.0;
    EXPECT_EQ(path.isActive(1, q), active);
    const double expect = active ? (via.location - a).norm() + (pb - via.location).norm()
                                 : (pb - a).norm();
    EXPECT_NEAR(lengthAt(m, path, q), expect, 1e-14) << q1;
  }
}

TEST(MusclePath, MovingPointFollowsItsSplinesAndAddsToTheSpeed) {
  const SkeletonModel m = twoLinks();
  PathPointSpec mp = fixedPoint("shank", Vector3d(0.0, -0.05, 0.002));
  mp.moving = true;
  mp.coordinate = "q1";
  mp.moving_location[0] = NaturalCubicSpline({-2.0, -1.0, 0.0, 0.5}, {0.01, 0.03, 0.05, 0.045});
  mp.moving_location[1] = NaturalCubicSpline({-2.0, 0.0, 0.5}, {-0.04, -0.05, -0.06});
  const Vector3d a(0.05, -0.1, 0.0);
  const MusclePath path(m, {fixedPoint("thigh", a), mp}, "moving");
  VectorXd q(2), qd(2);
  q << 0.2, -0.7;
  qd << 0.5, 3.0;
  const Vector3d loc((*mp.moving_location[0])(q(1)), (*mp.moving_location[1])(q(1)), 0.002);
  const Vector3d pb = Vector3d(0, -0.4, 0) + rotZ(q(1)) * loc;
  EXPECT_NEAR(lengthAt(m, path, q), (pb - a).norm(), 1e-14);
  SkeletonWorkspace<double> ws(m);
  forwardKinematics<double>(m, ws, q, qd);
  const double h = 1e-6;
  const double fd = (lengthAt(m, path, q + h * qd) - lengthAt(m, path, q - h * qd)) / (2 * h);
  EXPECT_NEAR(path.lengtheningSpeed<double>(ws, q, qd), fd, 1e-8);
  VectorXd r(2);
  path.momentArms<double>(m, ws, q, r);
  const Eigen::Vector2d e(0, h);
  EXPECT_NEAR(r(1), -(lengthAt(m, path, q + e) - lengthAt(m, path, q - e)) / (2 * h), 1e-8);
}

TEST(MusclePath, DualDerivativesMatchFiniteDifferences) {
  const SkeletonModel m = makeGaitModel({.spline_knees = true});
  // a rect_fem-like path: pelvis -> femur -> tibia moving insertion
  PathPointSpec ins = fixedPoint("tibia_r", Vector3d(0.06, 0.02, 0.0014));
  ins.moving = true;
  ins.coordinate = "knee_angle_r";
  ins.moving_location[0] = NaturalCubicSpline({-2.0944, -1.0472, 0.0, 0.174533},
                                              {0.0155805, 0.0365695, 0.0617576, 0.0733035});
  const MusclePath path(m,
                        {fixedPoint("pelvis", Vector3d(-0.0295, -0.0311, 0.0968)),
                         fixedPoint("femur_r", Vector3d(0.0334, -0.403, 0.0019)), ins},
                        "rf");
  EXPECT_EQ(path.spannedCoordinates().size(), 4u);  // hip 3 + knee
  const int n = m.numCoordinates();
  VectorXd q = m.defaultCoordinates();
  q(m.coordinateIndex("hip_flexion_r")) = 0.4;
  q(m.coordinateIndex("hip_adduction_r")) = -0.1;
  q(m.coordinateIndex("hip_rotation_r")) = 0.2;
  q(m.coordinateIndex("knee_angle_r")) = -0.9;
  q(m.coordinateIndex("pelvis_tilt")) = 0.15;
  const std::vector<int>& sp = path.spannedCoordinates();
  VectorX<Dual> qa(n);
  for (int j = 0; j < n; ++j) {
    qa(j) = Dual(q(j));
    for (int k = 0; k < 4; ++k) qa(j).derivatives()(k) = j == sp[k] ? 1.0 : 0.0;
  }
  SkeletonWorkspace<Dual> wa(m);
  forwardKinematics<Dual>(m, wa, qa);
  const Dual L = path.length<Dual>(wa, qa);
  SkeletonWorkspace<double> ws(m);
  EXPECT_NEAR(L.value(), path.lengthAt(m, ws, q), 1e-15);
  const double h = 1e-6;
  for (int k = 0; k < 4; ++k) {
    VectorXd e = VectorXd::Zero(n);
    e(sp[k]) = h;
    const double fd = (path.lengthAt(m, ws, q + e) - path.lengthAt(m, ws, q - e)) / (2 * h);
    EXPECT_LE(std::abs(L.derivatives()(k) - fd), 1e-6 * std::max(1.0, std::abs(fd))) << k;
  }
  // moment arms from the Dual gradient and from the Jacobian formula agree
  forwardKinematics<double>(m, ws, q);
  VectorXd r(n);
  path.momentArms<double>(m, ws, q, r);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(r(sp[k]), -L.derivatives()(k), 1e-12);
  // Dual2: second derivative d2L/dq_knee^2 against FD of the first derivative
  VectorX<Dual2> q2(n);
  const int kn = sp[3];
  for (int j = 0; j < n; ++j) {
    Dual v(q(j));
    v.derivatives().setZero();
    if (j == kn) v.derivatives()(0) = 1.0;
    q2(j) = Dual2(v);
    q2(j).derivatives().setConstant(Dual(0.0));
    for (int k = 0; k < kChunk; ++k) q2(j).derivatives()(k).derivatives().setZero();
    if (j == kn) q2(j).derivatives()(0) = Dual(1.0);
  }
  SkeletonWorkspace<Dual2> w2(m);
  forwardKinematics<Dual2>(m, w2, q2);
  const Dual2 L2 = path.length<Dual2>(w2, q2);
  const double d2 = L2.derivatives()(0).derivatives()(0);
  VectorXd e = VectorXd::Zero(n);
  e(kn) = 1e-5;
  const auto dL = [&](const VectorXd& x) {
    VectorXd rr(n);
    forwardKinematics<double>(m, ws, x);
    path.momentArms<double>(m, ws, x, rr);
    return -rr(kn);
  };
  const double fd2 = (dL(q + e) - dL(q - e)) / 2e-5;
  EXPECT_LE(std::abs(d2 - fd2), 1e-6 * std::max(1.0, std::abs(fd2)));
}

TEST(MusclePath, SpannedCoordinatesFollowTheTreePath) {
  const SkeletonModel m = makeGaitModel();
  const MusclePath hip(m, {fixedPoint("pelvis", Vector3d::Zero()),
                           fixedPoint("femur_r", Vector3d(0, -0.1, 0))});
  std::vector<std::string> names;
  for (int j : hip.spannedCoordinates()) names.push_back(m.coordinate(j).name);
  EXPECT_EQ(names, (std::vector<std::string>{"hip_flexion_r", "hip_adduction_r",
                                             "hip_rotation_r"}));
  const MusclePath calf(m, {fixedPoint("femur_r", Vector3d(0, -0.4, 0)),
                            fixedPoint("calcn_r", Vector3d::Zero())});
  names.clear();
  for (int j : calf.spannedCoordinates()) names.push_back(m.coordinate(j).name);
  EXPECT_EQ(names, (std::vector<std::string>{"knee_angle_r", "ankle_angle_r",
                                             "subtalar_angle_r"}));
  const MusclePath trunk(m, {fixedPoint("pelvis", Vector3d::Zero()),
                             fixedPoint("torso", Vector3d(0, 0.2, 0))});
  EXPECT_EQ(trunk.spannedCoordinates().size(), 3u);
}

TEST(MusclePath, RejectsBadInput) {
  const SkeletonModel m = twoLinks();
  EXPECT_THROW(MusclePath(m, {fixedPoint("thigh", Vector3d::Zero())}), InputError);
  EXPECT_THROW(MusclePath(m, {fixedPoint("thigh", Vector3d::Zero()),
                              fixedPoint("shnak", Vector3d::Zero())}),
               InputError);
  PathPointSpec c = fixedPoint("shank", Vector3d::Zero());
  c.conditional = true;
  c.coordinate = "q1";
  c.range_min = -1;
  c.range_max = 0;
  EXPECT_THROW(MusclePath(m, {fixedPoint("thigh", Vector3d::Zero()), c}), InputError);
}

}  // namespace
}  // namespace dynopt::bodies
