// The report's kinematics (tasks/report/report_kinematics.hpp) against the plant's own
// outputs: contact forces summed per group equal grf/<group>/x|y|z (so the contact sphere
// positions and velocities are the plant's), markers equal marker/<name>/x|y|z, the polylines
// through the path points have the lengths of the plant's path surrogates (to the fit
// tolerance), segments are rigid, and each centre of pressure lies among its foot's contacts.
#include "tasks/report/report_kinematics.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <random>

#include "bodies/skeleton/skeleton_algorithms.hpp"

using namespace dynopt;
using namespace dynopt::tasks;
namespace fs = std::filesystem;

namespace {

const fs::path kModels = fs::path(DYNOPT_SOURCE_DIR) / "configs" / "models";

const MusculoskeletalSetup& setupOf(const std::string& name) {
  static std::map<std::string, MusculoskeletalSetup> cache;
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache.emplace(name, loadMusculoskeletalSetup((kModels / name).string(), {})).first;
  return it->second;
}

/// Plant outputs at the state x (controls 0.1).
std::vector<double> outputs(const MusculoskeletalSetup& s, const Eigen::VectorXd& x,
                            const std::vector<std::string>& names) {
  const auto& plant = *s.plant;
  const PointLayout L = plant.pointLayout();
  std::vector<double> w(L.size(), 0.1), y(names.size());
  w[0] = 0.0;
  for (int i = 0; i < L.nx; ++i) w[L.x(i)] = x[i];
  const auto f = plant.outputs(names);
  auto ws = f->createWorkspace();
  f->eval(ws.get(), w.data(), y.data());
  return y;
}

/// A pose with the feet pushed `depth` (m) into the ground and random speeds, so that every
/// contact term (spring, damping, friction) is active; x is the plant's state vector.
struct Pushed {
  Eigen::VectorXd q, qd, x;
};
Pushed pushedIntoGround(const MusculoskeletalSetup& s, double depth, unsigned seed) {
  const ReportKinematics kin(s);
  const auto& skel = s.skeleton;
  const int nq = skel.numCoordinates(), nm = static_cast<int>(s.model.muscles.size());
  Pushed p;
  p.q = skel.defaultCoordinates();
  const auto P = kin.pose(p.q, Eigen::VectorXd::Zero(nq));
  double low = 1e9;
  for (const auto& c : kin.contacts()) low = std::min(low, P.points[c.point].y() - c.radius);
  p.q[skel.coordinateIndex("pelvis_ty")] -= low - kin.groundHeight() + depth;
  p.x = restingState(s, p.q, Eigen::VectorXd::Constant(nm, 0.2));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  p.qd.resize(nq);
  for (int j = 0; j < nq; ++j) p.x[nq + j] = p.qd[j] = u(rng);
  return p;
}

}  // namespace

TEST(ReportKinematics, ContactForcesPerGroupEqualThePlantsGrfOutputs) {
  for (const char* model : {"planar_10dof_18mus.yaml", "fullbody_23dof_54mus.yaml"}) {
    const auto& s = setupOf(model);
    const ReportKinematics kin(s);
    ASSERT_EQ(kin.groups(), (std::vector<std::string>{"right", "left"})) << model;
    ASSERT_EQ(kin.contacts().size(), s.model.contacts.size());
    for (unsigned seed : {1u, 2u}) {
      const Pushed p = pushedIntoGround(s, 0.004, seed);
      const auto P = kin.pose(p.q, p.qd);
      std::vector<std::string> names;
      for (const auto& g : kin.groups())
        for (const char* ax : {"x", "y", "z"}) names.push_back("grf/" + g + "/" + ax);
      const auto y = outputs(s, p.x, names);
      for (size_t g = 0; g < kin.groups().size(); ++g) {
        EXPECT_GT(P.group_force[g].y(), 100.0) << model << " " << kin.groups()[g];  // loaded
        for (int a = 0; a < 3; ++a)
          EXPECT_NEAR(P.group_force[g][a], y[3 * g + a], 1e-9 * (1.0 + std::abs(y[3 * g + a])))
              << model << " " << names[3 * g + a];
      }
      // each centre of pressure lies within the bounding box of its group's contact points
      for (size_t g = 0; g < kin.groups().size(); ++g) {
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
        for (size_t c = 0; c < kin.contacts().size(); ++c)
          if (kin.contacts()[c].group == kin.groups()[g]) {
            lo = lo.cwiseMin(P.contact_point[c]);
            hi = hi.cwiseMax(P.contact_point[c]);
          }
        for (int a = 0; a < 3; ++a) {
          EXPECT_GE(P.group_cop[g][a], lo[a] - 1e-12);
          EXPECT_LE(P.group_cop[g][a], hi[a] + 1e-12);
        }
      }
    }
  }
}

TEST(ReportKinematics, ContactCentresAreTheModelsSpheresAndSegmentsJoinTheJointCentres) {
  const auto& s = setupOf("planar_10dof_18mus.yaml");
  const ReportKinematics kin(s);
  const Pushed a = pushedIntoGround(s, 0.0, 3), b = pushedIntoGround(s, 0.0, 4);
  Eigen::VectorXd q2 = a.q;
  for (int j = 3; j < q2.size(); ++j) q2[j] += 0.2;  // bend every joint below the pelvis
  const auto Pa = kin.pose(a.q, a.qd), Pb = kin.pose(q2, b.qd);
  // the contact centres: model locations through the body transforms of the skeleton
  bodies::SkeletonWorkspace<double> ws(s.skeleton);
  bodies::forwardKinematics<double>(s.skeleton, ws, q2);
  for (size_t c = 0; c < kin.contacts().size(); ++c) {
    const auto& cs = s.model.contacts[c];
    EXPECT_EQ(kin.contacts()[c].name, cs.name);
    EXPECT_EQ(kin.contacts()[c].radius, cs.parameters.radius);
    const Eigen::Vector3d p =
        bodies::pointPosition<double>(ws, s.skeleton.bodyIndex(cs.body), cs.location);
    EXPECT_LT((Pb.points[kin.contacts()[c].point] - p).norm(), 1e-12) << cs.name;
  }
  // at the default pose lowered onto the ground the lowest sphere just touches it
  double low = 1e9;
  for (const auto& c : kin.contacts()) low = std::min(low, Pa.points[c.point].y() - c.radius);
  EXPECT_NEAR(low, kin.groundHeight(), 1e-12);
  // a segment joins every body to its parent (joint centre to joint centre), plus the tips
  using K = ReportKinematics::PointKind;
  int links = 0;
  for (const auto& [i, j] : kin.segments()) {
    const auto &a = kin.points()[i], &b = kin.points()[j];
    EXPECT_EQ(a.kind, K::JointCentre);
    if (b.kind == K::JointCentre) {
      EXPECT_EQ(s.skeleton.body(b.body).parent, a.body);
      ++links;
    } else {
      // a tip or marker is fixed in the same body: the segment is rigid
      EXPECT_EQ(a.body, b.body);
      EXPECT_NEAR((Pa.points[i] - Pa.points[j]).norm(), (Pb.points[i] - Pb.points[j]).norm(),
                  1e-12);
    }
  }
  int non_root = 0;
  for (int b = 0; b < s.skeleton.numBodies(); ++b) non_root += s.skeleton.body(b).parent >= 0;
  EXPECT_EQ(links, non_root);
  // the thigh segment runs from the hip to the knee centre
  const int femur = s.skeleton.bodyIndex("femur_r"), tibia = s.skeleton.bodyIndex("tibia_r");
  bool thigh = false;
  for (const auto& [i, j] : kin.segments())
    if (kin.points()[i].body == femur && kin.points()[j].body == tibia) {
      thigh = true;
      EXPECT_GT((Pb.points[i] - Pb.points[j]).norm(), 0.3);  // a thigh is ~0.4 m long
    }
  EXPECT_TRUE(thigh);
  // the mass centre is the skeleton's
  EXPECT_LT((Pb.com - bodies::centerOfMassPosition<double>(s.skeleton, ws)).norm(), 1e-12);
}

TEST(ReportKinematics, PathPolylinesHaveTheSurrogateLengths) {
  int checked = 0;
  for (const char* model : {"planar_10dof_18mus.yaml", "jaw_hyoid.yaml"}) {
    const auto& s = setupOf(model);
    const ReportKinematics kin(s);
    const int nq = s.skeleton.numCoordinates();
    ASSERT_EQ(kin.muscles().size(), s.model.muscles.size());
    const Eigen::VectorXd q = s.skeleton.defaultCoordinates();
    const auto P = kin.pose(q, Eigen::VectorXd::Zero(nq));
    const Eigen::VectorXd L = musculotendonLengths(s, q);
    for (size_t m = 0; m < kin.muscles().size(); ++m) {
      const auto& mu = kin.muscles()[m];
      double len = 0.0;
      int prev = -1;
      for (size_t i = 0; i < mu.points.size(); ++i) {
        if (!P.active[m][i]) continue;
        if (prev >= 0) len += (P.points[mu.points[i]] - P.points[prev]).norm();
        prev = mu.points[i];
      }
      // the surrogates are fitted to the exact path to this tolerance (model path_fitting),
      // outside the bands around conditional-point switches where the fit blends the point in
      const bodies::MusclePath exact(s.skeleton, s.model.muscles[m].path);
      bool near_switch = false;
      for (const auto& [c, v] : exact.switches())
        near_switch = near_switch || std::abs(q[c] - v) < s.model.path_fitting.switch_blend_width;
      if (near_switch) continue;
      EXPECT_NEAR(len, L[m], s.model.path_fitting.tolerance) << model << " " << mu.name;
      ++checked;
    }
  }
  EXPECT_GE(checked, 16 + 17 - 4);  // all but the muscles near a switch (planar gastrocs)
}

TEST(ReportKinematics, MarkersEqualThePlantsMarkerOutputs) {
  const auto& s = setupOf("jaw_hyoid.yaml");
  const ReportKinematics kin(s);
  const int nq = s.skeleton.numCoordinates(), nm = static_cast<int>(s.model.muscles.size());
  Eigen::VectorXd q = s.skeleton.defaultCoordinates();
  q[s.skeleton.coordinateIndex("jaw_opening")] += 0.15;
  const Eigen::VectorXd x = restingState(s, q, Eigen::VectorXd::Constant(nm, 0.1));
  const auto P = kin.pose(q, Eigen::VectorXd::Zero(nq));
  int checked = 0;
  EXPECT_TRUE(kin.groups().empty());  // no feet: no ground reaction forces
  for (size_t k = 0; k < kin.points().size(); ++k) {
    const auto& pt = kin.points()[k];
    if (pt.kind != ReportKinematics::PointKind::Marker) continue;
    const auto y = outputs(s, x, {"marker/" + pt.name + "/x", "marker/" + pt.name + "/y",
                                  "marker/" + pt.name + "/z"});
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(P.points[k][a], y[a], 1e-12) << pt.name;
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(s.model.markers.size()));
  EXPECT_GE(checked, 3);
}
