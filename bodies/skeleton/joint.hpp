#pragma once
/// \file joint.hpp
/// Plain-double joint descriptions for the skeleton: rigid transforms, coordinates and the
/// OpenSim-CustomJoint-like sequence of primitive transform axes.
///
/// A joint connects frame F, fixed in the parent body P (given by X_PF), to frame M, fixed in the
/// child body B (given by X_BM). The joint transform is a product of up to six primitives,
/// \f$ X_{FM}(q) = T_1(\theta_1)\, T_2(\theta_2) \cdots T_n(\theta_n) \f$, where each primitive
/// is a rotation about, or a translation along, a unit axis expressed in the intermediate frame
/// left by the previous primitives (a body-fixed sequence; translations placed before any
/// rotation therefore act along the axes of F). Each primitive displacement \f$\theta_k\f$ (rad
/// or m) is a function of one joint coordinate: identity, linear \f$a q + b\f$, constant, or a
/// natural cubic spline (e.g. the Gait2354 knee translating the tibia along splines of knee
/// angle). OpenSim's CustomJoint (three rotations, then three translations in F) corresponds to
/// the sequence translations first, then rotations.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "bodies/skeleton/natural_cubic_spline.hpp"
#include "engine/core/scalar.hpp"

namespace dynopt::bodies {

/// Rigid transform X_AB: maps coordinates in frame B to frame A, \f$ p_A = R_{AB} p_B + p_{AB} \f$.
struct RigidTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< R_AB (orthonormal, det +1)
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   ///< p_AB: origin of B in A, m

  static RigidTransform identity() { return {}; }
  static RigidTransform fromTranslation(const Eigen::Vector3d& p) {
    RigidTransform X;
    X.translation = p;
    return X;
  }
  static RigidTransform fromRotation(const Eigen::Matrix3d& R) {
    RigidTransform X;
    X.rotation = R;
    return X;
  }
  static RigidTransform make(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
    RigidTransform X;
    X.rotation = R;
    X.translation = p;
    return X;
  }
  /// Body-fixed X-Y-Z rotation sequence (rad), R = Rx(a) Ry(b) Rz(c), with translation p (m).
  static RigidTransform fromXYZ(const Eigen::Vector3d& angles,
                                const Eigen::Vector3d& p = Eigen::Vector3d::Zero());
  RigidTransform inverse() const {
    return make(rotation.transpose(), -(rotation.transpose() * translation));
  }
  /// Composition X_AC = X_AB * X_BC.
  RigidTransform operator*(const RigidTransform& X_BC) const {
    return make(rotation * X_BC.rotation, rotation * X_BC.translation + translation);
  }
  Eigen::Vector3d operator*(const Eigen::Vector3d& p_B) const { return rotation * p_B + translation; }
};

/// Function mapping one coordinate q to a primitive displacement theta (rad or m).
struct AxisFunction {
  enum class Kind { Identity, Linear, Constant, Spline };
  Kind kind = Kind::Identity;
  double slope = 1.0;   ///< a of Linear (theta = a q + b)
  double offset = 0.0;  ///< b of Linear; the value of Constant
  NaturalCubicSpline spline;  ///< used by Spline only

  static AxisFunction identity() { return {}; }
  static AxisFunction linear(double a, double b) { return {Kind::Linear, a, b, {}}; }
  static AxisFunction constant(double c) { return {Kind::Constant, 0.0, c, {}}; }
  static AxisFunction fromSpline(NaturalCubicSpline s) {
    return {Kind::Spline, 0.0, 0.0, std::move(s)};
  }

  /// theta(q), dtheta/dq and d2theta/dq2.
  template <class T>
  void evaluate(const T& q, T& f, T& df, T& ddf) const {
    if (kind == Kind::Identity) {
      f = q;
      df = T(1.0);
      ddf = T(0.0);
    } else if (kind == Kind::Linear) {
      f = slope * q + offset;
      df = T(slope);
      ddf = T(0.0);
    } else if (kind == Kind::Constant) {
      f = T(offset);
      df = T(0.0);
      ddf = T(0.0);
    } else {
      spline.evaluate(q, f, df, ddf);
    }
  }
};

/// One primitive of a joint: rotation about or translation along a unit axis.
struct TransformAxis {
  enum class Motion { Rotation, Translation };
  Motion motion = Motion::Rotation;
  /// Unit axis in the intermediate frame preceding this primitive (F for the first one).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  AxisFunction function;
  /// Index into JointSpec::coordinates of the driving coordinate; -1 for a Constant function.
  int coordinate = -1;

  static TransformAxis rotation(const Eigen::Vector3d& axis, int coordinate,
                                AxisFunction f = AxisFunction::identity()) {
    return {Motion::Rotation, axis, std::move(f), coordinate};
  }
  static TransformAxis translation(const Eigen::Vector3d& axis, int coordinate,
                                   AxisFunction f = AxisFunction::identity()) {
    return {Motion::Translation, axis, std::move(f), coordinate};
  }
};

/// A generalised coordinate owned by a joint.
struct Coordinate {
  std::string name;
  double min_value = -std::numeric_limits<double>::infinity();  ///< rad or m
  double max_value = std::numeric_limits<double>::infinity();   ///< rad or m
  double default_value = 0.0;                                   ///< rad or m
};

/// What convenience constructor built the joint (informational; the axes define the motion).
enum class JointType { Custom, Free, Ball, Universal, Hinge, Slider, Weld };

/// Description of one joint. Use the static factories, then set the frames, or fill the fields
/// directly for a custom joint.
struct JointSpec {
  std::string name;
  JointType type = JointType::Weld;
  RigidTransform parent_frame;  ///< X_PF: joint frame F in the parent body frame (ground = world)
  RigidTransform child_frame;   ///< X_BM: joint frame M in the child body frame
  std::vector<TransformAxis> axes;       ///< at most 6 primitives, applied in order
  std::vector<Coordinate> coordinates;   ///< coordinates driving the axes, in q order

  JointSpec& setParentFrame(const RigidTransform& X_PF) {
    parent_frame = X_PF;
    return *this;
  }
  JointSpec& setChildFrame(const RigidTransform& X_BM) {
    child_frame = X_BM;
    return *this;
  }

  /// 6 dof: translations along F's x, y, z (m), then three body-fixed rotations (rad) about
  /// `rotation_axes` (default x, y, z). Coordinates in that order. Euclidean, no quaternion:
  /// singular when the middle rotation makes the first and last axes parallel.
  static JointSpec free(std::string name, const std::array<std::string, 6>& coordinate_names,
                        const std::array<Eigen::Vector3d, 3>& rotation_axes = {
                            Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                            Eigen::Vector3d::UnitZ()});
  /// 3 rotational dof: body-fixed sequence about `axes` (default X-Y-Z), like a CustomJoint.
  static JointSpec ball(std::string name, const std::array<std::string, 3>& coordinate_names,
                        const std::array<Eigen::Vector3d, 3>& axes = {
                            Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                            Eigen::Vector3d::UnitZ()});
  /// 2 rotational dof: about axis1, then about axis2 (body-fixed).
  static JointSpec universal(std::string name, const std::array<std::string, 2>& coordinate_names,
                             const Eigen::Vector3d& axis1 = Eigen::Vector3d::UnitX(),
                             const Eigen::Vector3d& axis2 = Eigen::Vector3d::UnitY());
  /// 1 rotational dof about `axis` (normalised) in F.
  static JointSpec hinge(std::string name, std::string coordinate_name,
                         const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ());
  /// 1 translational dof along `axis` (normalised) in F.
  static JointSpec slider(std::string name, std::string coordinate_name,
                          const Eigen::Vector3d& axis = Eigen::Vector3d::UnitX());
  /// 0 dof: M coincides with F.
  static JointSpec weld(std::string name);
  /// General sequence of primitives (validated when the model is built).
  static JointSpec custom(std::string name, std::vector<Coordinate> coordinates,
                          std::vector<TransformAxis> axes);
};

}  // namespace dynopt::bodies
