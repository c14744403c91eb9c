#pragma once
/// \file skeleton_workspace.hpp
/// Per-evaluation scratch of the skeleton algorithms and the external body-force container.
///
/// A workspace is created once per model, scalar type and thread (or collocation node); the
/// algorithms then run without heap allocation. All spatial quantities are expressed in the
/// world frame W and taken about the world origin O (Plücker coordinates, angular part first):
/// a motion vector is \f$(\omega, v_O)\f$ with \f$v_O\f$ the velocity of the body-fixed point
/// currently at O; a force vector is \f$(n_O, f)\f$ with \f$n_O\f$ the moment about O.
#include <vector>

#include "bodies/skeleton/skeleton_model.hpp"
#include "engine/core/scalar.hpp"

namespace dynopt::bodies {

template <class T>
using Vector6 = Eigen::Matrix<T, 6, 1>;

/// Scratch and results of the skeleton algorithms for scalar T. Fields are public for the
/// algorithms and for reading results (poses after forwardKinematics); treat them as read-only.
template <class T>
struct SkeletonWorkspace {
  explicit SkeletonWorkspace(const SkeletonModel& model);

  int num_bodies = 0;
  int num_coordinates = 0;
  /// 0: nothing computed, 1: positions (forwardKinematics(q)), 2: positions and velocities.
  int level = 0;
  /// True when `LD` holds the L^T D L factor of the current mass matrix (after forwardDynamics).
  bool factored = false;

  // per body
  std::vector<Matrix3<T>> R_WB;   ///< body orientation in world
  std::vector<Vector3<T>> p_WB;   ///< body frame origin in world, m
  std::vector<Vector3<T>> h_W;    ///< first mass moment m c_W, kg m
  std::vector<Matrix3<T>> I_O;    ///< rotational inertia about O, world axes, kg m^2
  std::vector<Vector6<T>> V;      ///< spatial velocity (omega, v_O), rad/s and m/s
  std::vector<Vector6<T>> c;      ///< joint velocity-product acceleration (qdd = 0 part)
  std::vector<Vector6<T>> A;      ///< spatial acceleration (includes -g at the root)
  std::vector<Vector6<T>> f;      ///< spatial force transmitted by the body's joint, N m and N
  std::vector<Vector3<T>> hc_W;   ///< composite first mass moment, kg m
  std::vector<Matrix3<T>> Ic_O;   ///< composite rotational inertia about O, kg m^2
  // per primitive axis
  std::vector<Vector6<T>> S;      ///< unit twist of the primitive axis in world
  std::vector<T> theta, dtheta, ddtheta;  ///< theta(q), dtheta/dq, d2theta/dq2
  // per coordinate
  std::vector<Vector6<T>> J;      ///< joint Jacobian column (world twist per unit qd_j)
  VectorX<T> h;                   ///< bias forces scratch, size nv
  MatrixX<T> M;                   ///< mass matrix scratch, nv x nv
  MatrixX<T> LD;                  ///< branch-sparse L^T D L factor (lower triangle + diagonal)
};

/// One workspace for scalar T (same as constructing SkeletonWorkspace<T>(model)).
template <class T>
SkeletonWorkspace<T> createWorkspace(const SkeletonModel& model) {
  return SkeletonWorkspace<T>(model);
}

/// External forces on bodies, accumulated as world-frame spatial forces about the world origin.
template <class T>
class BodyForces {
 public:
  explicit BodyForces(const SkeletonModel& model) : f_(model.numBodies(), Vector6<T>::Zero()) {}

  void setZero() {
    for (auto& x : f_) x.setZero();
  }
  /// Adds force F_W (N, world) applied at the world point p_W (m) to body b.
  void addForceAtPoint(int b, const Vector3<T>& p_W, const Vector3<T>& F_W) {
    f_[b].template head<3>() += p_W.cross(F_W);
    f_[b].template tail<3>() += F_W;
  }
  /// Adds a pure torque n_W (N m, world) to body b.
  void addTorque(int b, const Vector3<T>& n_W) { f_[b].template head<3>() += n_W; }
  /// Adds a spatial force (moment about the world origin, force), world frame.
  void addSpatialForce(int b, const Vector6<T>& f_O) { f_[b] += f_O; }

  int numBodies() const { return static_cast<int>(f_.size()); }
  const Vector6<T>& operator[](int b) const { return f_[b]; }

 private:
  std::vector<Vector6<T>> f_;
};

extern template struct SkeletonWorkspace<double>;
extern template struct SkeletonWorkspace<Dual>;
extern template struct SkeletonWorkspace<Dual2>;

}  // namespace dynopt::bodies
