#pragma once
/// \file muscle_path_impl.hpp
/// Template bodies of muscle_path.hpp; included only by muscle_path.cpp.
#include "bodies/paths/muscle_path.hpp"
#include "engine/core/error.hpp"

namespace dynopt::bodies {

template <class T>
void MusclePath::pointLocation(int i, const InVector<T>& q, Vector3<T>& p_B,
                               Vector3<T>* dp_dq) const {
  const Point& P = points_[i];
  for (int k = 0; k < 3; ++k) {
    if (P.moving && P.moving_component[k]) {
      T f, df, ddf;
      P.spline[k].evaluate(q(P.coordinate), f, df, ddf);
      p_B(k) = f;
      if (dp_dq) (*dp_dq)(k) = df;
    } else {
      p_B(k) = T(P.location(k));
      if (dp_dq) (*dp_dq)(k) = T(0.0);
    }
  }
}

template <class T>
Vector3<T> MusclePath::pointPosition(const SkeletonWorkspace<T>& ws, int i,
                                     const InVector<T>& q) const {
  Vector3<T> p_B;
  pointLocation<T>(i, q, p_B, nullptr);
  return bodies::pointPosition<T>(ws, points_[i].body, p_B);
}

template <class T>
T MusclePath::length(const SkeletonWorkspace<T>& ws, const InVector<T>& q) const {
  using std::sqrt;
  DYNOPT_ASSERT(ws.level >= 1, "MusclePath::length: call forwardKinematics first");
  T L(0.0);
  Vector3<T> prev;
  bool have_prev = false;
  for (int i = 0; i < numPoints(); ++i) {
    const Point& P = points_[i];
    if (P.conditional && !P.activeAt(value(q(P.coordinate)))) continue;
    const Vector3<T> p = pointPosition<T>(ws, i, q);
    if (have_prev) {
      const Vector3<T> d = p - prev;
      L += sqrt(d.squaredNorm());
    }
    prev = p;
    have_prev = true;
  }
  return L;
}

template <class T>
T MusclePath::lengtheningSpeed(const SkeletonWorkspace<T>& ws, const InVector<T>& q,
                               const InVector<T>& qd) const {
  using std::sqrt;
  DYNOPT_ASSERT(ws.level >= 2,
                "MusclePath::lengtheningSpeed: call forwardKinematics with velocities first");
  T Ld(0.0);
  Vector3<T> prev_p, prev_v;
  bool have_prev = false;
  for (int i = 0; i < numPoints(); ++i) {
    const Point& P = points_[i];
    if (P.conditional && !P.activeAt(value(q(P.coordinate)))) continue;
    Vector3<T> p_B, dp_dq;
    pointLocation<T>(i, q, p_B, &dp_dq);
    const Vector3<T> p = bodies::pointPosition<T>(ws, P.body, p_B);
    Vector3<T> v = bodies::pointVelocity<T>(ws, P.body, p_B);
    if (P.moving) {
      const Vector3<T> rel = dp_dq * qd(P.coordinate);
      v += ws.R_WB[P.body] * rel;
    }
    if (have_prev) {
      const Vector3<T> d = p - prev_p;
      const T len = sqrt(d.squaredNorm());
      Ld += d.dot(v - prev_v) / len;
    }
    prev_p = p;
    prev_v = v;
    have_prev = true;
  }
  return Ld;
}

template <class T>
void MusclePath::momentArms(const SkeletonModel& model, const SkeletonWorkspace<T>& ws,
                            const InVector<T>& q, OutVector<T> r) const {
  using std::sqrt;
  DYNOPT_ASSERT(ws.level >= 1, "MusclePath::momentArms: call forwardKinematics first");
  const int nq = model.numCoordinates();
  DYNOPT_ASSERT(r.size() == nq, "MusclePath::momentArms: r must have size nq");
  r.setZero();
  MatrixX<T> J(3, nq), J_prev(3, nq);
  Vector3<T> prev_p;
  bool have_prev = false;
  for (int i = 0; i < numPoints(); ++i) {
    const Point& P = points_[i];
    if (P.conditional && !P.activeAt(value(q(P.coordinate)))) continue;
    Vector3<T> p_B, dp_dq;
    pointLocation<T>(i, q, p_B, &dp_dq);
    const Vector3<T> p = bodies::pointPosition<T>(ws, P.body, p_B);
    pointJacobian<T>(model, ws, P.body, p_B, J);
    if (P.moving) {
      const Vector3<T> w = ws.R_WB[P.body] * dp_dq;
      for (int k = 0; k < 3; ++k) J(k, P.coordinate) += w(k);
    }
    if (have_prev) {
      const Vector3<T> d = p - prev_p;
      const T len = sqrt(d.squaredNorm());
      for (int j = 0; j < nq; ++j) {
        T s(0.0);
        for (int k = 0; k < 3; ++k) s += d(k) * (J(k, j) - J_prev(k, j));
        r(j) -= s / len;
      }
    }
    prev_p = p;
    J_prev = J;
    have_prev = true;
  }
}

}  // namespace dynopt::bodies
