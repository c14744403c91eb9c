// Tests of the polynomial path surrogate and its fitting (bodies/paths/path_surrogate.hpp,
// path_fitting.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "bodies/paths/path_fitting.hpp"
#include "bodies/paths/path_surrogate.hpp"
#include "engine/core/error.hpp"
#include "tests/support/example_models.hpp"

namespace dynopt::bodies {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

PathPointSpec point(const std::string& body, const Vector3d& p) {
  PathPointSpec s;
  s.body = body;
  s.location = p;
  return s;
}

/// A gastrocnemius-like path over knee, ankle and subtalar with a conditional point behind the
/// condyles (Gait2354 med_gas geometry, models.md section 1.4).
MusclePath gastrocnemius(const SkeletonModel& m) {
  PathPointSpec via = point("femur_r", Vector3d(-0.03, -0.402, -0.0258));
  via.conditional = true;
  via.coordinate = "knee_angle_r";
  via.range_min = -0.785398;
  via.range_max = 0.174533;
  return MusclePath(m,
                    {point("femur_r", Vector3d(-0.019, -0.3929, -0.0235)), via,
                     point("calcn_r", Vector3d(0.0044, 0.031, -0.0053))},
                    "med_gas_r");
}

TEST(PathSurrogate, TermOrderIsGradedAndPrefixClosed) {
  EXPECT_EQ(numPolynomialTerms(3, 4), 35);
  EXPECT_EQ(numPolynomialTerms(4, 10), 1001);
  const auto e = polynomialExponents(2, 2);
  const std::vector<std::uint8_t> want = {0, 0, 1, 0, 0, 1, 2, 0, 1, 1, 0, 2};
  EXPECT_EQ(e, want);
  const auto e3 = polynomialExponents(3, 5), e2 = polynomialExponents(3, 3);
  EXPECT_TRUE(std::equal(e2.begin(), e2.end(), e3.begin()));
}

TEST(PathSurrogate, DerivativesAreExactlyConsistentWithLength) {
  PathSurrogateSpec s;
  s.muscle = "poly";
  s.coordinates = {"a", "b", "c"};
  s.center = {0.1, -0.5, 0.0};
  s.half_width = {1.5, 0.8, 2.0};
  s.degree = 5;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-0.05, 0.05);
  for (int t = 0; t < numPolynomialTerms(3, 5); ++t) s.coefficients.push_back(U(rng));
  const PathSurrogate p(s, std::vector<int>{0, 1, 2});
  VectorXd q(3), qd(3);
  q << 0.7, -0.9, 1.1;
  qd << 1.2, -0.4, 2.0;
  VectorXd r;
  p.momentArms<double>(q, r);
  const double h = 1e-6;
  for (int i = 0; i < 3; ++i) {
    VectorXd e = VectorXd::Zero(3);
    e(i) = h;
    const double fd = (p.length<double>(q + e) - p.length<double>(q - e)) / (2 * h);
    EXPECT_NEAR(r(i), -fd, 1e-6 * std::max(1.0, std::abs(fd))) << i;
  }
  EXPECT_NEAR(p.lengtheningSpeed<double>(q, qd), -r.dot(qd), 1e-15);
  // Dual: gradient = -moment arms; Dual2: Hessian symmetric and = FD of the gradient
  VectorX<Dual> qa(3);
  for (int i = 0; i < 3; ++i) {
    qa(i) = Dual(q(i));
    qa(i).derivatives()(i) = 1.0;
  }
  const Dual L = p.length<Dual>(qa);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(L.derivatives()(i), -r(i), 1e-13);
  VectorX<Dual> ra;
  p.momentArms<Dual>(qa, ra);
  VectorX<Dual2> q2(3);
  for (int i = 0; i < 3; ++i) {
    Dual v(q(i));
    v.derivatives()(i) = 1.0;
    q2(i) = Dual2(v);
    q2(i).derivatives()(i) = Dual(1.0);
  }
  const Dual2 L2 = p.length<Dual2>(q2);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(L2.derivatives()(i).derivatives()(j), -ra(i).derivatives()(j), 1e-12);
      VectorXd e = VectorXd::Zero(3);
      e(j) = h;
      VectorXd rp, rm;
      p.momentArms<double>(q + e, rp);
      p.momentArms<double>(q - e, rm);
      const double fd = -(rp(i) - rm(i)) / (2 * h);
      EXPECT_LE(std::abs(L2.derivatives()(i).derivatives()(j) - fd), 1e-6 * std::max(1.0, std::abs(fd)));
    }
}

TEST(PathSurrogate, NestedHessianMatchesTermByTermAndFiniteDifferences) {
  // lengthDerivatives (nested order, double) against the term-by-term Dual2 evaluation and
  // central differences of the gradient, for 1 to 4 spanned coordinates
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-0.05, 0.05);
  for (int ns = 1; ns <= 4; ++ns) {
    PathSurrogateSpec s;
    s.muscle = "poly" + std::to_string(ns);
    std::vector<int> idx;
    for (int i = 0; i < ns; ++i) {
      s.coordinates.push_back(std::string(1, static_cast<char>('a' + i)));
      s.center.push_back(0.2 * i - 0.1);
      s.half_width.push_back(0.7 + 0.3 * i);
      idx.push_back(i);
    }
    s.degree = 7 - ns;
    for (int t = 0; t < numPolynomialTerms(ns, s.degree); ++t) s.coefficients.push_back(U(rng));
    const PathSurrogate p(s, idx);
    double q[4] = {0.4, -0.3, 0.9, -0.6};
    double L, g[4], H[16];
    p.lengthDerivatives(q, L, g, H);
    VectorX<Dual2> q2(ns);
    for (int i = 0; i < ns; ++i) {
      Dual v(q[i]);
      v.derivatives()(i) = 1.0;
      q2(i) = Dual2(v);
      q2(i).derivatives()(i) = Dual(1.0);
    }
    const Dual2 L2 = p.length<Dual2>(q2);
    EXPECT_NEAR(L, L2.value().value(), 1e-14) << ns;
    const double h = 1e-6;
    for (int i = 0; i < ns; ++i) {
      EXPECT_NEAR(g[i], L2.value().derivatives()(i), 1e-13) << ns << " " << i;
      for (int j = 0; j < ns; ++j) {
        EXPECT_EQ(H[i * ns + j], H[j * ns + i]);
        EXPECT_NEAR(H[i * ns + j], L2.derivatives()(i).derivatives()(j), 1e-12) << ns;
        double qp[4], qm[4], Lp, Lm, gp[4], gm[4];
        std::copy(q, q + 4, qp);
        std::copy(q, q + 4, qm);
        qp[j] += h;
        qm[j] -= h;
        p.lengthDerivatives(qp, Lp, gp, nullptr);
        p.lengthDerivatives(qm, Lm, gm, nullptr);
        const double fd = (gp[i] - gm[i]) / (2 * h);
        EXPECT_LE(std::abs(H[i * ns + j] - fd), 1e-6 * std::max(1.0, std::abs(fd))) << ns;
        if (i == 0) {
          const double fdl = (Lp - Lm) / (2 * h);
          EXPECT_LE(std::abs(g[j] - fdl), 1e-6 * std::max(1.0, std::abs(fdl))) << ns;
        }
      }
    }
  }
}

TEST(PathSurrogate, SharedTablesGiveTheIndividualValuesExactly) {
  // lengthDerivativesShared over surrogates of several degrees on one box equals
  // lengthDerivatives of each, bit for bit, and its gradient matches central differences
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-0.05, 0.05);
  for (int ns = 1; ns <= 4; ++ns) {
    std::vector<PathSurrogate> sur;
    std::vector<int> idx;
    for (int i = 0; i < ns; ++i) idx.push_back(i);
    for (int d : {0, 3, 7, 2}) {
      PathSurrogateSpec s;
      s.muscle = "m" + std::to_string(d);
      for (int i = 0; i < ns; ++i) {
        s.coordinates.push_back(std::string(1, static_cast<char>('a' + i)));
        s.center.push_back(0.1 * i - 0.2);
        s.half_width.push_back(0.6 + 0.2 * i);
      }
      s.degree = d;
      for (int t = 0; t < numPolynomialTerms(ns, d); ++t) s.coefficients.push_back(U(rng));
      sur.emplace_back(s, idx);
    }
    std::vector<const PathSurrogate*> ptr;
    for (const auto& p : sur) ptr.push_back(&p);
    EXPECT_TRUE(sur[0].sameBox(sur[2]));
    const double q[4] = {0.3, -0.7, 0.5, 0.1};
    double L[4], g[16];
    PathSurrogate::lengthDerivativesShared(ptr.data(), 4, q, L, g);
    for (int k = 0; k < 4; ++k) {
      double Lk, gk[4];
      sur[k].lengthDerivatives(q, Lk, gk, nullptr);
      EXPECT_EQ(L[k], Lk) << ns << " " << k;
      for (int i = 0; i < ns; ++i) {
        EXPECT_EQ(g[k * ns + i], gk[i]) << ns << " " << k << " " << i;
        double qp[4], qm[4], Lp[4], Lm[4], gp[16], gm[16];
        std::copy(q, q + 4, qp);
        std::copy(q, q + 4, qm);
        qp[i] += 1e-6;
        qm[i] -= 1e-6;
        PathSurrogate::lengthDerivativesShared(ptr.data(), 4, qp, Lp, gp);
        PathSurrogate::lengthDerivativesShared(ptr.data(), 4, qm, Lm, gm);
        const double fd = (Lp[k] - Lm[k]) / 2e-6;
        EXPECT_LE(std::abs(g[k * ns + i] - fd), 1e-6 * std::max(1.0, std::abs(fd)));
      }
    }
  }
  PathSurrogateSpec other;
  other.muscle = "other";
  other.coordinates = {"a"};
  other.center = {0.0};
  other.half_width = {0.9};
  other.degree = 1;
  other.coefficients = {0.1, 0.2};
  const PathSurrogate o(other, std::vector<int>{0});
  PathSurrogateSpec one = other;
  one.half_width = {0.6};
  EXPECT_FALSE(o.sameBox(PathSurrogate(one, std::vector<int>{0})));
}

TEST(PathFitting, FitsAKinkedThreeCoordinatePathWithinOneMillimetre) {
  const SkeletonModel m = makeGaitModel({.spline_knees = true, .non_diagonal_inertia = false,
                                         .offset_frames = false});
  const MusclePath path = gastrocnemius(m);
  ASSERT_EQ(path.spannedCoordinates().size(), 3u);
  PathFitOptions o;  // the example model's hinges are unbounded: give ankle and subtalar ranges
  o.ranges = {{"ankle_angle_r", -1.5708, 1.5708}, {"subtalar_angle_r", -1.5708, 1.5708}};
  const PathSurrogateSpec s = fitPathSurrogate(m, path, o);
  EXPECT_LE(s.max_error, 1e-3);
  EXPECT_GT(s.test_samples, 1000);    // test samples outside the switch blend band
  EXPECT_GT(s.switch_max_error, 0.0);  // errors inside the band are reported separately
  EXPECT_GE(s.degree, 2);
  EXPECT_EQ(s.coordinates,
            (std::vector<std::string>{"knee_angle_r", "ankle_angle_r", "subtalar_angle_r"}));
  // an independent re-measurement with another seed agrees
  const PathSurrogate p(s, m);
  const PathFitBox box = pathFitBox(m, path, o.ranges);
  const PathErrorStats st = measurePathError(m, path, p, box, 2000, o.switch_blend_width, 99u);
  EXPECT_LE(st.max_error, 1e-3);
  EXPECT_LE(st.rms_error, 0.5e-3);
  // moment arm = -dL/dq to 1e-6 (FD of the surrogate itself)
  const VectorXd q = Eigen::Vector3d(-0.6, 0.2, 0.1);
  VectorXd r;
  p.momentArms<double>(q, r);
  for (int i = 0; i < 3; ++i) {
    VectorXd e = VectorXd::Zero(3);
    e(i) = 1e-6;
    const double fd = (p.length<double>(q + e) - p.length<double>(q - e)) / 2e-6;
    EXPECT_NEAR(r(i), -fd, 1e-6);
  }
  // the hash is stable and changes with the geometry
  EXPECT_EQ(s.geometry_hash, pathGeometryHash(m, path, box, o));
  PathPointSpec moved = point("calcn_r", Vector3d(0.0044, 0.032, -0.0053));
  const MusclePath path2(m, {point("femur_r", Vector3d(-0.019, -0.3929, -0.0235)), moved},
                         "med_gas_r");
  EXPECT_NE(s.geometry_hash, pathGeometryHash(m, path2, pathFitBox(m, path2, o.ranges), o));
}

TEST(PathFitting, NarrowedRangesShrinkTheBox) {
  const SkeletonModel m = makeGaitModel();
  const MusclePath path(m, {point("pelvis", Vector3d(-0.05, 0.0, 0.08)),
                            point("femur_r", Vector3d(0.0, -0.1, 0.02))},
                        "hip");
  const PathFitBox box = pathFitBox(m, path,
                                    {{"hip_flexion_r", -2.0, 2.0}, {"hip_adduction_r", -0.5, 0.4},
                                     {"hip_rotation_r", -1.0, 1.0}, {"hip_adduction_r", -0.7, 0.9}});
  ASSERT_EQ(box.coordinates.size(), 3u);
  EXPECT_DOUBLE_EQ(box.lower[1], -0.5);
  EXPECT_DOUBLE_EQ(box.upper[1], 0.4);
  EXPECT_THROW(pathFitBox(m, path, {{"hip_adduction", -0.5, 0.4}}), InputError);
  // an unbounded coordinate needs a fitting range
  SkeletonBuilder b;
  const double inf = std::numeric_limits<double>::infinity();
  b.addBody({"a", 1.0, Vector3d::Zero(), Eigen::Matrix3d::Identity()}, -1,
            JointSpec::custom("j", {{"q", -inf, inf, 0.0}},
                              {TransformAxis::rotation(Vector3d::UnitZ(), 0)}));
  b.addBody({"b", 1.0, Vector3d::Zero(), Eigen::Matrix3d::Identity()}, "a",
            JointSpec::custom("k", {{"r", -inf, inf, 0.0}},
                              {TransformAxis::rotation(Vector3d::UnitZ(), 0)}));
  const SkeletonModel u = b.build();
  const MusclePath link(u, {point("a", Vector3d(0.1, 0.0, 0.0)), point("b", Vector3d(0.0, 0.1, 0.0))},
                        "link");
  EXPECT_THROW(pathFitBox(u, link, {}), InputError);
  EXPECT_NO_THROW(pathFitBox(u, link, {{"r", -1.0, 1.0}}));
}

}  // namespace
}  // namespace dynopt::bodies
