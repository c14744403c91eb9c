#pragma once
/// \file muscle_path.hpp
/// Exact straight-line muscle path geometry: a polyline through body-fixed, conditional and
/// moving points, evaluated from the skeleton kinematics. Templated on the scalar (double,
/// Dual, Dual2; explicit instantiation in muscle_path.cpp).
///
/// With the active points \f$P_0 \dots P_{n-1}\f$ (world positions \f$p_i(q)\f$, m):
/// \f[ L = \sum_{i=0}^{n-2} \lVert p_{i+1} - p_i \rVert, \qquad
///     \dot L = \sum_i u_i \cdot (v_{i+1} - v_i), \qquad u_i = \frac{p_{i+1} - p_i}{\lVert p_{i+1} - p_i\rVert}, \f]
/// with \f$v_i\f$ the world velocity of point i: for a body-fixed point \f$v = v_O + \omega \times p\f$;
/// for a moving point the term \f$R_{WB}\,(\mathrm d p_B/\mathrm d q_j)\,\dot q_j\f$ is added.
/// Moment arms \f$r_j = -\partial L/\partial q_j\f$ (m or dimensionless for translations) come
/// from the point Jacobians: \f$\partial L/\partial q = \sum_i u_i^T (J_{i+1} - J_i)\f$.
/// A conditional point is active while the *value* of its coordinate lies in its range (the
/// switch itself is not differentiated), so L is continuous only if the point lies on the
/// straight line at the switch; the length generally has a kink there (a jump in moment arm).
///
/// Spanned coordinates are those whose motion can change the path: the coordinates of the joints
/// on the tree paths between the bodies of consecutive points, plus the coordinates driving
/// conditional and moving points. Coordinates of the joint above the common ancestor (e.g. the
/// pelvis free joint for a hip muscle) move the whole path rigidly and are not spanned.
#include <string>
#include <vector>

#include "bodies/paths/path_point_spec.hpp"
#include "bodies/skeleton/skeleton_algorithms.hpp"

namespace dynopt::bodies {

class MusclePath {
 public:
  /// One resolved point.
  struct Point {
    int body = -1;                 ///< body index
    Eigen::Vector3d location;      ///< m, body frame (fixed components)
    int coordinate = -1;           ///< global coordinate index (conditional / moving), else -1
    bool conditional = false;
    double range_min = 0.0, range_max = 0.0;
    bool moving = false;
    std::array<bool, 3> moving_component{false, false, false};
    std::array<NaturalCubicSpline, 3> spline;  ///< used where moving_component[k]
    /// In the path when its coordinate has value v (always, for non-conditional points).
    bool activeAt(double v) const { return !conditional || (v >= range_min && v <= range_max); }
  };

  MusclePath() = default;
  /// Resolves body and coordinate names against `model`.
  /// \throws InputError (unknown names, fewer than two points, a conditional or moving point
  ///   without coordinate, an empty conditional range, the first or last point conditional)
  MusclePath(const SkeletonModel& model, const std::vector<PathPointSpec>& points,
             std::string name = {});

  const std::string& name() const { return name_; }
  int numPoints() const { return static_cast<int>(points_.size()); }
  const Point& point(int i) const { return points_[i]; }
  /// Spanned coordinates (global indices, ascending).
  const std::vector<int>& spannedCoordinates() const { return spanned_; }
  /// Bodies whose joints lie on the tree paths between the point bodies (ascending): their
  /// joint definitions determine the geometry (used for hashing).
  const std::vector<int>& pathBodies() const { return path_bodies_; }
  /// Global coordinate indices at which conditional points switch, with the switch values.
  std::vector<std::pair<int, double>> switches() const;

  /// Whether point i is part of the path at coordinates q (size nq).
  bool isActive(int i, const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /// World position (m) of point i; needs forwardKinematics (level >= 1) at q.
  template <class T>
  Vector3<T> pointPosition(const SkeletonWorkspace<T>& ws, int i, const InVector<T>& q) const;

  /// Path length L (m); needs forwardKinematics (level >= 1) at the same q (size nq).
  template <class T>
  T length(const SkeletonWorkspace<T>& ws, const InVector<T>& q) const;
  /// Lengthening speed dL/dt (m/s, positive = lengthening); needs forwardKinematics with
  /// velocities (level 2) at the same q, qd.
  template <class T>
  T lengtheningSpeed(const SkeletonWorkspace<T>& ws, const InVector<T>& q,
                     const InVector<T>& qd) const;
  /// Moment arms \f$r = -\partial L/\partial q\f$ (size nq, zero outside the spanned
  /// coordinates); needs forwardKinematics (level >= 1). Allocates a 3 x nq scratch matrix.
  template <class T>
  void momentArms(const SkeletonModel& model, const SkeletonWorkspace<T>& ws,
                  const InVector<T>& q, OutVector<T> r) const;

  /// Convenience for fitting and tests: L(q) in double with a caller-owned workspace.
  double lengthAt(const SkeletonModel& model, SkeletonWorkspace<double>& ws,
                  const Eigen::VectorXd& q) const;

 private:
  template <class T>
  void pointLocation(int i, const InVector<T>& q, Vector3<T>& p_B, Vector3<T>* dp_dq) const;

  std::string name_;
  std::vector<Point> points_;
  std::vector<int> spanned_;
  std::vector<int> path_bodies_;
};

#define DYNOPT_MUSCLE_PATH_INSTANTIATE(PREFIX, T)                                              \
  PREFIX template Vector3<T> MusclePath::pointPosition<T>(const SkeletonWorkspace<T>&, int,    \
                                                          const InVector<T>&) const;           \
  PREFIX template T MusclePath::length<T>(const SkeletonWorkspace<T>&, const InVector<T>&)     \
      const;                                                                                   \
  PREFIX template T MusclePath::lengtheningSpeed<T>(const SkeletonWorkspace<T>&,               \
                                                    const InVector<T>&, const InVector<T>&)    \
      const;                                                                                   \
  PREFIX template void MusclePath::momentArms<T>(const SkeletonModel&,                         \
                                                 const SkeletonWorkspace<T>&,                  \
                                                 const InVector<T>&, OutVector<T>) const;

DYNOPT_MUSCLE_PATH_INSTANTIATE(extern, double)
DYNOPT_MUSCLE_PATH_INSTANTIATE(extern, Dual)
DYNOPT_MUSCLE_PATH_INSTANTIATE(extern, Dual2)

}  // namespace dynopt::bodies
