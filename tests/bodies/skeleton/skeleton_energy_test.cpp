/// Energy conservation of the passive skeleton integrated by CVODES (Adams, rtol 1e-12).
#include <gtest/gtest.h>

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "tests/bodies/skeleton/skeleton_test_utils.hpp"

namespace dynopt::bodies::test {
namespace {

struct Plant {
  const SkeletonModel* model;
  SkeletonWorkspace<double>* ws;
  VectorXd zero;
  long evaluations = 0;
};

int rhs(sunrealtype, N_Vector x, N_Vector xdot, void* user) {
  auto& p = *static_cast<Plant*>(user);
  const int n = p.model->numCoordinates();
  const Eigen::Map<const VectorXd> xs(N_VGetArrayPointer(x), 2 * n);
  Eigen::Map<VectorXd> xd(N_VGetArrayPointer(xdot), 2 * n);
  xd.head(n) = xs.tail(n);
  forwardDynamics(*p.model, *p.ws, xs.head(n), xs.tail(n), p.zero, xd.tail(n));
  ++p.evaluations;
  return 0;
}

double energy(const SkeletonModel& m, SkeletonWorkspace<double>& ws, const VectorXd& x) {
  const int n = m.numCoordinates();
  forwardKinematics(m, ws, x.head(n), x.tail(n));
  return kineticEnergy(m, ws) + potentialEnergy(m, ws);
}

/// Integrates 1 s and returns the max |E(t) - E(0)| / |E(0)| over 100 output times.
double energyDrift(const SkeletonModel& m, const VectorXd& x0, double* kinetic_max, long* steps) {
  const int n = m.numCoordinates();
  SkeletonWorkspace<double> ws(m), we(m);
  Plant plant{&m, &ws, VectorXd::Zero(n)};
  SUNContext ctx;
  SUNContext_Create(nullptr, &ctx);
  N_Vector x = N_VNew_Serial(2 * n, ctx);
  Eigen::Map<VectorXd>(N_VGetArrayPointer(x), 2 * n) = x0;
  void* cv = CVodeCreate(CV_ADAMS, ctx);
  CVodeInit(cv, rhs, 0.0, x);
  CVodeSStolerances(cv, 1e-12, 1e-12);
  CVodeSetUserData(cv, &plant);
  CVodeSetMaxNumSteps(cv, 20000);  // per output interval; a broken model fails fast
  SUNNonlinearSolver nls = SUNNonlinSol_FixedPoint(x, 0, ctx);
  CVodeSetNonlinearSolver(cv, nls);
  const double e0 = energy(m, we, x0);
  double drift = 0;
  *kinetic_max = 0;
  for (int k = 1; k <= 100; ++k) {
    sunrealtype t;
    const int flag = CVode(cv, 0.01 * k, x, &t, CV_NORMAL);
    EXPECT_GE(flag, 0);
    if (flag < 0) return 1.0;
    const VectorXd xs = Eigen::Map<VectorXd>(N_VGetArrayPointer(x), 2 * n);
    drift = std::max(drift, std::abs(energy(m, we, xs) - e0) / std::abs(e0));
    *kinetic_max = std::max(*kinetic_max, kineticEnergy(m, we));
  }
  CVodeGetNumSteps(cv, steps);
  SUNNonlinSolFree(nls);
  N_VDestroy(x);
  CVodeFree(&cv);
  SUNContext_Free(&ctx);
  return drift;
}

class EnergyModels : public ::testing::TestWithParam<bool> {};

TEST_P(EnergyModels, PassiveMotionConservesEnergyOverOneSecond) {
  const SkeletonModel m = makeGaitModel({.spline_knees = GetParam()});
  const int n = m.numCoordinates();
  std::mt19937 rng(53);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VectorXd x0(2 * n);
  x0.head(n) = m.defaultCoordinates();
  for (int j = 0; j < n; ++j) {
    x0(j) += 0.3 * u(rng);
    x0(n + j) = 1.0 * u(rng);  // rad/s or m/s
  }
  x0(m.coordinateIndex("knee_angle_r")) = -0.8;
  x0(m.coordinateIndex("knee_angle_l")) = -0.3;
  double kmax;
  long steps;
  const double drift = energyDrift(m, x0, &kmax, &steps);
  std::printf("  energy drift over 1 s: %.2e of |E0| (max kinetic %.0f J, %ld steps)\n", drift, kmax,
              steps);
  EXPECT_LT(drift, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Skeleton, EnergyModels, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "SplineKnees" : "HingeKnees"; });

}  // namespace
}  // namespace dynopt::bodies::test
