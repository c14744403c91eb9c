#include "tests/support/example_models.hpp"

#include <cmath>

namespace dynopt::bodies {

namespace {

using Eigen::Vector3d;

NaturalCubicSpline kneeSplineX() {
  return NaturalCubicSpline(
      {-2.0944, -1.74533, -1.39626, -1.0472, -0.698132, -0.349066, -0.174533, 0.197344, 0.337395,
       0.490178, 1.52146, 2.0944},
      {-0.0032, 0.00179, 0.00411, 0.0041, 0.00212, -0.001, -0.0031, -0.005227, -0.005435,
       -0.005574, -0.005435, -0.00525});
}

NaturalCubicSpline kneeSplineY() {
  return NaturalCubicSpline({-2.0944, -1.22173, -0.523599, -0.349066, -0.174533, 0.159149, 2.0944},
                            {-0.4226, -0.4082, -0.399, -0.3976, -0.3966, -0.395264, -0.396});
}

BodySpec body(std::string name, double mass, const Vector3d& com, const Vector3d& diag, int index,
              const GaitModelOptions& opt) {
  BodySpec b;
  b.name = std::move(name);
  b.mass = mass;
  b.com = com;
  const Eigen::Matrix3d D = diag.asDiagonal();
  if (opt.non_diagonal_inertia) {
    const double k = index + 1.0;
    const Eigen::Matrix3d R =
        RigidTransform::fromXYZ(Vector3d(0.31 * std::sin(k), 0.27 * std::cos(1.7 * k), 0.4 * std::sin(2.3 * k)))
            .rotation;
    b.inertia = R * D * R.transpose();
  } else {
    b.inertia = D;
  }
  return b;
}

}  // namespace

SkeletonModel makeGaitModel(const GaitModelOptions& opt) {
  SkeletonBuilder sb;
  int idx = 0;
  const auto at = [](double x, double y, double z) { return RigidTransform::fromTranslation(Vector3d(x, y, z)); };

  JointSpec ground_pelvis = JointSpec::free(
      "ground_pelvis",
      {"pelvis_tx", "pelvis_ty", "pelvis_tz", "pelvis_tilt", "pelvis_list", "pelvis_rotation"},
      {Vector3d::UnitZ(), Vector3d::UnitX(), Vector3d::UnitY()});
  ground_pelvis.coordinates[1].default_value = 0.95;
  ground_pelvis.coordinates[1].min_value = -1.0;
  ground_pelvis.coordinates[1].max_value = 2.0;
  const int pelvis = sb.addBody(body("pelvis", 11.777, Vector3d(-0.0707, 0, 0), Vector3d(0.1028, 0.0871, 0.0579), idx++, opt),
                                -1, ground_pelvis);

  const NaturalCubicSpline sx = kneeSplineX(), sy = kneeSplineY();
  for (int side = 0; side < 2; ++side) {
    const bool right = side == 0;
    const double z = right ? 1.0 : -1.0;  // mirror across the sagittal plane
    const std::string s = right ? "_r" : "_l";

    JointSpec hip = JointSpec::ball("hip" + s, {"hip_flexion" + s, "hip_adduction" + s, "hip_rotation" + s},
                                    {Vector3d::UnitZ(), z * Vector3d::UnitX(), z * Vector3d::UnitY()});
    hip.setParentFrame(at(-0.0707, -0.0661, z * 0.0835));
    if (opt.offset_frames && !right)
      hip.setChildFrame(RigidTransform::fromXYZ(Vector3d(0.05, -0.03, 0.08), Vector3d(0.002, 0.004, -0.003)));
    const int femur = sb.addBody(body("femur" + s, 9.3014, Vector3d(0, -0.17, 0), Vector3d(0.1339, 0.0351, 0.1412), idx++, opt),
                                 pelvis, hip);

    JointSpec knee;
    if (opt.spline_knees) {
      knee = JointSpec::custom("knee" + s, {Coordinate{"knee_angle" + s, -2.0944, 0.174533, 0.0}},
                               {TransformAxis::translation(Vector3d::UnitX(), 0, AxisFunction::fromSpline(sx)),
                                TransformAxis::translation(Vector3d::UnitY(), 0, AxisFunction::fromSpline(sy)),
                                TransformAxis::rotation(Vector3d::UnitZ(), 0)});
    } else {
      knee = JointSpec::hinge("knee" + s, "knee_angle" + s, Vector3d::UnitZ());
      knee.coordinates[0].min_value = -2.0944;
      knee.coordinates[0].max_value = 0.174533;
      knee.setParentFrame(at(sx(0.0), sy(0.0), 0.0));
    }
    if (opt.offset_frames && right)
      knee.setChildFrame(RigidTransform::fromXYZ(Vector3d(-0.04, 0.02, 0.03)));
    const int tibia = sb.addBody(body("tibia" + s, 3.7075, Vector3d(0, -0.1867, 0), Vector3d(0.0504, 0.0051, 0.0511), idx++, opt),
                                 femur, knee);

    JointSpec ankle = JointSpec::hinge("ankle" + s, "ankle_angle" + s,
                                       Vector3d(-0.10501355 * z, -0.17402245 * z, 0.97912632));
    ankle.setParentFrame(at(0, -0.43, 0));
    const int talus = sb.addBody(body("talus" + s, 0.1, Vector3d(0, 0, 0), Vector3d(0.001, 0.001, 0.001), idx++, opt),
                                 tibia, ankle);

    JointSpec subtalar = JointSpec::hinge("subtalar" + s, "subtalar_angle" + s,
                                          Vector3d(0.78717961 * z, 0.60474746 * z, -0.12094949));
    subtalar.setParentFrame(at(-0.04877, -0.04195, z * 0.00792));
    if (opt.offset_frames && right)
      subtalar.setParentFrame(RigidTransform::fromXYZ(Vector3d(0.1, 0.2, -0.15), Vector3d(-0.04877, -0.04195, 0.00792)));
    const int calcn = sb.addBody(body("calcn" + s, 1.25, Vector3d(0.1, 0.03, 0), Vector3d(0.0014, 0.0039, 0.0041), idx++, opt),
                                 talus, subtalar);

    JointSpec mtp = JointSpec::hinge("mtp" + s, "mtp_angle" + s, Vector3d(-0.5809544 * z, 0, 0.81393611));
    mtp.setParentFrame(at(0.1788, -0.002, z * 0.00108));
    sb.addBody(body("toes" + s, 0.2166, Vector3d(0.0346, 0.006, -z * 0.0175), Vector3d(0.0001, 0.0002, 0.0001), idx++, opt),
               calcn, mtp);
  }

  JointSpec back = JointSpec::ball("back", {"lumbar_extension", "lumbar_bending", "lumbar_rotation"},
                                   {Vector3d::UnitZ(), Vector3d::UnitX(), Vector3d::UnitY()});
  back.setParentFrame(at(-0.1007, 0.0815, 0));
  if (opt.offset_frames) back.setChildFrame(at(0.0, -0.05, 0.01));
  sb.addBody(body("torso", 34.2366, Vector3d(-0.03, 0.32, 0), Vector3d(1.4745, 0.7555, 1.4314), idx++, opt), pelvis,
             back);
  return sb.build();
}

}  // namespace dynopt::bodies
