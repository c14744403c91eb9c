#pragma once
/// \file skeleton_model.hpp
/// Constant, plain-double description of a tree of rigid bodies connected by joints.
///
/// Build it with SkeletonBuilder, then evaluate the templated algorithms of
/// skeleton_algorithms.hpp on a per-evaluation SkeletonWorkspace<T>. The model is immutable
/// after build() and safe to share between threads.
///
/// Conventions: world frame W (ground), body frames B, SI units (kg, m, s, rad). Every body has
/// exactly one parent (-1 = ground) with a lower index, and one joint (JointSpec). The
/// generalised coordinates q (size nq) are the joints' coordinates concatenated in body order;
/// velocities are qd = dq/dt (nv = nq, Euclidean coordinates, no quaternions).
#include <string>
#include <string_view>
#include <vector>

#include "bodies/skeleton/joint.hpp"

namespace dynopt::bodies {

/// Inertial properties of one body.
struct BodySpec {
  std::string name;
  double mass = 0.0;                                      ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          ///< mass centre in the body frame, m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      ///< about the COM, body axes, kg m^2
};

class SkeletonModel {
 public:
  /// One primitive transform axis after flattening (coordinate index is global).
  struct Primitive {
    bool rotation = true;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, in the preceding intermediate frame
    int principal = -1;         ///< 0/1/2 if axis = +-unit x/y/z, else -1 (fast path)
    double principal_sign = 1;  ///< sign of that unit axis
    AxisFunction function;
    int coordinate = -1;        ///< global coordinate index, -1 for a constant primitive
    bool curved = false;        ///< d2theta/dq2 may be non-zero (spline)
  };
  /// One body with its joint, after validation.
  struct Body {
    BodySpec spec;
    JointSpec joint;
    int parent = -1;            ///< parent body, -1 = ground
    RigidTransform X_PF;        ///< joint frame F in the parent frame
    RigidTransform X_MB;        ///< child body frame in the joint frame M (inverse of X_BM)
    bool X_PF_rotation_identity = true;  ///< X_PF.rotation == I exactly (fast path)
    bool X_MB_rotation_identity = true;  ///< X_MB.rotation == I exactly (fast path)
    int first_primitive = 0, num_primitives = 0;
    int first_coordinate = 0, num_coordinates = 0;
    int last_dof = -1;          ///< last coordinate moving this body (own or ancestor's), -1: none
    double subtree_mass = 0.0;  ///< kg, this body and all descendants
  };

  SkeletonModel() = default;

  int numBodies() const { return static_cast<int>(bodies_.size()); }
  /// nq = nv.
  int numCoordinates() const { return static_cast<int>(coordinates_.size()); }
  int numPrimitives() const { return static_cast<int>(primitives_.size()); }

  const Body& body(int b) const { return bodies_[b]; }
  const Primitive& primitive(int k) const { return primitives_[k]; }
  const Coordinate& coordinate(int j) const { return coordinates_[j]; }
  /// Body whose joint owns coordinate j.
  int coordinateBody(int j) const { return coordinate_body_[j]; }
  /// Nearest coordinate "above" j in the tree (previous coordinate of the same joint, else the
  /// last coordinate of the nearest ancestor joint that has one); -1 at the root. Always < j.
  /// This is the lambda array of Featherstone's branch-sparse factorisation.
  int coordinateParent(int j) const { return coordinate_parent_[j]; }

  /// Index of a body by name. \throws InputError listing the known bodies.
  int bodyIndex(std::string_view name) const;
  /// Index of a coordinate by name. \throws InputError listing the known coordinates.
  int coordinateIndex(std::string_view name) const;
  std::vector<std::string> coordinateNames() const;

  /// Gravity acceleration in world, m/s^2 (default (0, -9.80665, 0)).
  const Eigen::Vector3d& gravity() const { return gravity_; }
  /// Sum of all body masses, kg.
  double totalMass() const { return total_mass_; }
  /// Coordinate defaults, size nq.
  Eigen::VectorXd defaultCoordinates() const;

 private:
  friend class SkeletonBuilder;
  std::vector<Body> bodies_;
  std::vector<Primitive> primitives_;
  std::vector<Coordinate> coordinates_;
  std::vector<int> coordinate_body_, coordinate_parent_;
  Eigen::Vector3d gravity_{0.0, -9.80665, 0.0};
  double total_mass_ = 0.0;
};

/// Assembles and validates a SkeletonModel.
class SkeletonBuilder {
 public:
  /// Adds a body attached to `parent` (-1 = ground, else an already added body) by `joint`.
  /// \return the new body index
  int addBody(BodySpec body, int parent, JointSpec joint);
  /// Same with the parent given by name ("ground" for the world).
  int addBody(BodySpec body, std::string_view parent, JointSpec joint);
  /// Gravity acceleration in world, m/s^2.
  void setGravity(const Eigen::Vector3d& g) { gravity_ = g; }

  /// Validates (unique names, <= 6 axes per joint, non-zero axes (normalised), valid coordinate
  /// indices, every coordinate drives an axis, mass >= 0, symmetric positive semi-definite
  /// inertia, orthonormal frame rotations) and flattens. \throws InputError
  SkeletonModel build() const;

 private:
  struct Entry {
    BodySpec body;
    int parent;
    JointSpec joint;
  };
  std::vector<Entry> entries_;
  Eigen::Vector3d gravity_{0.0, -9.80665, 0.0};
};

}  // namespace dynopt::bodies
