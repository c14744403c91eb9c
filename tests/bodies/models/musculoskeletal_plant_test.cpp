// MusculoskeletalPlant on a small hand-built model: derivatives against finite differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <thread>

#include "bodies/models/musculoskeletal_plant.hpp"
#include "engine/function/derivative_check.hpp"

using namespace dynopt;
using namespace dynopt::bodies;

namespace {

/// L(q) = l0 + sum_j c_j q_j + 0.5 d q_0^2 over the spanned coordinates.
class PolyPath final : public MusclePathModel {
 public:
  PolyPath(std::vector<int> span, double l0, std::vector<double> c, double d)
      : span_(std::move(span)), l0_(l0), c_(std::move(c)), d_(d) {}
  const std::vector<int>& spannedCoordinates() const override { return span_; }
  void lengthAndGradient(const double* q, double& L, double* g) const override { eval(q, L, g); }
  void lengthAndGradient(const Dual* q, Dual& L, Dual* g) const override { eval(q, L, g); }

 private:
  template <class T>
  void eval(const T* q, T& L, T* g) const {
    L = T(l0_);
    for (size_t j = 0; j < span_.size(); ++j) {
      L += c_[j] * q[j];
      g[j] = T(c_[j]);
    }
    L += 0.5 * d_ * q[0] * q[0];
    g[0] += d_ * q[0];
  }
  std::vector<int> span_;
  double l0_;
  std::vector<double> c_;
  double d_;
};

ModelDescription smallModel() {
  ModelDescription m;
  m.name = "test_leg";
  auto box = [](const std::string& name, double mass, double len) {
    BodySpec b;
    b.name = name;
    b.mass = mass;
    b.com = {0.0, -0.5 * len, 0.0};
    b.inertia = Eigen::Vector3d(mass * len * len / 12, 0.01 * mass, mass * len * len / 12).asDiagonal();
    return b;
  };
  JointSpec j0 = JointSpec::slider("ground_pelvis", "pelvis_ty", Eigen::Vector3d::UnitY());
  j0.coordinates[0].default_value = 0.95;
  m.bodies.push_back({box("pelvis", 20.0, 0.2), "ground", j0});
  JointSpec hip = JointSpec::hinge("hip", "hip_flexion", Eigen::Vector3d::UnitZ());
  m.bodies.push_back({box("thigh", 8.0, 0.45), "pelvis", hip});
  JointSpec knee = JointSpec::hinge("knee", "knee_angle", Eigen::Vector3d::UnitZ());
  knee.parent_frame = RigidTransform::fromTranslation({0.0, -0.45, 0.0});
  m.bodies.push_back({box("shank_r", 3.5, 0.45), "thigh", knee});
  MuscleSpec hipm;
  hipm.name = "hip_flexor";
  hipm.parameters.max_isometric_force = 1500;
  hipm.parameters.optimal_fiber_length = 0.1;
  hipm.parameters.tendon_slack_length = 0.1;
  m.muscles.push_back(hipm);
  MuscleSpec bi = hipm;
  bi.name = "biarticular";
  bi.parameters.pennation_at_optimal = 0.2;
  m.muscles.push_back(bi);
  for (double x : {-0.05, 0.1}) {
    ContactSpec c;
    c.name = "heel" + std::to_string(x);
    c.body = "shank_r";
    c.location = {x, -0.45, 0.0};
    m.contacts.push_back(c);
  }
  m.markers.push_back({"toe", "shank_r", {0.12, -0.46, 0.01}});
  CoordinateLimitSpec lim;
  lim.coordinate = "knee_angle";
  lim.damping = 0.5;
  lim.stiffness = 1.0;
  lim.limit_lower = -2.0;
  lim.limit_upper = 0.1;
  lim.limit_stiffness = 2.0;
  m.coordinate_limits.push_back(lim);
  return m;
}

std::vector<MusclePathPtr> smallPaths() {
  return {std::make_shared<PolyPath>(std::vector<int>{1}, 0.21, std::vector<double>{-0.04}, 0.01),
          std::make_shared<PolyPath>(std::vector<int>{1, 2}, 0.22,
                                     std::vector<double>{0.03, -0.02}, -0.01)};
}

std::vector<double> randomState(const MusculoskeletalPlant& p, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-0.3, 0.3);
  const auto pl = p.pointLayout();
  std::vector<double> w(pl.size());
  w[0] = 0.1;
  w[pl.x(0)] = 0.9 + 0.05 * U(rng);  // pelvis height: foot near the ground
  for (int i = 1; i < 3; ++i) w[pl.x(i)] = U(rng);
  for (int i = 3; i < 6; ++i) w[pl.x(i)] = 2 * U(rng);
  for (int m = 0; m < 2; ++m) {
    w[pl.x(6 + m)] = 0.3 + U(rng);  // activation
    if (p.tendonStateIndex(m) >= 0) w[pl.x(p.tendonStateIndex(m))] = 0.4 + U(rng);  // F~T
    w[pl.u(m)] = 0.5 + U(rng);
  }
  return w;
}

}  // namespace

TEST(MusculoskeletalPlant, LayoutAndNames) {
  MusculoskeletalPlantOptions o;
  o.reserve_coordinates = {"hip*"};
  MusculoskeletalPlant p(smallModel(), smallPaths(), o);
  EXPECT_EQ(p.numStates(), 2 * 3 + 2 * 2);
  EXPECT_EQ(p.numControls(), 2 + 1);
  EXPECT_EQ(p.states()[0].name, "q/pelvis_ty");
  EXPECT_EQ(p.states()[6].name, "a/hip_flexor");
  EXPECT_EQ(p.controls()[2].name, "tau/hip_flexion");
  EXPECT_THROW(p.outputs({"com/w"}), InputError);
}

TEST(MusculoskeletalPlant, DynamicsJacobianMatchesFiniteDifferences) {
  MusculoskeletalPlantOptions o;
  o.reserve_coordinates = {"*"};
  o.reserve_optimal_force = 20.0;
  MusculoskeletalPlant p(smallModel(), smallPaths(), o);
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto w = randomState(p, seed);
    const auto r = checkPointFunction(*p.dynamics(), w, 1e-6, 1e-6);
    EXPECT_TRUE(r.ok(1e-6)) << r.max_error << " at " << r.worst << " missing " << r.missing;
  }
}

TEST(MusculoskeletalPlant, OutputsJacobianMatchesFiniteDifferences) {
  MusculoskeletalPlant p(smallModel(), smallPaths());
  const auto f = p.outputs({"com/y", "com_velocity/x", "grf/right/y", "grf/total/x",
                            "metabolic_rate", "metabolic/shortening_heat",
                            "muscle_force/biarticular", "metabolic_rate/hip_flexor",
                            "marker/toe/y", "marker_velocity/toe/x"});
  for (unsigned seed : {4u, 5u}) {
    const auto w = randomState(p, seed);
    const auto r = checkPointFunction(*f, w, 1e-6, 1e-6);
    EXPECT_TRUE(r.ok(1e-6)) << r.max_error << " at " << r.worst << " missing " << r.missing;
    std::vector<double> y(f->numOutputs());
    auto ws = f->createWorkspace();
    f->eval(ws.get(), w.data(), y.data());
    // the smooth Bhargava model clamps the total at >= 0 (strongly lengthening muscles give ~0)
    EXPECT_GE(y[4], 0.0) << "metabolic rate " << y[4] << " shortening " << y[5] << " F " << y[6];
  }
}

namespace {
/// The small model's options for the implicit form, with a 20 N m reserve on every coordinate.
MusculoskeletalPlantOptions implicitWithReserves() {
  MusculoskeletalPlantOptions o;
  o.reserve_coordinates = {"*"};
  o.reserve_optimal_force = 20.0;
  o.implicit_multibody = true;
  return o;
}
}  // namespace

TEST(MusculoskeletalPlant, ImplicitFormDerivativesAndConsistency) {
  MusculoskeletalPlantOptions o = implicitWithReserves();
  MusculoskeletalPlant imp(smallModel(), smallPaths(), o);
  o.implicit_multibody = false;
  MusculoskeletalPlant exp(smallModel(), smallPaths(), o);
  EXPECT_EQ(imp.numControls(), exp.numControls() + 3);
  const auto pcs = imp.pathConstraints();
  ASSERT_EQ(pcs.size(), 1u);
  for (unsigned seed : {7u, 8u}) {
    // explicit accelerations plugged into the implicit residual give zero
    const auto we = randomState(exp, seed);
    std::vector<double> xdot(exp.numStates());
    auto wsx = exp.dynamics()->createWorkspace();
    exp.dynamics()->eval(wsx.get(), we.data(), xdot.data());
    std::vector<double> wi = we;
    wi.resize(imp.pointLayout().size());
    for (int i = 0; i < 3; ++i) wi[imp.pointLayout().u(exp.numControls() + i)] = xdot[3 + i];
    std::vector<double> r(3);
    auto wsr = pcs[0].fn->createWorkspace();
    pcs[0].fn->eval(wsr.get(), wi.data(), r.data());
    for (double v : r) EXPECT_NEAR(v, 0.0, 1e-8);
    const auto c1 = checkPointFunction(*pcs[0].fn, wi, 1e-6, 1e-6);
    EXPECT_TRUE(c1.ok(1e-6)) << c1.max_error << " at " << c1.worst << " missing " << c1.missing;
    const auto c2 = checkPointFunction(*imp.dynamics(), wi, 1e-6, 1e-6);
    EXPECT_TRUE(c2.ok(1e-6)) << c2.max_error << " at " << c2.worst << " missing " << c2.missing;
  }
}

TEST(MusculoskeletalPlant, ImplicitResidualScaleDividesTheRowsAndTheirJacobian) {
  MusculoskeletalPlantOptions o = implicitWithReserves();
  MusculoskeletalPlant unit(smallModel(), smallPaths(), o);
  o.implicit_residual_scale = 8.0;
  MusculoskeletalPlant scaled(smallModel(), smallPaths(), o);
  const auto f1 = unit.pathConstraints().at(0).fn;
  const auto f8 = scaled.pathConstraints().at(0).fn;
  auto w = randomState(unit, 9u);
  for (int i = 0; i < 3; ++i) w[unit.pointLayout().u(2 + 3 + i)] = 4.0 * (i - 1);
  std::vector<double> r1(3), r8(3), j1(f1->jacobianSparsity().size()),
      j8(f8->jacobianSparsity().size());
  auto ws1 = f1->createWorkspace();
  auto ws8 = f8->createWorkspace();
  f1->evalJacobian(ws1.get(), w.data(), r1.data(), j1.data());
  f8->evalJacobian(ws8.get(), w.data(), r8.data(), j8.data());
  ASSERT_EQ(j1.size(), j8.size());
  double largest = 0.0;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r8[i], r1[i] / 8.0, 1e-12 * (1.0 + std::abs(r1[i])));
    largest = std::max(largest, std::abs(r1[i]));
  }
  EXPECT_GT(largest, 1.0);  // a point off the dynamics: the residual is not 0 / 8
  for (size_t k = 0; k < j1.size(); ++k)
    EXPECT_NEAR(j8[k], j1[k] / 8.0, 1e-12 * (1.0 + std::abs(j1[k])));
  const auto c = checkPointFunction(*f8, w, 1e-6, 1e-6);
  EXPECT_TRUE(c.ok(1e-6)) << c.max_error << " at " << c.worst << " missing " << c.missing;
}

TEST(MusculoskeletalPlant, RigidTendonsLayoutAndErrors) {
  MusculoskeletalPlantOptions o;
  o.rigid_tendons = {"bi*"};
  MusculoskeletalPlant p(smallModel(), smallPaths(), o);
  EXPECT_EQ(p.numStates(), 2 * 3 + 2 + 1);  // one ft/ state left
  EXPECT_FALSE(p.rigidTendon(0));
  EXPECT_TRUE(p.rigidTendon(1));
  EXPECT_EQ(p.tendonStateIndex(0), 8);
  EXPECT_EQ(p.tendonStateIndex(1), -1);
  EXPECT_EQ(p.states()[8].name, "ft/hip_flexor");
  o.rigid_tendons = {"*", "quadriceps"};
  try {
    MusculoskeletalPlant bad(smallModel(), smallPaths(), o);
    FAIL() << "a glob that matches no muscle must throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rigid_tendons[1]: no muscle matches 'quadriceps'"),
              std::string::npos)
        << e.what();
  }
}

TEST(MusculoskeletalPlant, RigidTendonDerivativesMatchFiniteDifferences) {
  for (const std::vector<std::string>& rigid :
       {std::vector<std::string>{"biarticular"}, std::vector<std::string>{"*"}}) {
    for (bool implicit : {false, true}) {
      MusculoskeletalPlantOptions o;
      o.reserve_coordinates = {"*"};
      o.reserve_optimal_force = 20.0;
      o.rigid_tendons = rigid;
      o.implicit_multibody = implicit;
      MusculoskeletalPlant p(smallModel(), smallPaths(), o);
      const auto out = p.outputs({"metabolic_rate", "metabolic/mechanical_work",
                                  "muscle_force/biarticular", "muscle_force/hip_flexor",
                                  "metabolic_rate/biarticular", "com/y"});
      for (unsigned seed : {11u, 12u, 13u}) {
        auto w = randomState(p, seed);
        if (implicit)
          for (int i = 0; i < 3; ++i) w[p.pointLayout().u(2 + 3 + i)] = 3.0 * (i - 1);
        // step 1e-5: a rigid tendon's force follows v (force-velocity curve), accelerations
        // reach ~1e3 here and a 1e-6 step would leave ~1e-6 of round-off in the differences
        const auto r = checkPointFunction(*p.dynamics(), w, 1e-5, 1e-6);
        EXPECT_TRUE(r.ok(1e-6)) << rigid.size() << implicit << ": " << r.max_error << " at "
                                << r.worst << " missing " << r.missing;
        const auto ro = checkPointFunction(*out, w, 1e-6, 1e-6);
        EXPECT_TRUE(ro.ok(1e-6)) << ro.max_error << " at " << ro.worst << " missing "
                                 << ro.missing;
        for (const auto& pc : p.pathConstraints()) {
          const auto rc = checkPointFunction(*pc.fn, w, 1e-6, 1e-6);
          EXPECT_TRUE(rc.ok(1e-6)) << rc.max_error << " at " << rc.worst;
        }
      }
    }
  }
}

TEST(MusculoskeletalPlant, RigidTendonForceIsTheStiffTendonLimit) {
  // the rigid plant's muscle force equals the elastic plant's F0 F~T when F~T is the
  // isometric equilibrium of a nearly inextensible tendon at v = 0
  ModelDescription stiff = smallModel();
  for (auto& m : stiff.muscles) m.parameters.tendon_strain_at_max_force = 1e-5;
  MusculoskeletalPlantOptions o;
  o.rigid_tendons = {"*"};
  MusculoskeletalPlant rig(smallModel(), smallPaths(), o);
  const auto f = rig.outputs({"muscle_force/hip_flexor", "muscle_force/biarticular"});
  auto ws = f->createWorkspace();
  const auto pl = rig.pointLayout();
  std::vector<double> w(pl.size(), 0.0);
  w[pl.x(0)] = 0.95;
  w[pl.x(1)] = 0.3;   // hip (rad)
  w[pl.x(2)] = -0.4;  // knee (rad)
  for (double a : {0.05, 0.5, 1.0}) {
    w[pl.x(6)] = w[pl.x(7)] = a;
    double F[2];
    f->eval(ws.get(), w.data(), F);
    const auto paths = smallPaths();
    for (int m = 0; m < 2; ++m) {
      const auto& sp = paths[m]->spannedCoordinates();
      double qs[3], L, g[3];
      for (size_t j = 0; j < sp.size(); ++j) qs[j] = w[pl.x(sp[j])];
      paths[m]->lengthAndGradient(qs, L, g);
      const HillMuscle muscle(stiff.muscles[m].parameters);
      const double ft = muscle.calcIsometricEquilibriumNormTendonForce(a, L);
      EXPECT_NEAR(F[m], 1500.0 * ft, 1e-3 * 1500.0) << "muscle " << m << " a " << a;
      EXPECT_GT(F[m], 1.0);
    }
  }
}

TEST(MusculoskeletalPlant, PassiveScalingEqualsTheModelKeyAndKeepsExactDerivatives) {
  // plant option passive_scaling {muscles: [bi*], factor: 0.3} = the model key
  // passive_force_scale 0.3 on that muscle; both with a non-default passive strain (0.35)
  ModelDescription keyed = smallModel(), strained = smallModel();
  for (auto* d : {&keyed, &strained})
    for (auto& m : d->muscles) m.parameters.passive_strain_at_max_force = 0.35;
  keyed.muscles[1].parameters.passive_force_scale = 0.3;
  MusculoskeletalPlantOptions o;
  o.passive_scaling.muscles = {"bi*"};
  o.passive_scaling.factor = 0.3;
  MusculoskeletalPlant a(strained, smallPaths(), o), b(keyed, smallPaths(), {}),
      plain(strained, smallPaths(), {});
  const std::vector<std::string> names = {"muscle_force/hip_flexor", "muscle_force/biarticular",
                                          "metabolic_rate"};
  const auto fa = a.outputs(names), fb = b.outputs(names);
  const auto da = a.dynamics(), db = b.dynamics(), dp = plain.dynamics();
  auto wa = fa->createWorkspace(), wb = fb->createWorkspace();
  auto va = da->createWorkspace(), vb = db->createWorkspace(), vp = dp->createWorkspace();
  const size_t nx = da->numOutputs();
  bool differs = false;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const auto w = randomState(a, seed);
    double ya[3], yb[3];
    fa->eval(wa.get(), w.data(), ya);
    fb->eval(wb.get(), w.data(), yb);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(ya[i], yb[i]) << names[i] << " seed " << seed;
    std::vector<double> xa(nx), xb(nx), xp(nx);
    da->eval(va.get(), w.data(), xa.data());
    db->eval(vb.get(), w.data(), xb.data());
    dp->eval(vp.get(), w.data(), xp.data());
    EXPECT_EQ(xa, xb) << "seed " << seed;
    differs = differs || xa != xp;
    const auto r = checkPointFunction(*a.dynamics(), w, 1e-6, 1e-6);
    EXPECT_TRUE(r.ok(1e-6)) << r.max_error << " at " << r.worst << " missing " << r.missing;
    const auto ro = checkPointFunction(*fa, w, 1e-6, 1e-6);
    EXPECT_TRUE(ro.ok(1e-6)) << ro.max_error << " at " << ro.worst;
  }
  EXPECT_TRUE(differs) << "the scaled muscle's force never changed";
  o.passive_scaling.muscles = {"bi*", "quadriceps"};
  try {
    MusculoskeletalPlant bad(smallModel(), smallPaths(), o);
    FAIL() << "accepted a glob that matches no muscle";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("passive_scaling.muscles[1]: no muscle matches"),
              std::string::npos)
        << e.what();
  }
}

TEST(MusculoskeletalPlant, ContactSmoothingEqualsTheModelKeyAndKeepsExactDerivatives) {
  // plant option contact_smoothing 2 mm = every contact's penetration_smoothing 2 mm in the
  // model; the wider onset carries load above the ground, where the model's does not
  ModelDescription keyed = smallModel();
  for (auto& c : keyed.contacts) c.parameters.penetration_smoothing = 2e-3;
  MusculoskeletalPlantOptions o;
  o.contact_smoothing = 2e-3;
  MusculoskeletalPlant a(smallModel(), smallPaths(), o), b(keyed, smallPaths(), {}),
      plain(smallModel(), smallPaths(), {});
  const std::vector<std::string> names = {"grf/total/y", "grf/total/x"};
  const auto fa = a.outputs(names), fb = b.outputs(names), fp = plain.outputs(names);
  auto wa = fa->createWorkspace(), wb = fb->createWorkspace(), wp = fp->createWorkspace();
  bool wider = false;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const auto w = randomState(a, seed);
    double ya[2], yb[2], yp[2];
    fa->eval(wa.get(), w.data(), ya);
    fb->eval(wb.get(), w.data(), yb);
    fp->eval(wp.get(), w.data(), yp);
    EXPECT_EQ(ya[0], yb[0]) << "seed " << seed;
    EXPECT_EQ(ya[1], yb[1]) << "seed " << seed;
    wider = wider || ya[0] > yp[0];
    const auto r = checkPointFunction(*a.dynamics(), w, 1e-6, 1e-6);
    EXPECT_TRUE(r.ok(1e-6)) << r.max_error << " at " << r.worst << " missing " << r.missing;
    const auto ro = checkPointFunction(*fa, w, 1e-6, 1e-6);
    EXPECT_TRUE(ro.ok(1e-6)) << ro.max_error << " at " << ro.worst;
  }
  EXPECT_TRUE(wider) << "the wider onset never raised the vertical force";
}

TEST(MusculoskeletalPlant, MetabolicSmoothingOptionsWidenTheSwitchesWithExactDerivatives) {
  // wider Bhargava switches (velocity 0.05 m/s, power clamp 1 W/kg) change the metabolic rate
  // only near the switches, keep exact derivatives, and are refused with umberger2003
  MusculoskeletalPlantOptions o;
  o.metabolic_velocity_smoothing = 0.05;
  o.metabolic_power_smoothing = 1.0;
  MusculoskeletalPlant a(smallModel(), smallPaths(), o), plain(smallModel(), smallPaths(), {});
  const std::vector<std::string> names = {"metabolic_rate", "metabolic_rate_with_basal"};
  const auto fa = a.outputs(names), fp = plain.outputs(names);
  auto wa = fa->createWorkspace(), wp = fp->createWorkspace();
  bool differs = false;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const auto w = randomState(a, seed);
    double ya[2], yp[2];
    fa->eval(wa.get(), w.data(), ya);
    fp->eval(wp.get(), w.data(), yp);
    differs = differs || ya[0] != yp[0];
    EXPECT_NEAR(ya[1] - ya[0], yp[1] - yp[0], 1e-12);  // the basal rate is untouched
    const auto r = checkPointFunction(*fa, w, 1e-6, 1e-6);
    EXPECT_TRUE(r.ok(1e-6)) << r.max_error << " at " << r.worst << " missing " << r.missing;
  }
  EXPECT_TRUE(differs) << "the smoothing options changed nothing";
  o.metabolic_model = MetabolicModel::Umberger2003;
  EXPECT_THROW(MusculoskeletalPlant(smallModel(), smallPaths(), o), InputError);
}

TEST(MusculoskeletalPlant, FunctionsAreThreadSafeWithOwnWorkspaces) {
  // The functions keep all scratch in their workspaces (multiple shooting integrates intervals
  // on threads sharing one function object): two threads evaluating different states with
  // their own workspaces get exactly the single-threaded values and Jacobians.
  MusculoskeletalPlantOptions o;
  o.reserve_coordinates = {"*"};
  MusculoskeletalPlant p(smallModel(), smallPaths(), o);
  const std::vector<PointFunctionPtr> fns = {
      p.dynamics(), p.outputs({"com/y", "grf/total/y", "metabolic_rate", "muscle_force/biarticular",
                               "metabolic_rate/hip_flexor", "marker_velocity/toe/x"})};
  for (const auto& f : fns) {
    const std::vector<double> w1 = randomState(p, 7), w2 = randomState(p, 8);
    const size_t ny = f->numOutputs(), nj = f->jacobianSparsity().size();
    auto reference = [&](const std::vector<double>& w) {
      std::vector<double> y(ny), j(nj);
      auto ws = f->createWorkspace();
      f->evalJacobian(ws.get(), w.data(), y.data(), j.data());
      y.insert(y.end(), j.begin(), j.end());
      return y;
    };
    const std::vector<double> r1 = reference(w1), r2 = reference(w2);
    std::atomic<int> mismatches{0};
    auto work = [&](const std::vector<double>& w, const std::vector<double>& r) {
      auto ws = f->createWorkspace();
      std::vector<double> y(ny), j(nj);
      for (int it = 0; it < 300; ++it) {
        f->evalJacobian(ws.get(), w.data(), y.data(), j.data());
        y.insert(y.end(), j.begin(), j.end());
        if (y != r) ++mismatches;
        y.resize(ny);
      }
    };
    std::thread t1(work, std::cref(w1), std::cref(r1)), t2(work, std::cref(w2), std::cref(r2));
    t1.join();
    t2.join();
    EXPECT_EQ(mismatches.load(), 0) << f->name();
  }
}

namespace {

/// The small model with a tilted hip axis (the leg swings out of the x-y plane, so the z
/// separation of bodies changes), gravity g, and markers at the pelvis and shank origins.
ModelDescription spatialModel(const Eigen::Vector3d& g = {0.0, -9.80665, 0.0}) {
  ModelDescription m = smallModel();
  m.bodies[1].joint =
      JointSpec::hinge("hip", "hip_flexion", Eigen::Vector3d(0.3, 0.2, 1.0).normalized());
  m.gravity = g;
  m.markers.push_back({"pelvis_origin", "pelvis", Eigen::Vector3d::Zero()});
  m.markers.push_back({"shank_origin", "shank_r", Eigen::Vector3d::Zero()});
  return m;
}

std::vector<double> evalOutputs(const MusculoskeletalPlant& p, const std::vector<std::string>& n,
                                const std::vector<double>& w) {
  const auto f = p.outputs(n);
  auto ws = f->createWorkspace();
  std::vector<double> y(n.size());
  f->eval(ws.get(), w.data(), y.data());
  return y;
}

}  // namespace

TEST(MusculoskeletalPlant, EveryOutputOfTheTableMatchesFiniteDifferences) {
  // all outputs the model offers, in one function (elastic and rigid tendons), at two states:
  // a new entry of the outputs table is checked here without a test of its own
  MusculoskeletalPlantOptions o;
  o.rigid_tendons = {"bi*"};
  const MusculoskeletalPlant p(spatialModel(), smallPaths(), o);
  const auto names = p.outputNames();
  ASSERT_GT(names.size(), 30u);
  for (const auto& n : names) EXPECT_FALSE(p.outputUnit(n).empty()) << n;
  const auto f = p.outputs(names);
  for (unsigned seed : {21u, 22u}) {
    const auto w = randomState(p, seed);
    const auto r = checkPointFunction(*f, w, 1e-6, 1e-6);
    EXPECT_TRUE(r.ok(1e-6)) << r.max_error << " at " << r.worst << " missing " << r.missing;
    // one output alone gives the same values as in the long list
    const auto all = evalOutputs(p, names, w);
    for (size_t i = 0; i < names.size(); i += 7)
      EXPECT_EQ(evalOutputs(p, {names[i]}, w)[0], all[i]) << names[i];
  }
}

TEST(MusculoskeletalPlant, OutputUnits) {
  const MusculoskeletalPlant p(smallModel(), smallPaths());
  EXPECT_EQ(p.outputUnit("com/y"), "m");
  EXPECT_EQ(p.outputUnit("com_velocity/x"), "m/s");
  EXPECT_EQ(p.outputUnit("com/apex_height"), "m");
  EXPECT_EQ(p.outputUnit("grf/right/y"), "N");
  EXPECT_EQ(p.outputUnit("grf/total/z"), "N");
  EXPECT_EQ(p.outputUnit("marker/toe/x"), "m");
  EXPECT_EQ(p.outputUnit("marker_velocity/toe/x"), "m/s");
  EXPECT_EQ(p.outputUnit("separation/pelvis/shank_r"), "m");
  EXPECT_EQ(p.outputUnit("muscle_force/hip_flexor"), "N");
  EXPECT_EQ(p.outputUnit("metabolic_rate"), "W");
  EXPECT_EQ(p.outputUnit("metabolic_rate_with_basal"), "W");
  EXPECT_EQ(p.outputUnit("metabolic/mechanical_work"), "W");
  EXPECT_EQ(p.outputUnit("metabolic_rate/biarticular"), "W");
  EXPECT_EQ(p.outputUnit("no_such_output"), "");
}

TEST(MusculoskeletalPlant, ApexHeightIsTheBallisticPeakOfTheMassCentre) {
  // h = u.c + smax(u.v_c, 0)^2 / (2 |g|), u = -g/|g|, smax(v, 0) = (v + sqrt(v^2 + eps^2)) / 2
  // with eps = 0.01 m/s; gravity vertical and tilted
  for (const Eigen::Vector3d& g :
       {Eigen::Vector3d(0.0, -9.80665, 0.0), Eigen::Vector3d(1.0, -9.0, 2.0)}) {
    const MusculoskeletalPlant p(spatialModel(g), smallPaths());
    const std::vector<std::string> n = {"com/apex_height", "com/x",          "com/y",
                                        "com/z",           "com_velocity/x", "com_velocity/y",
                                        "com_velocity/z"};
    const Eigen::Vector3d up = -g / g.norm();
    for (unsigned seed : {31u, 32u, 33u, 34u}) {
      auto w = randomState(p, seed);
      for (double vy : {2.0, 0.0, -1.5}) {
        w[p.pointLayout().x(3)] = vy;  // pelvis_ty speed: the whole body rises or falls
        const auto y = evalOutputs(p, n, w);
        const Eigen::Vector3d c(y[1], y[2], y[3]), v(y[4], y[5], y[6]);
        const double vu = up.dot(v), s = 0.5 * (vu + std::sqrt(vu * vu + 1e-4));
        EXPECT_NEAR(y[0], up.dot(c) + s * s / (2.0 * g.norm()), 1e-12);
        if (vu > 0.5) {
          EXPECT_NEAR(y[0], up.dot(c) + vu * vu / (2.0 * g.norm()), 1e-5);
        }
        if (vu < -0.5) {
          EXPECT_NEAR(y[0], up.dot(c), 1e-6);
        }
        const auto r = checkPointFunction(*p.outputs({"com/apex_height"}), w, 1e-6, 1e-6);
        EXPECT_TRUE(r.ok(1e-6)) << r.max_error << " at " << r.worst << " missing " << r.missing;
      }
    }
  }
  // without gravity there is no apex
  const MusculoskeletalPlant weightless(spatialModel(Eigen::Vector3d::Zero()), smallPaths());
  const auto names = weightless.outputNames();
  EXPECT_EQ(std::find(names.begin(), names.end(), "com/apex_height"), names.end());
  EXPECT_THROW(weightless.outputs({"com/apex_height"}), InputError);
}

TEST(MusculoskeletalPlant, ContactGapIsTheSoftMinimumZGapOfTwoBodiesSpheres) {
  // spheres on the thigh (two, radius 0.02 m) and the shank (the model's two heel spheres plus
  // one of radius 0.015 m), each with a marker at its centre
  ModelDescription m = spatialModel();
  const std::vector<std::pair<std::string, Eigen::Vector3d>> thigh = {
      {"thigh", {0.02, -0.2, 0.12}}, {"thigh", {-0.03, -0.3, 0.08}}};
  for (size_t i = 0; i < thigh.size(); ++i) {
    ContactSpec c;
    c.name = "thigh" + std::to_string(i);
    c.body = thigh[i].first;
    c.location = thigh[i].second;
    c.parameters.radius = 0.02;
    m.contacts.push_back(c);
  }
  ContactSpec extra;
  extra.name = "shank_extra";
  extra.body = "shank_r";
  extra.location = {0.05, -0.3, -0.04};
  extra.parameters.radius = 0.015;
  m.contacts.push_back(extra);
  for (size_t c = 0; c < m.contacts.size(); ++c)
    m.markers.push_back({"c" + std::to_string(c), m.contacts[c].body, m.contacts[c].location});
  const MusculoskeletalPlant p(m, smallPaths());
  const auto names = p.outputNames();
  const auto has = [&](const std::string& n) {
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  // both orders of the two bodies with spheres; none for a body without spheres or with itself
  EXPECT_TRUE(has("contact_gap/thigh/shank_r"));
  EXPECT_TRUE(has("contact_gap/shank_r/thigh"));
  EXPECT_FALSE(has("contact_gap/pelvis/shank_r"));
  EXPECT_FALSE(has("contact_gap/thigh/thigh"));
  EXPECT_EQ(p.outputUnit("contact_gap/thigh/shank_r"), "m");
  std::vector<std::string> n = {"contact_gap/thigh/shank_r", "contact_gap/shank_r/thigh"};
  for (size_t c = 0; c < m.contacts.size(); ++c) n.push_back("marker/c" + std::to_string(c) + "/z");
  const double eps = 1e-3;
  for (unsigned seed : {51u, 52u, 53u, 54u}) {
    const auto w = randomState(p, seed);
    const auto y = evalOutputs(p, n, w);
    const auto z = [&](size_t c) { return y[2 + c]; };
    const auto r = [&](size_t c) { return m.contacts[c].parameters.radius; };
    for (int order = 0; order < 2; ++order) {
      const std::string A = order == 0 ? "thigh" : "shank_r";
      double sum = 0.0, dmin = 1e9;
      int pairs = 0;
      for (size_t a = 0; a < m.contacts.size(); ++a)
        for (size_t b = 0; b < m.contacts.size(); ++b) {
          if (m.contacts[a].body != A || m.contacts[b].body == A) continue;
          const double d = (z(a) - r(a)) - (z(b) + r(b));
          sum += std::exp(-d / eps);
          dmin = std::min(dmin, d);
          ++pairs;
        }
      ASSERT_EQ(pairs, 6);
      // the formula (the pair gaps here are a few cm, so exp(-d/eps) is well inside double)
      EXPECT_NEAR(y[order], -eps * std::log(sum), 1e-12) << A;
      EXPECT_LE(y[order], dmin + 1e-15);
      EXPECT_GE(y[order], dmin - eps * std::log(6.0));
    }
    const auto rep = checkPointFunction(*p.outputs({n[0], n[1]}), w, 1e-6, 1e-6);
    EXPECT_TRUE(rep.ok(1e-6)) << rep.max_error << " at " << rep.worst << " missing "
                              << rep.missing;
  }
  // derivatives along a sweep of the hip and knee, where the closest pair changes
  auto w = randomState(p, 55u);
  for (double q = -1.2; q <= 1.2; q += 0.1) {
    w[p.pointLayout().x(1)] = q;
    w[p.pointLayout().x(2)] = -0.5 * q;
    const auto rep = checkPointFunction(*p.outputs({n[0], n[1]}), w, 1e-6, 1e-6);
    EXPECT_TRUE(rep.ok(1e-6)) << q << ": " << rep.max_error << " at " << rep.worst;
  }
}

TEST(MusculoskeletalPlant, SeparationIsTheZDistanceOfTwoBodyOrigins) {
  const MusculoskeletalPlant p(spatialModel(), smallPaths());
  const auto names = p.outputNames();
  const auto has = [&](const std::string& n) {
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  // each pair once, in model order (pelvis, thigh, shank_r)
  EXPECT_TRUE(has("separation/pelvis/thigh"));
  EXPECT_TRUE(has("separation/pelvis/shank_r"));
  EXPECT_TRUE(has("separation/thigh/shank_r"));
  EXPECT_FALSE(has("separation/shank_r/pelvis"));
  EXPECT_FALSE(has("separation/pelvis/pelvis"));
  const std::vector<std::string> n = {"separation/pelvis/shank_r", "marker/pelvis_origin/z",
                                      "marker/shank_origin/z"};
  for (unsigned seed : {41u, 42u, 43u}) {
    const auto w = randomState(p, seed);
    const auto y = evalOutputs(p, n, w);
    EXPECT_NEAR(y[0], y[1] - y[2], 1e-15);
    EXPECT_GT(std::abs(y[0]), 1e-3) << "the tilted hip moves the shank out of the x-y plane";
    const auto r = checkPointFunction(*p.outputs({n[0], "separation/thigh/shank_r"}), w, 1e-6,
                                      1e-6);
    EXPECT_TRUE(r.ok(1e-6)) << r.max_error << " at " << r.worst << " missing " << r.missing;
  }
}

TEST(MusculoskeletalPlant, ContactClearanceIsTheSphereBottomAboveTheGround) {
  // a marker at each contact sphere's centre: clearance = marker y - radius - ground height;
  // a clear sphere carries no load, a penetrating one does
  ModelDescription m = spatialModel();
  m.contacts[0].parameters.radius = 0.01;
  m.contacts[1].parameters.ground_height = 0.02;
  for (const auto& c : m.contacts) m.markers.push_back({"at_" + c.name, c.body, c.location});
  const MusculoskeletalPlant p(m, smallPaths());
  EXPECT_EQ(p.outputUnit("contact_clearance/" + m.contacts[0].name), "m");
  const std::vector<std::string> n = {
      "contact_clearance/" + m.contacts[0].name, "contact_clearance/" + m.contacts[1].name,
      "marker/at_" + m.contacts[0].name + "/y", "marker/at_" + m.contacts[1].name + "/y",
      "grf/total/y"};
  for (unsigned seed : {51u, 52u, 53u}) {
    const auto w = randomState(p, seed);
    const auto y = evalOutputs(p, n, w);
    EXPECT_NEAR(y[0], y[2] - 0.01, 1e-15);
    EXPECT_NEAR(y[1], y[3] - 0.02, 1e-15);
    const auto r = checkPointFunction(*p.outputs({n[0], n[1]}), w, 1e-6, 1e-6);
    EXPECT_TRUE(r.ok(1e-6)) << r.max_error << " at " << r.worst << " missing " << r.missing;
  }
  // lowered until both spheres are 1 mm clear: (almost) no ground force; 1 mm deep: force
  auto w = randomState(p, 54u);
  const int ty = p.pointLayout().x(0);  // pelvis_ty
  for (int j = 0; j < p.numCoordinates(); ++j) w[p.pointLayout().x(p.numCoordinates() + j)] = 0.0;
  for (double target : {1e-3, -1e-3}) {
    for (int it = 0; it < 2; ++it) {
      const auto y = evalOutputs(p, n, w);
      w[ty] += target - std::min(y[0], y[1]);
    }
    const auto y = evalOutputs(p, n, w);
    EXPECT_NEAR(std::min(y[0], y[1]), target, 1e-9);
    if (target > 0) EXPECT_LT(std::abs(y[4]), 1.0);
    else EXPECT_GT(y[4], 10.0);
  }
}
