/// Tests of the smooth Hunt-Crossley ground contact with Brown-McPhee friction.
#include "bodies/contact/ground_contact.hpp"

#include <cmath>
#include <numbers>
#include <cstdio>

#include <gtest/gtest.h>

#include "engine/core/error.hpp"
#include "tests/bodies/muscle/ad_check.hpp"

namespace dynopt::bodies {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

struct ForceKernel {
  const GroundContact* contact;
  template <class T>
  VectorX<T> operator()(const VectorX<T>& x) const {
    const Vector3<T> p(x(0), x(1), x(2));
    const Vector3<T> v(x(3), x(4), x(5));
    return VectorX<T>(contact->calcForce(p, v));
  }
};

double normalForceAt(const GroundContact& c, double penetration, double rate = 0.0) {
  const auto& p = c.parameters();
  const Vector3d pos(0.3, p.ground_height + p.radius - penetration, -0.1);
  return c.calc<double>(pos, Vector3d(0.0, -rate, 0.0)).normal_force;
}

TEST(GroundContact, HookeanWellInsideTheGround) {
  const GroundContact c;  // k = 1e6 N/m, c = 1 s/m, w = 1e-5 m
  for (double d : {2e-4, 1e-3, 5e-3}) {
    EXPECT_NEAR(normalForceAt(c, d), 1e6 * d, 1e6 * d * 1e-8);
    // Hunt-Crossley dissipation: (1 + c ddelta/dt)
    EXPECT_NEAR(normalForceAt(c, d, 0.2), 1e6 * d * 1.2, 1e6 * d * 1e-6);
    EXPECT_NEAR(normalForceAt(c, d, -0.5), 1e6 * d * 0.5, 1e6 * d * 1e-6);
  }
  // fast separation: the damping factor is clamped smoothly at zero, the ground never pulls
  EXPECT_GE(normalForceAt(c, 1e-3, -5.0), 0.0);
  EXPECT_LT(normalForceAt(c, 1e-3, -5.0), 1e-100);
  EXPECT_NEAR(normalForceAt(c, 1e-3, -1.0), 1e3 * 0.01 * std::log(2.0), 1e-9);
}

TEST(GroundContact, NegligibleAboveGroundBeyondSmoothingWidth) {
  const GroundContact c;
  const double w = c.parameters().penetration_smoothing, k = c.parameters().stiffness;
  // k w e^{-d/w}: relative to k w (the force scale of the onset)
  EXPECT_LT(normalForceAt(c, -5.0 * w) / (k * w), 7e-3);
  EXPECT_LT(normalForceAt(c, -10.0 * w) / (k * w), 5e-5);
  EXPECT_LT(normalForceAt(c, -20.0 * w), 1e-8 * k * w * 1e3);
  EXPECT_EQ(normalForceAt(c, -1.0), 0.0);  // 10 cm above: underflow to exactly zero
  std::printf("  F_N at 0, -5w, -10w: %.4g %.4g %.4g N\n", normalForceAt(c, 0.0),
              normalForceAt(c, -5 * w), normalForceAt(c, -10 * w));
  // Hertz-like exponent far above the ground: finite value and derivative
  GroundContactParameters hp;
  hp.exponent = 1.5;
  hp.radius = 0.01;
  const GroundContact hertz(hp);
  const ForceKernel k15{&hertz};
  VectorXd x(6);
  x << 0.0, 0.5, 0.0, 0.1, -1.0, 0.0;
  const Eigen::MatrixXd J = testing::jacobianDual(k15, x);
  EXPECT_TRUE(J.allFinite());
  EXPECT_EQ(J.cwiseAbs().maxCoeff(), 0.0);
}

TEST(GroundContact, ContinuousAndSmoothThroughZeroPenetration) {
  for (double n : {1.0, 1.5}) {
    GroundContactParameters p;
    p.exponent = n;
    const GroundContact c(p);
    const double w = p.penetration_smoothing;
    // value at zero: k (w ln 2)^n
    EXPECT_NEAR(normalForceAt(c, 0.0), p.stiffness * std::pow(w * std::log(2.0), n),
                1e-12 * p.stiffness * std::pow(w, n));
    // first and second derivatives along the normal, by Dual2, sampled on a fine grid across
    // zero penetration: finite, positive slope, and no jumps between neighbouring samples.
    const ForceKernel kern{&c};
    double prev_d1 = -1.0, prev_d2 = 0.0, max_jump1 = 0.0, max_jump2 = 0.0, max_d2 = 0.0;
    const double step = w / 50.0;
    for (double d = -10 * w; d <= 10 * w; d += step) {
      VectorXd x(6);
      x << 0.0, -d, 0.0, 0.0, 0.0, 0.0;
      Eigen::MatrixXd G;
      const auto H = testing::hessianDual2(kern, x, &G);
      const double d1 = -G(1, 1);     // dF_N / d(delta)
      const double d2 = H[1](1, 1);   // d2F_N / d(delta)^2
      EXPECT_TRUE(std::isfinite(d1) && std::isfinite(d2));
      EXPECT_GE(d1, 0.0);
      if (prev_d1 >= 0.0) {
        max_jump1 = std::max(max_jump1, std::fabs(d1 - prev_d1));
        max_jump2 = std::max(max_jump2, std::fabs(d2 - prev_d2));
      }
      max_d2 = std::max(max_d2, std::fabs(d2));
      prev_d1 = d1;
      prev_d2 = d2;
    }
    // slope changes by at most (max curvature) * step; curvature changes smoothly too
    std::printf("  n=%.1f: max |d2F| %.3g N/m^2, max slope jump %.3g, max curvature jump %.3g\n",
                n, max_d2, max_jump1, max_jump2);
    EXPECT_LE(max_jump1, 1.01 * max_d2 * step);
    EXPECT_LE(max_jump2, 0.1 * max_d2);
  }
}

TEST(GroundContact, FrictionOpposesSliding) {
  const GroundContact c;
  const auto& p = c.parameters();
  const Vector3d pos(0.0, -1e-3, 0.0);  // 1 mm inside, F_N = 1000 N
  for (double angle = 0.0; angle < 2 * std::numbers::pi; angle += std::numbers::pi / 7) {
    for (double speed : {1e-4, 0.01, 0.1, 1.0}) {
      const Vector3d v(speed * std::cos(angle), 0.0, speed * std::sin(angle));
      const auto o = c.calc<double>(pos, v);
      const Vector3d ft(o.force(0), 0.0, o.force(2));
      EXPECT_LT(ft.dot(v), 0.0);
      // anti-parallel: no component across the slip direction
      EXPECT_NEAR(ft.cross(v).norm(), 0.0, 1e-9 * ft.norm() * speed);
      // |F_t| = mu(s) F_N |v_t| / s, s = sqrt(|v_t|^2 + eta^2)
      EXPECT_NEAR(ft.norm(), o.friction_coefficient * o.normal_force * speed / o.slip_speed,
                  1e-12 * ft.norm());
      EXPECT_NEAR(o.slip_speed, speed,
                  0.51 * p.slip_regularisation * p.slip_regularisation / speed + 1e-15);
    }
  }
  // at the transition velocity the coefficient is the static one (+ viscous part)
  const double mu_t = c.frictionCoefficient(p.transition_velocity);
  EXPECT_NEAR(mu_t, p.static_friction * 1.0 + p.viscous_friction * p.transition_velocity,
              1e-3 * p.dynamic_friction);
  // fast sliding: dynamic + viscous
  EXPECT_NEAR(c.frictionCoefficient(2.0), p.dynamic_friction + p.viscous_friction * 2.0, 1e-3);
  // no slip, no friction
  const auto still = c.calc<double>(pos, Vector3d(0.0, 0.0, 0.0));
  EXPECT_EQ(still.force(0), 0.0);
  EXPECT_EQ(still.force(2), 0.0);
  // a Stribeck peak when static > dynamic
  GroundContactParameters sp;
  sp.static_friction = 1.0;
  sp.dynamic_friction = 0.6;
  sp.viscous_friction = 0.0;
  const GroundContact s(sp);
  EXPECT_NEAR(s.frictionCoefficient(0.1), 1.0, 1e-3);
  EXPECT_LT(s.frictionCoefficient(0.5), 0.8);
  EXPECT_GT(s.frictionCoefficient(0.1), s.frictionCoefficient(0.03));
}

TEST(GroundContact, SphereRadiusAndGroundHeight) {
  GroundContactParameters p;
  p.radius = 0.01;
  p.ground_height = 0.2;
  const GroundContact c(p);
  const auto o = c.calc<double>(Vector3d(1.0, 0.209, 2.0), Vector3d::Zero());
  EXPECT_NEAR(o.penetration, 1e-3, 1e-15);
  EXPECT_NEAR(o.contact_point(1), 0.199, 1e-15);
  EXPECT_NEAR(o.normal_force, 1e3, 1e-6);
}

TEST(GroundContact, RejectsInvalidParameters) {
  GroundContactParameters p;
  p.stiffness = 0.0;
  EXPECT_THROW(GroundContact{p}, InputError);
  p = {};
  p.exponent = 0.5;
  EXPECT_THROW(GroundContact{p}, InputError);
  p = {};
  p.transition_velocity = 0.0;
  EXPECT_THROW(GroundContact{p}, InputError);
}

TEST(GroundContactDerivatives, DualAndDual2MatchFiniteDifferences) {
  for (double n : {1.0, 1.5}) {
    GroundContactParameters p;
    p.exponent = n;
    p.static_friction = 1.0;
    p.dynamic_friction = 0.7;
    const GroundContact c(p);
    const ForceKernel k{&c};
    const double w = p.penetration_smoothing;
    // (p, v): deep, at the surface, just above, slow slip near zero, separating fast enough
    // that the damping factor 1 + c ddelta/dt = 0.01 sits in its smooth clamp
    const double cases[][6] = {{0.1, -1e-3, 0.2, 0.3, -0.1, -0.2},
                               {0.0, 0.0, 0.0, 0.05, 0.02, 0.01},
                               {0.0, 3 * w, 0.0, -0.01, 0.5, 0.02},
                               {0.0, -5e-4, 0.0, 1e-4, 0.0, -2e-4},
                               {0.0, -2e-4, 0.0, 0.2, 0.99, 0.0}};
    for (const auto& cs : cases) {
      const VectorXd x = Eigen::Map<const VectorXd>(cs, 6);
      VectorXd h(6);
      const double hv = 1e-6;
      h << 1e-6, w * 1e-2, 1e-6, hv, hv, hv;
      const auto r = testing::checkDerivatives(k, x, h);
      std::printf("  [n=%.1f y=%g vx=%g] jac %.2e hess %.2e value %.2e\n", n, cs[1], cs[3],
                  r.jacobian_error, r.hessian_error, r.value_error);
      EXPECT_LE(r.jacobian_error, 1e-6);
      EXPECT_LE(r.hessian_error, 1e-6);
      EXPECT_LE(r.value_error, 1e-14);
      EXPECT_LE(r.gradient_error, 1e-12);
    }
  }
}

}  // namespace
}  // namespace dynopt::bodies
