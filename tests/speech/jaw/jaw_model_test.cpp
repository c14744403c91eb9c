// The jaw-hyoid model file (configs/models/jaw_hyoid.yaml): geometry against the parameter
// document, dynamics derivatives against finite differences, and the static rest equilibrium.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bodies/metabolics/muscle_metabolics.hpp"
#include "engine/function/derivative_check.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"

using namespace dynopt;

namespace {

const std::string kModel = std::string(DYNOPT_SOURCE_DIR) + "/configs/models/jaw_hyoid.yaml";

/// The tendon model of the setups below: elastic (the model file's Hill muscles with their
/// tendon-force states) or rigid (plant option rigid_tendons: ["*"], the jaw tasks' choice).
bool g_rigid = false;

/// One setup per tendon model for the whole file (loading fits the path surrogates unless
/// cached).
const tasks::MusculoskeletalSetup& setup() {
  static const tasks::MusculoskeletalSetup elastic = tasks::loadMusculoskeletalSetup(kModel, {});
  static const tasks::MusculoskeletalSetup rigid = [] {
    bodies::MusculoskeletalPlantOptions o;
    o.rigid_tendons = {"*"};
    return tasks::loadMusculoskeletalSetup(kModel, o);
  }();
  return g_rigid ? rigid : elastic;
}

int muscleIndex(const std::string& name) {
  const auto& ms = setup().model.muscles;
  for (size_t m = 0; m < ms.size(); ++m)
    if (ms[m].name == name) return static_cast<int>(m);
  ADD_FAILURE() << "no muscle " << name;
  return -1;
}

/// Plant point input w = [t, x, u] with x = resting state at q (activations a), excitations e.
std::vector<double> pointInput(const Eigen::VectorXd& x, const Eigen::VectorXd& e) {
  std::vector<double> w(1 + x.size() + e.size(), 0.0);
  for (int i = 0; i < x.size(); ++i) w[1 + i] = x[i];
  for (int j = 0; j < e.size(); ++j) w[1 + x.size() + j] = e[j];
  return w;
}

/// Dynamics output (xdot) at w.
Eigen::VectorXd xdot(const std::vector<double>& w) {
  const auto& f = *setup().plant->dynamics();
  static thread_local std::unique_ptr<FunctionWorkspace> ws_elastic, ws_rigid;
  auto& ws = g_rigid ? ws_rigid : ws_elastic;  // each plant's own workspace
  if (!ws) ws = f.createWorkspace();
  Eigen::VectorXd y(f.numOutputs());
  f.eval(ws.get(), w.data(), y.data());
  return y;
}

double output(const std::string& name, const std::vector<double>& w) {
  const auto f = setup().plant->outputs({name});
  auto ws = f->createWorkspace();
  double y = 0.0;
  f->eval(ws.get(), w.data(), &y);
  return y;
}

constexpr int kQ = 4;  // jaw_opening, condyle_translation, hyoid_x, hyoid_y

}  // namespace

TEST(JawModel, StructureAndLandmarks) {
  const auto& s = setup();
  ASSERT_EQ(s.skeleton.numCoordinates(), kQ);
  EXPECT_EQ(s.skeleton.coordinateNames(),
            (std::vector<std::string>{"jaw_opening", "condyle_translation", "hyoid_x", "hyoid_y"}));
  ASSERT_EQ(s.model.muscles.size(), 17u);
  EXPECT_NEAR(s.skeleton.totalMass(), 0.21, 1e-12);
  // closed jaw: lower incisor at (79.4, -37.9) mm, condyle at the origin
  const Eigen::VectorXd x = tasks::restingState(s, Eigen::VectorXd::Zero(kQ), Eigen::VectorXd::Zero(17));
  const auto w = pointInput(x, Eigen::VectorXd::Zero(17));
  EXPECT_NEAR(output("marker/lower_incisor/x", w), 0.0794, 1e-9);
  EXPECT_NEAR(output("marker/lower_incisor/y", w), -0.0379, 1e-9);
  // condylar path: y(s) of the ArtiSynth cubic, doc section 4.5 (y(3) = -1.86, y(6) = -3.29,
  // y(9) = -4.32 mm)
  for (const auto& [smm, ymm] : std::vector<std::pair<double, double>>{{3, -1.86}, {6, -3.29}, {9, -4.32}}) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(kQ);
    q[1] = smm * 1e-3;
    const auto wq = pointInput(tasks::restingState(s, q, Eigen::VectorXd::Zero(17)), Eigen::VectorXd::Zero(17));
    EXPECT_NEAR(output("marker/condyle/x", wq), smm * 1e-3, 1e-12);
    EXPECT_NEAR(output("marker/condyle/y", wq), ymm * 1e-3, 0.006e-3) << "s = " << smm << " mm";
  }
  // 1 deg of rotation lowers the incisor by 1.39 mm (doc section 2)
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kQ);
  q[0] = M_PI / 180.0;
  const auto w1 = pointInput(tasks::restingState(s, q, Eigen::VectorXd::Zero(17)), Eigen::VectorXd::Zero(17));
  EXPECT_NEAR(output("marker/lower_incisor/y", w1) + 0.0379, -1.39e-3, 0.02e-3);
}

TEST(JawModel, MomentArmsMatchTheParameterTable) {
  // doc table 3.2: 2-D moment arm about the condyle (closing positive) times cos(gamma), since
  // the model keeps the 3-D lines of action: r_3D = -dL3D/dtheta = -cos(gamma) r_2D
  // (theta opens). Values (r_2D mm, cos gamma).
  const std::vector<std::tuple<std::string, double, double>> table = {
      {"temporalis_anterior", 27.3, 0.97}, {"temporalis_middle", 28.6, 0.94},
      {"masseter_superficial", 34.2, 0.98}, {"masseter_deep", 20.0, 0.87},
      {"medial_pterygoid", 20.9, 0.91},     {"digastric_anterior", -73.7, 0.98},
      {"geniohyoid", -77.2, 1.00}};
  const auto& s = setup();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kQ);
  const double h = 1e-6;
  for (const auto& [name, r2d, cg] : table) {
    const int m = muscleIndex(name);
    Eigen::VectorXd qp = q, qm = q;
    qp[0] += h;
    qm[0] -= h;
    const double dL = (tasks::musculotendonLengths(s, qp)[m] - tasks::musculotendonLengths(s, qm)[m]) / (2 * h);
    EXPECT_NEAR(-dL * 1e3, -r2d * cg, 0.03 * std::abs(r2d) + 0.5) << name;
  }
  // rest lengths = 3-D L_rest of the table (the fibre at optimal length, tendon at slack)
  const Eigen::VectorXd L = tasks::musculotendonLengths(s, q);
  EXPECT_NEAR(L[muscleIndex("temporalis_anterior")], 0.0904, 0.1e-3);
  EXPECT_NEAR(L[muscleIndex("medial_pterygoid")], 0.0508, 0.1e-3);
  EXPECT_NEAR(L[muscleIndex("sternohyoid")], 0.0851, 0.1e-3);
  // muscle masses follow F0 and sigma = 0.40 MPa: about 0.18 kg for both sides (doc)
  double mass = 0.0;
  for (const auto& ms : s.model.muscles) {
    EXPECT_DOUBLE_EQ(ms.specific_tension, 0.40e6) << ms.name;
    mass += bodies::muscleMass(ms.parameters.max_isometric_force, ms.parameters.optimal_fiber_length,
                               ms.specific_tension, s.model.metabolics.muscle_density);
  }
  EXPECT_NEAR(mass, 0.186, 0.005);
}

namespace {

/// A random moving state of the jaw: opening 0.02-0.17 rad, condyle 0-4 mm forward, hyoid
/// within +-1 mm, speeds up to 1 rad/s and 15 mm/s, activations 0.01-0.21 (elastic tendons at
/// their isometric equilibrium) and excitations e in [0, 1].
void randomMovingState(const tasks::MusculoskeletalSetup& s, std::mt19937& rng, Eigen::VectorXd& x,
                       Eigen::VectorXd& e) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Eigen::VectorXd q(kQ), a(17);
  q << 0.02 + 0.15 * U(rng), 0.004 * U(rng), 0.002 * (U(rng) - 0.5), 0.002 * (U(rng) - 0.5);
  e.resize(17);
  for (int m = 0; m < 17; ++m) a[m] = 0.01 + 0.2 * U(rng), e[m] = U(rng);
  x = tasks::restingState(s, q, a);
  for (int i = 0; i < kQ; ++i) x[kQ + i] = (i < 1 ? 2.0 : 0.03) * (U(rng) - 0.5);
}

}  // namespace

TEST(JawModel, DynamicsJacobianMatchesFiniteDifferences) {
  const auto& s = setup();
  const auto& f = *s.plant->dynamics();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int trial = 0; trial < 4; ++trial) {
    Eigen::VectorXd x, e;
    randomMovingState(s, rng, x, e);
    for (int m = 0; m < 17; ++m) x[2 * kQ + 17 + m] *= 0.8 + 0.4 * U(rng);  // off equilibrium
    const DerivativeReport r = checkPointFunction(f, pointInput(x, e), 1e-7, 1e-4);
    EXPECT_TRUE(r.ok(1e-4)) << "trial " << trial << ": max error " << r.max_error << " at "
                            << r.worst << ", missing " << r.missing;
  }
  // the metabolic-rate and marker outputs too
  const auto g = s.plant->outputs({"metabolic_rate", "marker/lower_incisor/y", "metabolic/shortening_heat"});
  Eigen::VectorXd q(kQ);
  q << 0.1, 0.002, 0.001, -0.001;
  Eigen::VectorXd a = Eigen::VectorXd::Constant(17, 0.05), e = Eigen::VectorXd::Constant(17, 0.2);
  Eigen::VectorXd x = tasks::restingState(s, q, a);
  x[kQ] = -1.0;  // closing at 1 rad/s: muscles shorten and lengthen
  const DerivativeReport r = checkPointFunction(*g, pointInput(x, e), 1e-7, 1e-4);
  EXPECT_TRUE(r.ok(1e-4)) << r.max_error << " at " << r.worst;
}

TEST(JawModel, RigidTendonDerivativesMatchFiniteDifferences) {
  g_rigid = true;
  const auto& s = setup();
  ASSERT_EQ(s.plant->numStates(), 2 * kQ + 17);
  const auto& f = *s.plant->dynamics();
  const auto g = s.plant->outputs({"metabolic_rate", "metabolic/shortening_heat",
                                   "metabolic/mechanical_work", "muscle_force/masseter_deep",
                                   "marker/lower_incisor/y"});
  std::mt19937 rng(11);
  for (int trial = 0; trial < 4; ++trial) {
    Eigen::VectorXd x, e;
    randomMovingState(s, rng, x, e);
    // step 1e-7 (times max(1, |w|)): the hyoid coordinates span millimetres and the 10 g
    // hyoid's accelerations reach 1e3 m/s^2; a 1e-6 step leaves ~4e-6 truncation error
    const DerivativeReport r = checkPointFunction(f, pointInput(x, e), 1e-7, 1e-6);
    std::printf("[ jacobian ] rigid jaw trial %d: dynamics %.1e, outputs ", trial, r.max_error);
    EXPECT_TRUE(r.ok(1e-6)) << "trial " << trial << ": max error " << r.max_error << " at "
                            << r.worst << ", missing " << r.missing;
    const DerivativeReport ro = checkPointFunction(*g, pointInput(x, e), 1e-7, 1e-6);
    std::printf("%.1e (max relative error)\n", ro.max_error);
    EXPECT_TRUE(ro.ok(1e-6)) << "trial " << trial << ": max error " << ro.max_error << " at "
                             << ro.worst << ", missing " << ro.missing;
  }
  g_rigid = false;
}

namespace {

/// Accelerations (rad/s^2, m/s^2) at rest (v = 0, tendons at isometric equilibrium) for
/// coordinates q and activations a (excitations = activations, so da/dt = 0).
Eigen::VectorXd restAccelerations(const Eigen::VectorXd& q, const Eigen::VectorXd& a) {
  const Eigen::VectorXd x = tasks::restingState(setup(), q, a);
  return xdot(pointInput(x, a)).segment(kQ, kQ);
}

/// Newton on 4 unknowns with a finite-difference Jacobian; returns the final residual norm.
template <class F>
double newton4(F residual, Eigen::Vector4d& z, const Eigen::Vector4d& h, double lim) {
  for (int it = 0; it < 40; ++it) {
    const Eigen::Vector4d r = residual(z);
    if (r.norm() < 1e-12) break;
    Eigen::Matrix4d J;
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector4d zp = z, zm = z;
      zp[k] += h[k];
      zm[k] -= h[k];
      J.col(k) = (residual(zp) - residual(zm)) / (2 * h[k]);
    }
    Eigen::Vector4d dz = J.fullPivLu().solve(-r);
    for (int k = 0; k < 4; ++k) dz[k] = std::clamp(dz[k], -lim, lim);
    z += dz;
  }
  return residual(z).norm();
}

std::vector<int> closerIndices() {
  std::vector<int> c;
  for (const char* n : {"temporalis_anterior", "temporalis_middle", "temporalis_posterior",
                        "masseter_superficial", "masseter_deep", "medial_pterygoid"})
    c.push_back(muscleIndex(n));
  return c;
}

}  // namespace

// Rest position: all muscles at activation 1e-4, solve for the pose where gravity, passive
// muscle elasticity, the occlusal stop, the fossa wall and the hyoid suspension balance. The
// closers' passive tension holds the jaw slightly open (clinical rest position: a 2-4 mm gap).
class JawRest : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override { g_rigid = GetParam(); }
  void TearDown() override { g_rigid = false; }
};

TEST_P(JawRest, PassiveRestPositionUnderGravity) {
  Eigen::Vector4d z(0.01, 0.0005, 0.0, 0.0);  // theta, s, hyoid_x, hyoid_y
  const Eigen::VectorXd a = Eigen::VectorXd::Constant(17, 1e-4);
  auto residual = [&](const Eigen::Vector4d& q) {
    const Eigen::VectorXd acc = restAccelerations(q, a);
    return Eigen::Vector4d(acc[0], 0.01 * acc[1], 0.01 * acc[2], 0.01 * acc[3]);
  };
  newton4(residual, z, Eigen::Vector4d(1e-7, 1e-8, 1e-8, 1e-8), 0.002);
  const Eigen::VectorXd acc = restAccelerations(z, a);
  EXPECT_LT(std::abs(acc[0]), 1e-6) << "rad/s^2";
  EXPECT_LT(acc.tail(3).cwiseAbs().maxCoeff(), 1e-6) << "m/s^2";
  const auto w = pointInput(tasks::restingState(setup(), z, a), a);
  const double gap_mm = -1e3 * (output("marker/lower_incisor/y", w) + 0.0379);
  std::printf("[ rest     ] passive rest: incisor gap %.3f mm, theta %.4f rad, s %.3f mm, hyoid (%.3f, %.3f) mm\n",
              gap_mm, z[0], 1e3 * z[1], 1e3 * z[2], 1e3 * z[3]);
  EXPECT_GT(gap_mm, 0.2);
  EXPECT_LT(gap_mm, 4.0);
  EXPECT_GT(z[1], -0.0005);
  EXPECT_LT(z[1], 0.002);
}

// The jaw held closer to occlusion than its passive rest (0.25 mm gap, teeth not yet in
// contact): with every closer at the same activation a_c, solve for a_c and the free
// coordinates (condyle, hyoid) so that all accelerations vanish. Low closer activation.
TEST_P(JawRest, ClosedJawStaticEquilibriumUnderGravity) {
  const std::vector<int> closers = closerIndices();
  const double gap_mm = 0.25;
  const double theta = gap_mm * 1e-3 / 0.0794;
  auto state = [&](const Eigen::Vector4d& zz, Eigen::VectorXd& q, Eigen::VectorXd& a) {
    q.resize(kQ);
    q << theta, zz[1], zz[2], zz[3];
    a = Eigen::VectorXd::Constant(17, 1e-4);
    for (int m : closers) a[m] = zz[0];
  };
  auto residual = [&](const Eigen::Vector4d& zz) {
    Eigen::VectorXd q, a;
    state(zz, q, a);
    const Eigen::VectorXd acc = restAccelerations(q, a);
    return Eigen::Vector4d(acc[0], 0.01 * acc[1], 0.01 * acc[2], 0.01 * acc[3]);
  };
  Eigen::Vector4d z(0.01, 0.0005, 0.0, 0.0);  // a_c, s, hyoid_x, hyoid_y
  newton4(residual, z, Eigen::Vector4d(1e-7, 1e-8, 1e-8, 1e-8), 0.002);
  Eigen::VectorXd q, a;
  state(z, q, a);
  const Eigen::VectorXd acc = restAccelerations(q, a);
  EXPECT_LT(std::abs(acc[0]), 1e-6) << "jaw angular acceleration (rad/s^2)";
  EXPECT_LT(acc.tail(3).cwiseAbs().maxCoeff(), 1e-6) << "translational accelerations (m/s^2)";
  EXPECT_GT(z[0], 0.0) << "closers must pull";
  EXPECT_LT(z[0], 0.1) << "closer activation";
  EXPECT_GT(z[1], -0.0005) << "condyle stays in the fossa (s = " << 1e3 * z[1] << " mm)";
  EXPECT_LT(z[1], 0.002);
  EXPECT_LT(z.tail(2).cwiseAbs().maxCoeff(), 0.001) << "hyoid near its rest position";
  std::printf("[ rest     ] gap %.2f mm held by closer activation %.5f; s = %.3f mm, hyoid (%.3f, %.3f) mm\n",
              gap_mm, z[0], 1e3 * z[1], 1e3 * z[2], 1e3 * z[3]);
}

INSTANTIATE_TEST_SUITE_P(Tendons, JawRest, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Rigid" : "Elastic"; });
