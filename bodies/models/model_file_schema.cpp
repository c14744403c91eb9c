/// \file model_file_schema.cpp
/// Conversions between the model-file schema structs and ModelDescription (see
/// model_file_schema.hpp).
#include "bodies/models/model_file_schema.hpp"

namespace dynopt::bodies::model_yaml {


Eigen::Vector3d toVec3(const Vec& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
Vec fromVec3(const Eigen::Vector3d& v) { return {v(0), v(1), v(2)}; }

RigidTransform toFrame(const FrameCfg& f) {
  RigidTransform X;
  X.translation = toVec3(f.translation);
  if (f.rotation)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) X.rotation(i, j) = (*f.rotation)[i][j];
  if (f.orientation_xyz) X.rotation = RigidTransform::fromXYZ(toVec3(*f.orientation_xyz)).rotation;
  return X;
}

FrameCfg fromFrame(const RigidTransform& X) {
  FrameCfg f;
  f.translation = fromVec3(X.translation);
  if (X.rotation != Eigen::Matrix3d::Identity()) {
    f.rotation = std::vector<Vec>(3, Vec(3));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) (*f.rotation)[i][j] = X.rotation(i, j);
  }
  return f;
}

NaturalCubicSpline toSpline(const Vec& x, const Vec& y) { return NaturalCubicSpline(x, y); }

FunctionCfg fromFunction(const AxisFunction& a) {
  FunctionCfg f;
  f.type = a.kind;
  switch (a.kind) {
    case AxisFunction::Kind::Identity:
      break;
    case AxisFunction::Kind::Linear:
      f.slope = a.slope;
      f.offset = a.offset;
      break;
    case AxisFunction::Kind::Constant:
      f.value = a.offset;
      break;
    case AxisFunction::Kind::Spline:
      f.x = a.spline.knotsX();
      f.y = a.spline.knotsY();
      break;
  }
  return f;
}

AxisFunction toFunction(const FunctionCfg& f) {
  switch (f.type) {
    case AxisFunction::Kind::Identity:
      return AxisFunction::identity();
    case AxisFunction::Kind::Linear:
      return AxisFunction::linear(*f.slope, *f.offset);
    case AxisFunction::Kind::Constant:
      return AxisFunction::constant(*f.value);
    case AxisFunction::Kind::Spline:
      return AxisFunction::fromSpline(toSpline(*f.x, *f.y));
  }
  return {};
}

}  // namespace dynopt::bodies::model_yaml
