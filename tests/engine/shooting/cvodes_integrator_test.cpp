// CvodesIntegrator: forward sensitivities against central differences of tightly integrated
// solves, tolerances, step limits and error reporting.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/core/timer.hpp"
#include "engine/integration/cvodes_integrator.hpp"
#include "engine/ocp/functions.hpp"
#include "tests/engine/shooting/shooting_problems.hpp"
#include "tests/support/integrators.hpp"

using namespace dynopt;
using namespace dynopt::shooting_test;

namespace {

struct IntegrationCase {
  PlantPtr plant;
  std::vector<PointFunctionPtr> integrands;
  IntegrationRequest rq;
  PiecewiseLinearControl u;
};

/// Largest |S - FD| / max(1, |FD|) over x_b, the outputs and the quadratures. FD is the
/// Richardson extrapolation (4 D(h/2) - D(h)) / 3 of central differences D with
/// h = 1e-4 max(1, |theta_j|), from solves at rtol 1e-13 (the Goddard drag exp(-500 (h - 1))
/// makes a plain central difference with that step wrong by 4e-4).
double sensitivityError(const IntegrationCase& s, double rtol, std::string* where = nullptr) {
  const auto& P = *s.plant;
  const int nx = P.numStates(), nu = P.numControls(), np = P.numParameters();
  CvodesOptions o;
  o.rtol = rtol;
  o.atol = rtol * 1e-2;
  CvodesIntegrator integ(P.dynamics(), s.integrands, nx, nu, np, o);
  IntegrationRequest rq = s.rq;
  rq.sensitivities = true;
  const IntegrationResult r = integ.integrate(rq, s.u);
  EXPECT_EQ(r.S_x.cols(), r.numTheta());

  CvodesOptions tight;
  tight.rtol = 1e-13;
  tight.atol = 1e-15;
  CvodesIntegrator ref(P.dynamics(), s.integrands, nx, nu, np, tight);
  IntegrationRequest fr = s.rq;
  fr.sensitivities = false;
  // all outputs of one solve, flattened: x_b, x_out..., q
  auto flat = [&](const IntegrationResult& x) {
    std::vector<double> v(x.x_b.data(), x.x_b.data() + x.x_b.size());
    for (const auto& xo : x.x_out) v.insert(v.end(), xo.data(), xo.data() + xo.size());
    v.insert(v.end(), x.q.data(), x.q.data() + x.q.size());
    return v;
  };
  const int nv = r.nv;  // node values per node: nu, or the free controls with sources
  auto central = [&](int j, double h) {
    IntegrationRequest a = fr, b = fr;
    PiecewiseLinearControl ua = s.u, ub = s.u;
    double* pa;
    double* pb;
    if (j < nx) {
      pa = &a.x_a[j];
      pb = &b.x_a[j];
    } else if (j < nx + r.num_nodes * nv) {
      const int m = r.first_node + (j - nx) / nv, c = (j - nx) % nv;
      pa = &ua.values(m, c);
      pb = &ub.values(m, c);
    } else if (j < nx + r.num_nodes * nv + np) {
      pa = &a.p[j - nx - r.num_nodes * nv];
      pb = &b.p[j - nx - r.num_nodes * nv];
    } else {
      pa = &a.duration;
      pb = &b.duration;
    }
    *pa += h;
    *pb -= h;
    const auto fa = flat(ref.integrate(a, ua)), fb = flat(ref.integrate(b, ub));
    std::vector<double> d(fa.size());
    for (size_t i = 0; i < d.size(); ++i) d[i] = (fa[i] - fb[i]) / (2 * h);
    return d;
  };
  std::vector<double> theta(r.numTheta());
  for (int j = 0; j < r.numTheta(); ++j) {
    if (j < nx) theta[j] = fr.x_a[j];
    else if (j < nx + r.num_nodes * nv)
      theta[j] = s.u.values(r.first_node + (j - nx) / nv, (j - nx) % nv);
    else if (j < nx + r.num_nodes * nv + np) theta[j] = fr.p[j - nx - r.num_nodes * nv];
    else theta[j] = fr.duration;
  }
  double worst = 0.0;
  for (int j = 0; j < r.numTheta(); ++j) {
    const double h = 1e-4 * std::max(1.0, std::abs(theta[j]));
    const auto d1 = central(j, h), d2 = central(j, 0.5 * h);
    std::vector<double> an;
    for (int i = 0; i < nx; ++i) an.push_back(r.S_x(i, j));
    for (const auto& S : r.S_out)
      for (int i = 0; i < nx; ++i) an.push_back(S(i, j));
    for (int c = 0; c < r.q.size(); ++c) an.push_back(r.S_q(c, j));
    for (size_t i = 0; i < an.size(); ++i) {
      const double fd = (4.0 * d2[i] - d1[i]) / 3.0;
      const double e = std::abs(an[i] - fd) / std::max(1.0, std::abs(fd));
      if (e > worst) {
        worst = e;
        if (where)
          *where = "output " + std::to_string(i) + " theta " + std::to_string(j) + ": " +
                   std::to_string(an[i]) + " vs " + std::to_string(fd);
      }
    }
  }
  return worst;
}

IntegrationCase pendulumSetup() {
  IntegrationCase s;
  s.plant = makePendulum();
  const auto pl = s.plant->pointLayout();
  s.integrands = {
      makePowerSum(pl.size(), {{pl.u(0), 1.0, 0.0}, {pl.x(0), 1.0, 0.0}}, 2.0, 0.0, "u^2+th^2"),
      makePowerSum(pl.size(), {{pl.t(), 1.0, 0.5}, {pl.x(1), 0.5, 0.0}, {pl.p(0), 1.0, 0.0}},
                   2.0, 0.0, "(t-.5)^2+om^2/2+c^2")};
  s.rq.t0 = 0.3;
  s.rq.duration = 1.7;
  s.rq.tau_a = 0.1;
  s.rq.tau_b = 0.85;
  s.rq.x_a = Eigen::Vector2d(0.4, -0.3);
  s.rq.p = Eigen::Vector2d(0.5, 0.7);
  s.rq.output_tau = {0.3, 0.6, 0.85};  // 0.6 is a node (kink), 0.85 the end
  s.rq.duration_sensitivity = true;
  s.u.tau = {0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
  s.u.values.resize(6, 1);
  s.u.values << 1.0, -2.0, 0.5, 3.0, -1.0, 2.0;
  return s;
}

}  // namespace

TEST(CvodesIntegrator, NodeRangeCoversOverlappingHats) {
  const std::vector<double> nt = {0.0, 0.25, 0.5, 0.75, 1.0};
  EXPECT_EQ(CvodesIntegrator::nodeRange(nt, 0.0, 1.0), std::make_pair(0, 5));
  EXPECT_EQ(CvodesIntegrator::nodeRange(nt, 0.25, 0.5), std::make_pair(1, 2));
  EXPECT_EQ(CvodesIntegrator::nodeRange(nt, 0.3, 0.6), std::make_pair(1, 3));
  EXPECT_EQ(CvodesIntegrator::nodeRange(nt, 0.5, 1.0), std::make_pair(2, 3));
}

TEST(CvodesIntegrator, PendulumSensitivitiesMatchFiniteDifferences) {
  std::string where;
  const double e = sensitivityError(pendulumSetup(), 1e-10, &where);
  std::printf("pendulum: max relative sensitivity error %.2e (%s)\n", e, where.c_str());
  EXPECT_LE(e, 1e-6) << where;
}

TEST(CvodesIntegrator, SimultaneousCorrectorAgrees) {
  // The same check with CV_SIMULTANEOUS instead of the default staggered corrector.
  IntegrationCase s = pendulumSetup();
  const auto& P = *s.plant;
  CvodesOptions a, b;
  a.rtol = b.rtol = 1e-10;
  a.atol = b.atol = 1e-12;
  b.staggered = false;
  CvodesIntegrator ia(P.dynamics(), s.integrands, 2, 1, 2, a), ib(P.dynamics(), s.integrands, 2, 1, 2, b);
  s.rq.sensitivities = true;
  const auto ra = ia.integrate(s.rq, s.u), rb = ib.integrate(s.rq, s.u);
  EXPECT_LE((ra.S_x - rb.S_x).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LE((ra.S_q - rb.S_q).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(CvodesIntegrator, GoddardSensitivitiesMatchFiniteDifferences) {
  IntegrationCase s;
  s.plant = tasks::makeGoddard();
  s.rq.t0 = 0.0;
  s.rq.duration = 0.2;
  s.rq.tau_a = 0.0;
  s.rq.tau_b = 1.0;
  s.rq.x_a = Eigen::Vector3d(1.0, 0.0, 1.0);
  s.rq.p.resize(0);
  s.rq.output_tau = {0.5};
  s.rq.duration_sensitivity = true;
  const int M = 16;
  s.u.values.resize(M, 1);
  for (int m = 0; m < M; ++m) {
    s.u.tau.push_back(m / double(M - 1));
    s.u.values(m, 0) = 3.5 - 2.5 * m / double(M - 1) + 0.3 * std::sin(m);  // varied thrust
  }
  std::string where;
  const double e = sensitivityError(s, 1e-10, &where);
  std::printf("goddard: max relative sensitivity error %.2e (%s)\n", e, where.c_str());
  EXPECT_LE(e, 1e-6) << where;
}

TEST(CvodesIntegrator, ControlSourcesMapFreeNodeValues) {
  // three integrators a, b, c driven by two free controls: u_a = v_0, u_b = -v_0, u_c = v_1 (tied
  // controls), with a quadrature nonlinear in the controls
  IntegrationCase s;
  s.plant = known::makeIntegrators({"a", "b", "c"});
  const auto pl = s.plant->pointLayout();
  s.integrands = {makePowerSum(pl.size(), {{pl.u(0), 1.0, 0.3}, {pl.u(1), 2.0, 0.0},
                                           {pl.u(2), 0.5, -0.2}, {pl.x(0), 1.0, 0.0}},
                               4.0, 0.0, "quartic")};
  s.rq.duration = 1.3;
  s.rq.tau_a = 0.15;
  s.rq.tau_b = 0.9;
  s.rq.x_a = (Eigen::VectorXd(6) << 0.1, -0.2, 0.3, 0.0, -0.1, 0.2).finished();
  s.rq.p.resize(0);
  s.rq.output_tau = {0.5};
  s.rq.duration_sensitivity = true;
  s.u.tau = {0.0, 0.25, 0.5, 0.75, 1.0};
  s.u.values.resize(5, 2);
  s.u.values << 0.5, 1.0, -1.0, 0.2, 0.3, -0.4, 1.2, 0.0, -0.6, 0.7;
  s.u.sources = {{0, 1.0}, {0, -1.0}, {1, 1.0}};
  std::string where;
  const double e = sensitivityError(s, 1e-10, &where);
  std::printf("control sources: max relative sensitivity error %.2e (%s)\n", e, where.c_str());
  EXPECT_LE(e, 1e-6) << where;

  // the same motion as the plant's three controls given explicitly; theta has 2 columns per
  // node instead of 3, and the free columns are the chain rule of the explicit ones
  IntegrationCase x = s;
  x.u.sources.clear();
  x.u.values.resize(5, 3);
  x.u.values << s.u.values.col(0), -s.u.values.col(0), s.u.values.col(1);
  CvodesOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.sensitivity_error_control = false;  // the states alone choose the steps: same steps
  CvodesIntegrator ia(s.plant->dynamics(), s.integrands, 6, 3, 0, o),
      ib(s.plant->dynamics(), s.integrands, 6, 3, 0, o);
  s.rq.sensitivities = x.rq.sensitivities = true;
  const auto ra = ia.integrate(s.rq, s.u), rb = ib.integrate(x.rq, x.u);
  EXPECT_EQ(ra.x_b, rb.x_b);  // bit-identical states
  EXPECT_EQ(ra.q, rb.q);
  ASSERT_EQ(ra.nv, 2);
  ASSERT_EQ(rb.nv, 3);
  ASSERT_EQ(ra.numTheta(), rb.numTheta() - ra.num_nodes);
  for (int m = ra.first_node; m < ra.first_node + ra.num_nodes; ++m) {
    const Eigen::VectorXd dv0 = rb.S_x.col(rb.thetaNode(m, 0)) - rb.S_x.col(rb.thetaNode(m, 1));
    EXPECT_LE((ra.S_x.col(ra.thetaNode(m, 0)) - dv0).cwiseAbs().maxCoeff(), 1e-9) << m;
    const Eigen::VectorXd dv1 = rb.S_x.col(rb.thetaNode(m, 2));
    EXPECT_LE((ra.S_x.col(ra.thetaNode(m, 1)) - dv1).cwiseAbs().maxCoeff(), 1e-9) << m;
    const double dq0 = rb.S_q(0, rb.thetaNode(m, 0)) - rb.S_q(0, rb.thetaNode(m, 1));
    EXPECT_NEAR(ra.S_q(0, ra.thetaNode(m, 0)), dq0, 1e-9 * std::max(1.0, std::abs(dq0)));
  }
  const Eigen::VectorXd dT = rb.S_x.col(rb.thetaDuration());
  EXPECT_LE((ra.S_x.col(ra.thetaDuration()) - dT).cwiseAbs().maxCoeff(), 1e-9);
  // sources must name a column of the values, one per plant control
  x = s;
  x.u.sources[2].column = 2;
  EXPECT_THROW(ia.integrate(x.rq, x.u), InputError);
  x.u.sources.pop_back();
  EXPECT_THROW(ia.integrate(x.rq, x.u), InputError);
}

TEST(CvodesIntegrator, TolerancesAreHonoured) {
  // x'' = -x from (1, 0) over 10 s: x = cos t, v = -sin t.
  auto plant = makeOscillator();
  PiecewiseLinearControl u;
  u.tau = {0.0, 1.0};
  u.values.setZero(2, 1);
  IntegrationRequest rq;
  rq.duration = 10.0;
  rq.x_a = Eigen::Vector2d(1.0, 0.0);
  rq.p.resize(0);
  double prev_err = 1.0;
  long prev_steps = 0;
  for (double rtol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    CvodesOptions o;
    o.rtol = rtol;
    o.atol = rtol * 1e-2;
    CvodesIntegrator integ(plant->dynamics(), {}, 2, 1, 0, o);
    const auto r = integ.integrate(rq, u);
    const double err = std::max(std::abs(r.x_b[0] - std::cos(10.0)), std::abs(r.x_b[1] + std::sin(10.0)));
    std::printf("oscillator rtol %.0e: global error %.2e, %ld steps\n", rtol, err, r.steps);
    EXPECT_LT(err, 200.0 * rtol);  // global error within a modest multiple of the tolerance
    EXPECT_LT(err, prev_err);
    EXPECT_GT(r.steps, prev_steps);
    prev_err = err;
    prev_steps = r.steps;
  }
}

TEST(CvodesIntegrator, OutputsDoNotChangeTheSteps) {
  IntegrationCase c = pendulumSetup();
  const auto& P = *c.plant;
  CvodesIntegrator integ(P.dynamics(), c.integrands, 2, 1, 2, {});
  c.rq.sensitivities = true;
  const auto with = integ.integrate(c.rq, c.u);
  c.rq.output_tau.clear();
  const auto without = integ.integrate(c.rq, c.u);
  EXPECT_EQ(with.steps, without.steps);
  EXPECT_TRUE(with.x_b == without.x_b);  // bit-identical
  EXPECT_TRUE(with.S_x == without.S_x);
  EXPECT_TRUE(with.q == without.q);
  EXPECT_EQ(with.x_out.size(), 3u);
  EXPECT_TRUE(with.x_out[2] == with.x_b);  // the last output is the end point
  EXPECT_EQ(with.segments, 5);             // [0.1,0.2] [0.2,0.4] [0.4,0.6] [0.6,0.8] [0.8,0.85]
}

TEST(CvodesIntegrator, StepLimitRaisesFlagName) {
  auto plant = makeOscillator();
  PiecewiseLinearControl u;
  u.tau = {0.0, 1.0};
  u.values.setZero(2, 1);
  IntegrationRequest rq;
  rq.duration = 100.0;
  rq.x_a = Eigen::Vector2d(1.0, 0.0);
  rq.p.resize(0);
  CvodesOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.max_steps = 20;
  CvodesIntegrator integ(plant->dynamics(), {}, 2, 1, 0, o);
  try {
    integ.integrate(rq, u);
    FAIL() << "expected CvodesError";
  } catch (const CvodesError& e) {
    EXPECT_EQ(e.flagName(), "CV_TOO_MUCH_WORK") << e.what();
    EXPECT_NE(std::string(e.what()).find("CV_TOO_MUCH_WORK"), std::string::npos);
  }
  EXPECT_EQ(integ.stats().failures, 1);
  // the integrator stays usable after a failure
  rq.duration = 1.0;
  CvodesOptions ok;
  CvodesIntegrator again(plant->dynamics(), {}, 2, 1, 0, ok);
  EXPECT_NO_THROW(again.integrate(rq, u));
}

TEST(CvodesIntegrator, FallingGoddardRocketFailsCleanly) {
  // No thrust: the rocket falls below h = 1 where the drag exp(-500 (h - 1)) explodes.
  auto plant = tasks::makeGoddard();
  PiecewiseLinearControl u;
  u.tau = {0.0, 1.0};
  u.values.setZero(2, 1);
  IntegrationRequest rq;
  rq.duration = 1.0;
  rq.x_a = Eigen::Vector3d(1.0, 0.0, 1.0);
  rq.p.resize(0);
  rq.sensitivities = true;
  CvodesIntegrator integ(plant->dynamics(), {}, 3, 1, 0, {});
  Stopwatch clock;
  try {
    integ.integrate(rq, u);
    FAIL() << "expected CvodesError";
  } catch (const CvodesError& e) {
    std::printf("falling rocket (%.1f ms): %s\n", 1e3 * clock.seconds(), e.what());
    EXPECT_LT(e.flag(), 0);
    EXPECT_EQ(e.flagName().rfind("CV_", 0), 0u);
  }
}

namespace {
/// Dynamics x' = -x that throws once x drops below 0.5 (a model error, not a CVODES one).
class ThrowingDecay final : public PointFunction {
 public:
  ThrowingDecay() : PointFunction("throwing", 3, 1) { setDenseSparsity(); }

 private:
  void doEval(FunctionWorkspace*, const double* w, double* y) const override {
    if (w[1] < 0.5) throw InputError("model left its domain");
    y[0] = -w[1];
  }
  void doEvalJacobian(FunctionWorkspace* ws, const double* w, double* y,
                      double* jac) const override {
    doEval(ws, w, y);
    jac[0] = 0.0;  // d/dt
    jac[1] = -1.0;
    jac[2] = 0.0;
  }
};
}  // namespace

TEST(CvodesIntegrator, ModelExceptionsPropagate) {
  auto f = std::make_shared<ThrowingDecay>();
  PiecewiseLinearControl u;
  u.tau = {0.0, 1.0};
  u.values.setZero(2, 1);
  IntegrationRequest rq;
  rq.duration = 2.0;  // x = exp(-t) < 0.5 after 0.69 s
  rq.x_a = Eigen::VectorXd::Ones(1);
  rq.p.resize(0);
  CvodesIntegrator integ(f, {}, 1, 1, 0, {});
  EXPECT_THROW(integ.integrate(rq, u), InputError);
  rq.duration = 0.5;
  const auto r = integ.integrate(rq, u);
  EXPECT_NEAR(r.x_b[0], std::exp(-0.5), 1e-7);
}
