// Tests of the OpenSim importer and of the shipped model files (bodies/models/osim_import.hpp);
// the whole conversion as `dynopt import-osim` runs it is tested in tests/app/import_osim_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bodies/models/model_file.hpp"
#include "bodies/models/model_paths.hpp"
#include "bodies/models/model_summary.hpp"
#include "bodies/models/osim_conversion.hpp"
#include "bodies/models/osim_import.hpp"
#include "bodies/paths/path_fitting.hpp"
#include "bodies/skeleton/skeleton_algorithms.hpp"
#include "engine/core/error.hpp"
#include "engine/io/read_root.hpp"
#include "tests/support/model_files.hpp"

namespace dynopt::bodies {
namespace {

namespace fs = std::filesystem;

using testing::kGait10;
using testing::kGait2354;
using testing::kJumper;
using testing::kModels;

bool isTrunk(const std::string& n) {
  return n.rfind("ercspn", 0) == 0 || n.rfind("intobl", 0) == 0 || n.rfind("extobl", 0) == 0;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(OsimImport, Gait2354CountsAndMass) {
  SKIP_WITHOUT_SHARED();
  const ModelDescription d = importOsim(kGait2354);
  const SkeletonModel sk = d.buildSkeleton();
  EXPECT_EQ(sk.numBodies(), 12);
  EXPECT_EQ(sk.numCoordinates(), 23);
  EXPECT_NEAR(sk.totalMass(), 75.1646, 1e-4);
  ASSERT_EQ(d.muscles.size(), 54u);
  int right = 0, left = 0, trunk = 0;
  for (const MuscleSpec& m : d.muscles) {
    if (isTrunk(m.name))
      ++trunk;
    else if (m.name.ends_with("_r"))
      ++right;
    else if (m.name.ends_with("_l"))
      ++left;
  }
  EXPECT_EQ(right, 24);
  EXPECT_EQ(left, 24);
  EXPECT_EQ(trunk, 6);
  EXPECT_EQ(d.gravity, Eigen::Vector3d(0, -9.80665, 0));
  EXPECT_NE(d.credit.find("CCBY 3.0"), std::string::npos);
  // 166 path points in the file: 150 fixed, 12 conditional, 4 moving
  int fixed = 0, cond = 0, moving = 0;
  for (const MuscleSpec& m : d.muscles)
    for (const PathPointSpec& p : m.path) (p.conditional ? cond : p.moving ? moving : fixed)++;
  EXPECT_EQ(fixed, 150);  // models.md says 204: it counted the 54 <PathPointSet> tags too
  EXPECT_EQ(cond, 12);
  EXPECT_EQ(moving, 4);
  // parameters of one muscle (models.md 1.4)
  const auto it = std::find_if(d.muscles.begin(), d.muscles.end(),
                               [](const MuscleSpec& m) { return m.name == "rect_fem_r"; });
  ASSERT_NE(it, d.muscles.end());
  const MuscleSpec& rf = *it;
  EXPECT_DOUBLE_EQ(rf.parameters.max_isometric_force, 1169);
  EXPECT_DOUBLE_EQ(rf.parameters.tendon_slack_length, 0.31);
  EXPECT_DOUBLE_EQ(rf.parameters.tendon_strain_at_max_force, 0.033);
  EXPECT_DOUBLE_EQ(rf.parameters.deactivation_time_constant, 0.04);
  EXPECT_TRUE(rf.path[1].conditional);
  EXPECT_NEAR(rf.path[1].range_max, -1.45997, 1e-9);
  EXPECT_TRUE(rf.path[2].moving);
  EXPECT_TRUE(rf.path[2].moving_location[0] && rf.path[2].moving_location[1]);
  EXPECT_FALSE(rf.path[2].moving_location[2]);  // constant z
  EXPECT_DOUBLE_EQ(rf.path[2].location.z(), 0.0014);
  EXPECT_DOUBLE_EQ(rf.slow_twitch_fraction, 0.3865);
}

TEST(OsimImport, CustomJointSemantics) {
  SKIP_WITHOUT_SHARED();
  const ModelDescription d = importOsim(kGait2354);
  const SkeletonModel sk = d.buildSkeleton();
  SkeletonWorkspace<double> ws(sk);
  Eigen::VectorXd q = sk.defaultCoordinates();
  forwardKinematics<double>(sk, ws, q);
  // calcaneus origin about 0.016 m above the ground at the default pose (models.md 1.3)
  const int calcn = sk.bodyIndex("calcn_r");
  EXPECT_NEAR(ws.p_WB[calcn].y(), 0.016, 0.002);
  EXPECT_NEAR(ws.p_WB[calcn].y(), ws.p_WB[sk.bodyIndex("calcn_l")].y(), 1e-12);
  // knee: the tibia origin translates along the splines in the femur frame, independent of the
  // rotation (OpenSim applies the translations in the parent frame)
  const int knee = sk.coordinateIndex("knee_angle_r");
  q(knee) = -1.0472;
  forwardKinematics<double>(sk, ws, q);
  const int femur = sk.bodyIndex("femur_r"), tibia = sk.bodyIndex("tibia_r");
  const Eigen::Vector3d p = ws.R_WB[femur].transpose() * (ws.p_WB[tibia] - ws.p_WB[femur]);
  EXPECT_NEAR(p.x(), 0.0041, 1e-9);  // knot value at -1.0472
  EXPECT_NEAR(p.y(), -0.4082 + (-0.399 + 0.4082) * (-1.0472 + 1.22173) / (-0.523599 + 1.22173),
              2e-3);
  // rotations are successive body-fixed: the hip rotation axis is the femur's y after flexion
  q = sk.defaultCoordinates();
  q(sk.coordinateIndex("hip_flexion_r")) = 0.5;
  forwardKinematics<double>(sk, ws, q);
  const Eigen::Matrix3d R = ws.R_WB[femur];
  EXPECT_NEAR((R - Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix()).norm(), 0,
              1e-12);
  // the contacts-from option uses the Jumper spheres
  if (fs::exists(kJumper)) {
    const auto c = contactsFromOsim(kJumper);
    ASSERT_EQ(c.size(), 10u);
    EXPECT_EQ(c[0].name, "r_heel_lat");
    EXPECT_EQ(c[0].body, "calcn_r");
    EXPECT_DOUBLE_EQ(c[0].parameters.radius, 0.01);
    EXPECT_DOUBLE_EQ(c[0].parameters.exponent, 1.5);
    const auto def = defaultFootContacts();
    for (std::size_t i = 0; i < c.size(); ++i) {
      EXPECT_EQ(c[i].body, def[i].body);
      EXPECT_NEAR((c[i].location - def[i].location).norm(), 0.0, 1e-12);
      EXPECT_NEAR(c[i].parameters.stiffness, def[i].parameters.stiffness, 1e-6);
    }
  }
}

TEST(OsimImport, PlanarModel) {
  SKIP_WITHOUT_SHARED();
  const ModelDescription d = importOsim(kGait10);
  const SkeletonModel sk = d.buildSkeleton();
  EXPECT_EQ(sk.numCoordinates(), 10);
  EXPECT_EQ(d.muscles.size(), 18u);
  EXPECT_NEAR(sk.totalMass(), 75.1646, 1e-4);
  EXPECT_DOUBLE_EQ(d.muscles[0].parameters.tendon_strain_at_max_force, 0.049);  // Millard default
}

TEST(OsimImport, ErrorsNameTheFile) {
  const std::string path = (fs::temp_directory_path() / "dynopt_bad.osim").string();
  {
    std::ofstream out(path);
    out << "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n<Model name=\"m\">\n"
           "<JointSet><objects>\n<BallJoint name=\"b\"/>\n</objects></JointSet>\n</Model>\n"
           "</OpenSimDocument>\n";
  }
  try {
    importOsim(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":5: <BallJoint> 'b': unsupported joint type"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(importOsim(path + ".missing"), InputError);
}

TEST(ModelReaders, RefuseAFileOutsideTheReadRoot) {
  // while a ScopedReadRoot lives (the fuzz harnesses), both model readers refuse a file outside
  // it before opening it, as bad input; without one they read it (dynopt itself)
  const fs::path dir = fs::temp_directory_path() / "dynopt_model_read_root";
  fs::create_directories(dir / "in");
  const std::string model = (dir / "model.yaml").string();
  { std::ofstream(model) << "name: m\n"; }
  const std::string osim = (dir / "model.osim").string();
  { std::ofstream(osim) << "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n"; }
  auto expectRefused = [](auto&& read, const std::string& path) {
    try {
      read(path);
      FAIL() << "expected an InputError for " << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path + ": "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("outside the folder reads are confined to"),
                std::string::npos)
          << e.what();
    }
  };
  const auto yaml = [](const std::string& p) { (void)loadModelFile(p); };
  const auto xml = [](const std::string& p) { (void)importOsim(p); };
  {
    const ScopedReadRoot root(dir / "in");
    expectRefused(yaml, model);
    expectRefused(yaml, (dir / "in" / ".." / "model.yaml").string());
    expectRefused(xml, osim);
  }
  // no root: the same files are read (and fail for their contents, not for where they lie)
  auto expectRead = [](auto&& read, const std::string& path) {
    try {
      read(path);
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).find("confined"), std::string::npos) << e.what();
    }
  };
  expectRead(yaml, model);
  expectRead(xml, osim);
  fs::remove_all(dir);
}

void checkShipped(const std::string& file, int coords, int muscles, int contacts) {
  const std::string path = kModels + "/" + file;
  ASSERT_TRUE(fs::exists(path)) << path;
  PathFitReport r;
  const ModelDescription d = loadModelFile(path, {}, &r);
  EXPECT_EQ(r.fitted, 0) << "the shipped surrogate cache is stale";
  const SkeletonModel sk = d.buildSkeleton();
  EXPECT_EQ(sk.numCoordinates(), coords);
  EXPECT_EQ(static_cast<int>(d.muscles.size()), muscles);
  EXPECT_EQ(static_cast<int>(d.contacts.size()), contacts);
  EXPECT_NEAR(sk.totalMass(), 75.1646, 1e-4);
  EXPECT_LE(r.max_error, 1e-3) << r.worst_muscle;
  EXPECT_NE(readText(path).find("# Credit: "), std::string::npos);
  EXPECT_NE(readText(path).find("CCBY 3.0"), std::string::npos);
  // independent re-measurement against the exact geometry (other seed, smaller sample)
  const auto paths = buildMusclePaths(d, sk);
  const auto surrogates = buildPathSurrogates(d, sk);
  double worst = 0.0;
  for (std::size_t m = 0; m < paths.size(); ++m) {
    const PathFitBox box = pathFitBox(sk, paths[m], d.path_fitting.ranges);
    const PathErrorStats st = measurePathError(sk, paths[m], surrogates[m], box, 300,
                                               d.path_fitting.switch_blend_width, 4242u);
    worst = std::max(worst, st.max_error);
  }
  EXPECT_LE(worst, 1e-3);
  const std::string s = modelSummary(d);
  EXPECT_NE(s.find("contacts: " + std::to_string(contacts)), std::string::npos) << s;
}

TEST(ShippedModels, FullbodyLoadsWithoutShared) {
  checkShipped("fullbody_23dof_54mus.yaml", 23, 54, 10);
}

TEST(ShippedModels, PlanarLoadsWithoutShared) { checkShipped("planar_10dof_18mus.yaml", 10, 18, 10); }

}  // namespace
}  // namespace dynopt::bodies
