#include "bodies/skeleton/joint.hpp"

#include <numbers>

namespace dynopt::bodies {

namespace {

Coordinate rotational(std::string name) {
  return {std::move(name), -std::numbers::pi, std::numbers::pi, 0.0};
}
Coordinate translational(std::string name) { return {std::move(name), -10.0, 10.0, 0.0}; }

}  // namespace

RigidTransform RigidTransform::fromXYZ(const Eigen::Vector3d& a, const Eigen::Vector3d& p) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  return make(R, p);
}

JointSpec JointSpec::free(std::string name, const std::array<std::string, 6>& names,
                          const std::array<Eigen::Vector3d, 3>& rotation_axes) {
  JointSpec j;
  j.name = std::move(name);
  j.type = JointType::Free;
  for (int k = 0; k < 3; ++k) {
    j.coordinates.push_back(translational(names[k]));
    j.axes.push_back(TransformAxis::translation(Eigen::Vector3d::Unit(k), k));
  }
  for (int k = 0; k < 3; ++k) {
    j.coordinates.push_back(rotational(names[3 + k]));
    j.axes.push_back(TransformAxis::rotation(rotation_axes[k].normalized(), 3 + k));
  }
  return j;
}

JointSpec JointSpec::ball(std::string name, const std::array<std::string, 3>& names,
                          const std::array<Eigen::Vector3d, 3>& axes) {
  JointSpec j;
  j.name = std::move(name);
  j.type = JointType::Ball;
  for (int k = 0; k < 3; ++k) {
    j.coordinates.push_back(rotational(names[k]));
    j.axes.push_back(TransformAxis::rotation(axes[k].normalized(), k));
  }
  return j;
}

JointSpec JointSpec::universal(std::string name, const std::array<std::string, 2>& names,
                               const Eigen::Vector3d& axis1, const Eigen::Vector3d& axis2) {
  JointSpec j;
  j.name = std::move(name);
  j.type = JointType::Universal;
  j.coordinates = {rotational(names[0]), rotational(names[1])};
  j.axes = {TransformAxis::rotation(axis1.normalized(), 0),
            TransformAxis::rotation(axis2.normalized(), 1)};
  return j;
}

JointSpec JointSpec::hinge(std::string name, std::string coordinate_name,
                           const Eigen::Vector3d& axis) {
  JointSpec j;
  j.name = std::move(name);
  j.type = JointType::Hinge;
  j.coordinates = {rotational(std::move(coordinate_name))};
  j.axes = {TransformAxis::rotation(axis.normalized(), 0)};
  return j;
}

JointSpec JointSpec::slider(std::string name, std::string coordinate_name,
                            const Eigen::Vector3d& axis) {
  JointSpec j;
  j.name = std::move(name);
  j.type = JointType::Slider;
  j.coordinates = {translational(std::move(coordinate_name))};
  j.axes = {TransformAxis::translation(axis.normalized(), 0)};
  return j;
}

JointSpec JointSpec::weld(std::string name) {
  JointSpec j;
  j.name = std::move(name);
  j.type = JointType::Weld;
  return j;
}

JointSpec JointSpec::custom(std::string name, std::vector<Coordinate> coordinates,
                            std::vector<TransformAxis> axes) {
  JointSpec j;
  j.name = std::move(name);
  j.type = JointType::Custom;
  j.coordinates = std::move(coordinates);
  j.axes = std::move(axes);
  return j;
}

}  // namespace dynopt::bodies
