// Tests of the model YAML format (bodies/models/model_file.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bodies/models/model_file.hpp"
#include "bodies/models/model_paths.hpp"
#include "bodies/models/model_summary.hpp"
#include "bodies/models/surrogate_path_model.hpp"
#include "engine/core/error.hpp"

namespace dynopt::bodies {
namespace {

using Eigen::Vector3d;

/// A small model using every feature of the format.
ModelDescription sampleModel() {
  ModelDescription d;
  d.name = "sample";
  d.credit = "made up for tests (CC0)";
  d.notes = {"first note", "second note with \"quotes\" and: colons"};
  d.gravity = Vector3d(0.0, -9.81, 0.1);
  BodySpec pelvis{"pelvis", 10.0, Vector3d(-0.07, 0.0, 0.0), Eigen::Vector3d(0.1, 0.09, 0.06).asDiagonal()};
  JointSpec free = JointSpec::custom(
      "ground_pelvis",
      {{"tilt", -1.5, 1.5, 0.0}, {"tx", -5.0, 5.0, 0.0}, {"ty", -1.0, 2.0, 0.95}},
      {TransformAxis::translation(Vector3d::UnitX(), 1), TransformAxis::translation(Vector3d::UnitY(), 2),
       TransformAxis::rotation(Vector3d::UnitZ(), 0)});
  d.bodies.push_back({pelvis, "ground", free});
  BodySpec thigh{"thigh_r", 9.0, Vector3d(0.0, -0.17, 0.0), Eigen::Matrix3d::Identity() * 0.1};
  thigh.inertia(0, 1) = thigh.inertia(1, 0) = 0.003;
  JointSpec hip = JointSpec::hinge("hip_r", "hip_flexion_r", Vector3d::UnitZ());
  hip.coordinates[0].min_value = -0.5;
  hip.coordinates[0].max_value = 2.0;
  hip.setParentFrame(RigidTransform::fromXYZ(Vector3d(0.1, -0.2, 0.3), Vector3d(-0.07, -0.066, 0.083)));
  d.bodies.push_back({thigh, "pelvis", hip});
  BodySpec shank{"shank_r", 3.7, Vector3d(0.0, -0.18, 0.0), Eigen::Matrix3d::Identity() * 0.05};
  JointSpec knee = JointSpec::custom(
      "knee_r", {{"knee_angle_r", -2.0, 0.17, 0.0}},
      {TransformAxis::translation(Vector3d::UnitX(), 0,
                                  AxisFunction::fromSpline(NaturalCubicSpline({-2.0, -1.0, 0.0, 0.2}, {0.004, 0.004, -0.003, -0.005}))),
       TransformAxis::translation(Vector3d::UnitY(), -1, AxisFunction::constant(-0.396)),
       TransformAxis::rotation(Vector3d::UnitZ(), 0, AxisFunction::linear(1.0, 0.01))});
  knee.setChildFrame(RigidTransform::fromTranslation(Vector3d(0.0, 0.01, 0.0)));
  d.bodies.push_back({shank, "thigh_r", knee});

  MuscleSpec a;
  a.name = "vas_r";
  a.parameters.max_isometric_force = 5000;
  a.parameters.optimal_fiber_length = 0.107;
  a.parameters.tendon_slack_length = 0.116;
  a.slow_twitch_fraction = 0.5003;
  a.parameters.passive_force_scale = 0.5;  // both muscles: written as muscle_defaults
  PathPointSpec p1{"thigh_r", Vector3d(0.029, -0.19, 0.031)};
  PathPointSpec p2{"thigh_r", Vector3d(0.034, -0.403, 0.005)};
  p2.conditional = true;
  p2.coordinate = "knee_angle_r";
  p2.range_min = -2.618;
  p2.range_max = -1.42;
  PathPointSpec p3{"shank_r", Vector3d(0.0, 0.0, 0.0018)};
  p3.moving = true;
  p3.coordinate = "knee_angle_r";
  p3.moving_location[0] = NaturalCubicSpline({-2.0944, -1.0472, 0.0, 0.174533}, {0.008, 0.029, 0.055, 0.068});
  p3.moving_location[1] = NaturalCubicSpline({-2.0944, 0.0, 0.174533}, {0.0256, 0.0253, 0.0218});
  a.path = {p1, p2, p3};
  MuscleSpec b = a;
  b.name = "ham_r";
  b.parameters.max_isometric_force = 2700;
  b.parameters.passive_strain_at_max_force = 0.45;  // one muscle: written with it
  b.path = {PathPointSpec{"pelvis", Vector3d(-0.12, -0.1, 0.07)},
            PathPointSpec{"shank_r", Vector3d(-0.03, -0.036, 0.03)}};
  d.muscles = {a, b};
  ContactSpec c1{"heel", "shank_r", Vector3d(0.0, -0.45, 0.02), {}};
  c1.parameters.radius = 0.01;
  ContactSpec c2 = c1;
  c2.name = "toe";
  c2.location = Vector3d(0.15, -0.45, 0.0);
  c2.parameters.stiffness = 2e6;
  d.contacts = {c1, c2};
  CoordinateLimitSpec lim;
  lim.coordinate = "knee_angle_r";
  lim.limit_lower = -2.0;
  lim.limit_upper = 0.0;
  lim.limit_stiffness = 5.0;
  d.coordinate_limits = {lim};
  d.markers = {MarkerSpec{"knee_marker", "thigh_r", Vector3d(0.0, -0.4, 0.05)}};
  d.metabolics.model = "umberger2003";
  d.path_fitting.ranges = {{"tilt", -0.5, 0.5}};
  d.path_fitting.test_samples = 500;
  return d;
}

std::string tempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "dynopt_model_tests";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

TEST(ModelFile, RoundTripIsExact) {
  ModelDescription d = sampleModel();
  const PathFitReport r = fitPathSurrogates(d);
  EXPECT_EQ(r.fitted, 2);
  ASSERT_EQ(d.path_surrogates.size(), 2u);
  const std::string path = tempPath("roundtrip.yaml");
  writeModelFile(d, path);
  PathFitReport lr;
  const ModelDescription e = loadModelFile(path, {}, &lr);
  EXPECT_EQ(modelDifference(d, e), "");
  EXPECT_EQ(lr.fitted, 0);  // the cached surrogates are current
  EXPECT_EQ(lr.reused, 2);
  EXPECT_EQ(modelToYaml(e), modelToYaml(d));
  // the passive-stiffness keys: shared value in muscle_defaults, a muscle's own value with it
  EXPECT_EQ(e.muscles[0].parameters.passive_force_scale, 0.5);
  EXPECT_EQ(e.muscles[1].parameters.passive_strain_at_max_force, 0.45);
  EXPECT_EQ(e.muscles[0].parameters.passive_strain_at_max_force, 0.6);
  const std::string yaml = modelToYaml(d);
  EXPECT_LT(yaml.find("passive_force_scale: 0.5"), yaml.find("muscles:")) << yaml;
  // the header carries the credit line
  EXPECT_NE(modelToYaml(d).find("# Credit: made up for tests (CC0)"), std::string::npos);
  // a changed geometry invalidates the cache of that muscle only
  ModelDescription f = e;
  f.muscles[1].path[0].location.x() += 0.01;
  const PathFitReport fr = fitPathSurrogates(f);
  EXPECT_EQ(fr.fitted, 1);
  EXPECT_EQ(fr.reused, 1);
}

TEST(ModelFile, WithoutMusclesAndDefaults) {
  ModelDescription d = sampleModel();
  d.muscles.clear();
  d.contacts.clear();
  d.coordinate_limits.clear();
  d.markers.clear();
  const ModelDescription e = parseModelYaml(modelToYaml(d), "x.yaml");
  EXPECT_EQ(modelDifference(d, e), "");
}

/// Minimal valid model text; `extra` is spliced into the first body.
std::string modelText(const std::string& body_extra, const std::string& tail = "") {
  return "name: test\n"
         "bodies:\n"
         "  - name: pelvis\n"
         "    mass: 10\n" +
         body_extra +
         "    joint:\n"
         "      name: free\n"
         "      parent: ground\n"
         "      coordinates:\n"
         "        - {name: ty, range: [-1, 2], default: 0.9}\n"
         "      axes:\n"
         "        - {motion: translation, axis: [0, 1, 0], coordinate: ty}\n" +
         tail;
}

std::string errorOf(const std::string& text) {
  try {
    parseModelYaml(text, "model.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ModelFile, ParsesMinimalText) {
  const ModelDescription d = parseModelYaml(modelText(""), "model.yaml");
  EXPECT_EQ(d.bodies.size(), 1u);
  EXPECT_DOUBLE_EQ(d.bodies[0].joint.coordinates[0].default_value, 0.9);
}

TEST(ModelFile, UnknownKeyIsReportedWithLineAndSuggestion) {
  const std::string e = errorOf(modelText("    mas: 3\n"));
  EXPECT_NE(e.find("model.yaml:5:5: bodies[0].mas: unknown key 'mas'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'mass'"), std::string::npos) << e;
  const std::string top = errorOf("nmae: x\n");
  EXPECT_NE(top.find("model.yaml:1:1"), std::string::npos) << top;
  EXPECT_NE(top.find("did you mean 'name'"), std::string::npos) << top;
}

TEST(ModelFile, WrongTypeIsReported) {
  const std::string e = errorOf(modelText("    com: heavy\n"));
  EXPECT_NE(e.find("model.yaml:5:10: bodies[0].com: expected a list"), std::string::npos) << e;
  const std::string m = errorOf(
      "name: t\nbodies:\n  - name: pelvis\n    mass: lots\n    joint: {name: j, parent: ground}\n");
  EXPECT_NE(m.find("model.yaml:4:11: bodies[0].mass: expected a number"), std::string::npos) << m;
  const std::string neg = errorOf(
      "name: t\nbodies:\n  - name: pelvis\n    mass: -1\n    joint: {name: j, parent: ground}\n");
  EXPECT_NE(neg.find("model.yaml:4:11: bodies[0].mass"), std::string::npos) << neg;
}

TEST(ModelFile, MissingBodyReferenceIsReported) {
  const std::string tail =
      "muscles:\n"
      "  - name: m\n"
      "    path:\n"
      "      - {body: pelvis, location: [0, 0, 0]}\n"
      "      - {body: pelvsi, location: [0, 0.1, 0]}\n";
  const std::string e = errorOf(modelText("", tail));
  EXPECT_NE(e.find("model.yaml:16:10: muscles[0].path[1].body: unknown body 'pelvsi'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("did you mean 'pelvis'"), std::string::npos) << e;
  const std::string parent = errorOf(
      "name: t\nbodies:\n  - name: a\n    joint: {name: j, parent: grond}\n");
  EXPECT_NE(parent.find("model.yaml:4:22: bodies[0].joint.parent: unknown parent body 'grond'"),
            std::string::npos)
      << parent;
  const std::string contact = errorOf(modelText("", "contacts:\n  - {name: c, body: foot}\n"));
  EXPECT_NE(contact.find("model.yaml:13:15: contacts[0].body: unknown body 'foot'"),
            std::string::npos)
      << contact;
  const std::string axis = errorOf(
      "name: t\nbodies:\n  - name: a\n    joint:\n      name: j\n      parent: ground\n"
      "      coordinates: [{name: q}]\n      axes: [{motion: rotation, axis: [0, 0, 1], "
      "coordinate: qq}]\n");
  EXPECT_NE(axis.find("model.yaml:8:50: bodies[0].joint.axes[0].coordinate: 'qq' is not a "
                      "coordinate"),
            std::string::npos)
      << axis;
}

TEST(ModelFile, FunctionKeysMustMatchTheType) {
  const std::string e = errorOf(
      "name: t\nbodies:\n  - name: a\n    joint:\n      name: j\n      parent: ground\n"
      "      coordinates: [{name: q}]\n      axes:\n        - motion: rotation\n"
      "          axis: [0, 0, 1]\n          coordinate: q\n"
      "          function: {type: identity, value: 2}\n");
  EXPECT_NE(e.find("model.yaml:12:38: bodies[0].joint.axes[0].function.value: 'value' does "
                   "not apply"),
            std::string::npos)
      << e;
}

TEST(ModelFile, SummaryCountsSides) {
  ModelDescription d = sampleModel();
  const std::string s = modelSummary(d);
  EXPECT_NE(s.find("muscles: 2 (right 2, left 0, other 0)"), std::string::npos) << s;
  EXPECT_NE(s.find("path surrogates: not fitted"), std::string::npos) << s;
  fitPathSurrogates(d);
  EXPECT_NE(modelSummary(d).find("max length error"), std::string::npos);
}

TEST(ModelFile, SurrogatePathModelsForThePlant) {
  ModelDescription d = sampleModel();
  const SkeletonModel sk = d.buildSkeleton();
  EXPECT_THROW(makeSurrogatePathModels(d, sk), InputError);
  fitPathSurrogates(d);
  const auto paths = makeSurrogatePathModels(d, sk);
  ASSERT_EQ(paths.size(), 2u);
  const auto& sp = paths[1]->spannedCoordinates();
  ASSERT_EQ(sp.size(), 2u);  // hip flexion and knee
  const double q[2] = {0.3, -0.7};
  double L, g[2];
  paths[1]->lengthAndGradient(q, L, g);
  for (int i = 0; i < 2; ++i) {
    double qp[2] = {q[0], q[1]}, qm[2] = {q[0], q[1]}, Lp, Lm, gg[2];
    qp[i] += 1e-6;
    qm[i] -= 1e-6;
    paths[1]->lengthAndGradient(qp, Lp, gg);
    paths[1]->lengthAndGradient(qm, Lm, gg);
    EXPECT_NEAR(g[i], (Lp - Lm) / 2e-6, 1e-6);
  }
  Dual qa[2] = {Dual(q[0]), Dual(q[1])};
  qa[0].derivatives()(0) = 1.0;
  qa[1].derivatives()(1) = 1.0;
  Dual La, ga[2];
  paths[1]->lengthAndGradient(qa, La, ga);
  EXPECT_NEAR(La.value(), L, 1e-15);
  EXPECT_NEAR(La.derivatives()(0), g[0], 1e-12);
  EXPECT_NEAR(La.derivatives()(1), g[1], 1e-12);
}

}  // namespace
}  // namespace dynopt::bodies
