#pragma once
/// \file skeleton_algorithms_impl.hpp
/// Template bodies of skeleton_algorithms.hpp. Include only from skeleton_algorithms.cpp, which
/// instantiates them for double, Dual and Dual2.
///
/// Model constants stay double and are combined with T through scalar operations only (Eigen's
/// mixed products do not exist for Dual2 x double).
#include "bodies/skeleton/skeleton_algorithms.hpp"
#include "engine/core/error.hpp"

namespace dynopt::bodies {
namespace skeleton_detail {

/// R * a with R variable, a constant.
template <class T>
inline Vector3<T> mulVC(const Matrix3<T>& R, const Eigen::Vector3d& a) {
  Vector3<T> r;
  for (int i = 0; i < 3; ++i) r(i) = R(i, 0) * a(0) + R(i, 1) * a(1) + R(i, 2) * a(2);
  return r;
}

/// R * C with R variable, C constant.
template <class T>
inline Matrix3<T> mulMC(const Matrix3<T>& R, const Eigen::Matrix3d& C) {
  Matrix3<T> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = R(i, 0) * C(0, j) + R(i, 1) * C(1, j) + R(i, 2) * C(2, j);
  return r;
}

/// s * v with s a double constant (Eigen has no Dual2 x double matrix product).
template <class T, int N>
inline Eigen::Matrix<T, N, 1> scaled(double s, const Eigen::Matrix<T, N, 1>& v) {
  Eigen::Matrix<T, N, 1> r;
  for (int i = 0; i < N; ++i) r(i) = s * v(i);
  return r;
}

template <class T>
inline Matrix3<T> castM(const Eigen::Matrix3d& C) {
  Matrix3<T> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = T(C(i, j));
  return r;
}

template <class T>
inline Vector3<T> castV(const Eigen::Vector3d& c) {
  return Vector3<T>(T(c(0)), T(c(1)), T(c(2)));
}

/// Spatial motion cross product \f$ V \times S = (\omega \times s_\omega,\ \omega \times s_v + v \times s_\omega) \f$.
template <class T>
inline Vector6<T> crossMotion(const Vector6<T>& V, const Vector6<T>& S) {
  const Vector3<T> w = V.template head<3>(), v = V.template tail<3>();
  const Vector3<T> sw = S.template head<3>(), sv = S.template tail<3>();
  Vector6<T> r;
  r.template head<3>() = w.cross(sw);
  r.template tail<3>() = w.cross(sv) + v.cross(sw);
  return r;
}

/// Spatial force cross product \f$ V \times^* F = (\omega \times n + v \times f,\ \omega \times f) \f$.
template <class T>
inline Vector6<T> crossForce(const Vector6<T>& V, const Vector6<T>& F) {
  const Vector3<T> w = V.template head<3>(), v = V.template tail<3>();
  const Vector3<T> n = F.template head<3>(), fl = F.template tail<3>();
  Vector6<T> r;
  r.template head<3>() = w.cross(n) + v.cross(fl);
  r.template tail<3>() = w.cross(fl);
  return r;
}

/// Spatial inertia (about O) times motion: \f$ (\bar I_O \omega + h \times v,\ m v - h \times \omega) \f$.
template <class T>
inline Vector6<T> applyInertia(double m, const Vector3<T>& h, const Matrix3<T>& I,
                               const Vector6<T>& V) {
  const Vector3<T> w = V.template head<3>(), v = V.template tail<3>();
  Vector6<T> r;
  r.template head<3>() = I * w + h.cross(v);
  r.template tail<3>() = scaled(m, v) - h.cross(w);
  return r;
}

template <class T>
inline T dot6(const Vector6<T>& a, const Vector6<T>& b) {
  T s = a(0) * b(0);
  for (int i = 1; i < 6; ++i) s += a(i) * b(i);
  return s;
}

/// R <- R * Rot(axis, theta) for a primitive.
template <class T>
inline void rotateFrame(const SkeletonModel::Primitive& P, const T& theta, Matrix3<T>& R) {
  using std::cos;
  using std::sin;
  const T c = cos(theta);
  const T s = P.principal >= 0 ? T(P.principal_sign * sin(theta)) : T(sin(theta));
  if (P.principal >= 0) {
    const int i1 = (P.principal + 1) % 3, i2 = (P.principal + 2) % 3;
    const Vector3<T> a = R.col(i1), b = R.col(i2);
    R.col(i1) = c * a + s * b;
    R.col(i2) = c * b - s * a;
    return;
  }
  const Eigen::Vector3d& u = P.axis;
  const T omc = 1.0 - c;
  Matrix3<T> Q;
  Q(0, 0) = c + omc * (u(0) * u(0));
  Q(1, 1) = c + omc * (u(1) * u(1));
  Q(2, 2) = c + omc * (u(2) * u(2));
  Q(0, 1) = omc * (u(0) * u(1)) - s * u(2);
  Q(1, 0) = omc * (u(0) * u(1)) + s * u(2);
  Q(0, 2) = omc * (u(0) * u(2)) + s * u(1);
  Q(2, 0) = omc * (u(0) * u(2)) - s * u(1);
  Q(1, 2) = omc * (u(1) * u(2)) - s * u(0);
  Q(2, 1) = omc * (u(1) * u(2)) + s * u(0);
  const Matrix3<T> Rold = R;
  R.noalias() = Rold * Q;
}

template <class T>
void positionsPass(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>& q) {
  DYNOPT_ASSERT(q.size() == model.numCoordinates(), "forwardKinematics: q has the wrong size");
  const int nb = model.numBodies();
  for (int b = 0; b < nb; ++b) {
    const SkeletonModel::Body& B = model.body(b);
    Matrix3<T> R;
    Vector3<T> p;
    if (B.parent < 0) {
      R = castM<T>(B.X_PF.rotation);
      p = castV<T>(B.X_PF.translation);
    } else {
      const Matrix3<T>& RP = ws.R_WB[B.parent];
      R = B.X_PF_rotation_identity ? RP : mulMC(RP, B.X_PF.rotation);
      p = ws.p_WB[B.parent] + mulVC(RP, B.X_PF.translation);
    }
    for (int j = B.first_coordinate; j < B.first_coordinate + B.num_coordinates; ++j)
      ws.J[j].setZero();
    for (int k = B.first_primitive; k < B.first_primitive + B.num_primitives; ++k) {
      const SkeletonModel::Primitive& P = model.primitive(k);
      T& th = ws.theta[k];
      T& dth = ws.dtheta[k];
      T& ddth = ws.ddtheta[k];
      if (P.coordinate >= 0) {
        P.function.evaluate(T(q(P.coordinate)), th, dth, ddth);
      } else {
        th = T(P.function.offset);
        dth = T(0.0);
        ddth = T(0.0);
      }
      const Vector3<T> u =
          P.principal >= 0 ? scaled<T, 3>(P.principal_sign, R.col(P.principal)) : mulVC(R, P.axis);
      Vector6<T>& Sk = ws.S[k];
      if (P.rotation) {
        Sk.template head<3>() = u;
        Sk.template tail<3>() = p.cross(u);
        rotateFrame(P, th, R);
      } else {
        Sk.template head<3>().setZero();
        Sk.template tail<3>() = u;
        p += u * th;
      }
      if (P.coordinate >= 0) {
        if (P.function.kind == AxisFunction::Kind::Identity)
          ws.J[P.coordinate] += Sk;
        else
          ws.J[P.coordinate] += Sk * dth;
      }
    }
    Matrix3<T>& RB = ws.R_WB[b];
    if (B.X_MB_rotation_identity)
      RB = R;
    else
      RB = mulMC(R, B.X_MB.rotation);
    ws.p_WB[b] = p + mulVC(R, B.X_MB.translation);
    // world inertia about O
    const double m = B.spec.mass;
    const Vector3<T> cW = ws.p_WB[b] + mulVC(RB, B.spec.com);
    const Matrix3<T> RI = mulMC(RB, B.spec.inertia);
    Matrix3<T>& I = ws.I_O[b];
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) {
        I(i, j) = RI(i, 0) * RB(j, 0) + RI(i, 1) * RB(j, 1) + RI(i, 2) * RB(j, 2);
      }
    const T cc = cW.squaredNorm();
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) {
        if (i == j)
          I(i, i) += m * (cc - cW(i) * cW(i));
        else
          I(i, j) -= m * (cW(i) * cW(j));
        if (i != j) I(j, i) = I(i, j);
      }
    ws.h_W[b] = scaled(m, cW);
  }
  ws.level = 1;
  ws.factored = false;
}

template <class T>
void velocitiesPass(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>& qd) {
  DYNOPT_ASSERT(qd.size() == model.numCoordinates(), "forwardKinematics: qd has the wrong size");
  const int nb = model.numBodies();
  for (int b = 0; b < nb; ++b) {
    const SkeletonModel::Body& B = model.body(b);
    Vector6<T> Vk = B.parent < 0 ? Vector6<T>(Vector6<T>::Zero()) : ws.V[B.parent];
    Vector6<T> cb = Vector6<T>::Zero();
    for (int k = B.first_primitive; k < B.first_primitive + B.num_primitives; ++k) {
      const SkeletonModel::Primitive& P = model.primitive(k);
      if (P.coordinate < 0) continue;
      const T& qdj = qd(P.coordinate);
      const Vector6<T>& Sk = ws.S[k];
      const T thd = P.function.kind == AxisFunction::Kind::Identity ? T(qdj) : T(ws.dtheta[k] * qdj);
      cb += crossMotion(Vk, Sk) * thd;
      if (P.curved) cb += Sk * (ws.ddtheta[k] * (qdj * qdj));
      Vk += Sk * thd;
    }
    ws.V[b] = Vk;
    ws.c[b] = cb;
  }
  ws.level = 2;
}

/// RNEA on the current kinematics (level 2). qdd == nullptr means zero.
template <class T>
void rneaPass(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>* qdd,
              const BodyForces<T>* external, OutVector<T> tau) {
  const int nb = model.numBodies();
  if (external)
    DYNOPT_ASSERT(external->numBodies() == nb, "inverseDynamics: BodyForces has the wrong size");
  Vector6<T> A0 = Vector6<T>::Zero();
  for (int i = 0; i < 3; ++i) A0(3 + i) = T(-model.gravity()(i));
  for (int b = 0; b < nb; ++b) {
    const SkeletonModel::Body& B = model.body(b);
    Vector6<T>& Ab = ws.A[b];
    Ab = (B.parent < 0 ? A0 : ws.A[B.parent]) + ws.c[b];
    if (qdd)
      for (int j = B.first_coordinate; j < B.first_coordinate + B.num_coordinates; ++j)
        Ab += ws.J[j] * (*qdd)(j);
    const Vector6<T>& Vb = ws.V[b];
    const double m = B.spec.mass;
    ws.f[b] = applyInertia(m, ws.h_W[b], ws.I_O[b], Ab) +
              crossForce(Vb, applyInertia(m, ws.h_W[b], ws.I_O[b], Vb));
    if (external) ws.f[b] -= (*external)[b];
  }
  for (int b = nb - 1; b >= 0; --b) {
    const SkeletonModel::Body& B = model.body(b);
    for (int j = B.first_coordinate; j < B.first_coordinate + B.num_coordinates; ++j)
      tau(j) = dot6(ws.J[j], ws.f[b]);
    if (B.parent >= 0) ws.f[B.parent] += ws.f[b];
  }
}

/// CRBA on the current positions (level >= 1); writes the full symmetric matrix.
template <class T>
void crbaPass(const SkeletonModel& model, SkeletonWorkspace<T>& ws, OutMatrix<T> M) {
  const int nb = model.numBodies();
  for (int b = 0; b < nb; ++b) {
    ws.hc_W[b] = ws.h_W[b];
    ws.Ic_O[b] = ws.I_O[b];
  }
  for (int b = nb - 1; b >= 0; --b) {
    const int p = model.body(b).parent;
    if (p >= 0) {
      ws.hc_W[p] += ws.hc_W[b];
      ws.Ic_O[p] += ws.Ic_O[b];
    }
  }
  M.setZero();
  for (int b = 0; b < nb; ++b) {
    const SkeletonModel::Body& B = model.body(b);
    for (int j = B.first_coordinate; j < B.first_coordinate + B.num_coordinates; ++j) {
      const Vector6<T> F = applyInertia(B.subtree_mass, ws.hc_W[b], ws.Ic_O[b], ws.J[j]);
      for (int i = j; i != -1; i = model.coordinateParent(i)) {
        M(i, j) = dot6(ws.J[i], F);
        if (i != j) M(j, i) = M(i, j);
      }
    }
  }
}

/// In-place branch-sparse factorisation M = L^T D L (Featherstone 2005, LTDL).
template <class T>
void ltdlFactor(const SkeletonModel& model, MatrixX<T>& H) {
  const int n = model.numCoordinates();
  for (int k = n - 1; k >= 0; --k) {
    const T inv = 1.0 / H(k, k);
    for (int i = model.coordinateParent(k); i != -1; i = model.coordinateParent(i)) {
      const T a = H(k, i) * inv;
      for (int j = i; j != -1; j = model.coordinateParent(j)) H(i, j) -= a * H(k, j);
      H(k, i) = a;
    }
  }
}

/// Solves (L^T D L) x = b in place.
template <class T>
void ltdlSolve(const SkeletonModel& model, const MatrixX<T>& LD, OutVector<T> x) {
  const int n = model.numCoordinates();
  for (int i = n - 1; i >= 0; --i)
    for (int j = model.coordinateParent(i); j != -1; j = model.coordinateParent(j))
      x(j) -= LD(i, j) * x(i);
  for (int i = 0; i < n; ++i) x(i) /= LD(i, i);
  for (int i = 0; i < n; ++i)
    for (int j = model.coordinateParent(i); j != -1; j = model.coordinateParent(j))
      x(i) -= LD(i, j) * x(j);
}

}  // namespace skeleton_detail

template <class T>
SkeletonWorkspace<T>::SkeletonWorkspace(const SkeletonModel& model)
    : num_bodies(model.numBodies()), num_coordinates(model.numCoordinates()) {
  const int nb = num_bodies, nv = num_coordinates, np = model.numPrimitives();
  R_WB.assign(nb, Matrix3<T>::Identity());
  p_WB.assign(nb, Vector3<T>::Zero());
  h_W.assign(nb, Vector3<T>::Zero());
  I_O.assign(nb, Matrix3<T>::Zero());
  V.assign(nb, Vector6<T>::Zero());
  c.assign(nb, Vector6<T>::Zero());
  A.assign(nb, Vector6<T>::Zero());
  f.assign(nb, Vector6<T>::Zero());
  hc_W.assign(nb, Vector3<T>::Zero());
  Ic_O.assign(nb, Matrix3<T>::Zero());
  S.assign(np, Vector6<T>::Zero());
  theta.assign(np, T(0.0));
  dtheta.assign(np, T(0.0));
  ddtheta.assign(np, T(0.0));
  J.assign(nv, Vector6<T>::Zero());
  h = VectorX<T>::Zero(nv);
  M = MatrixX<T>::Zero(nv, nv);
  LD = MatrixX<T>::Zero(nv, nv);
}

template <class T>
void forwardKinematics(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>& q) {
  DYNOPT_ASSERT(ws.num_bodies == model.numBodies(), "skeleton workspace belongs to another model");
  skeleton_detail::positionsPass(model, ws, q);
}

template <class T>
void forwardKinematics(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>& q,
                       const InVector<T>& qd) {
  DYNOPT_ASSERT(ws.num_bodies == model.numBodies(), "skeleton workspace belongs to another model");
  skeleton_detail::positionsPass(model, ws, q);
  skeleton_detail::velocitiesPass(model, ws, qd);
}

template <class T>
Vector3<T> pointPosition(const SkeletonWorkspace<T>& ws, int b, const InPoint<T>& p_B) {
  DYNOPT_ASSERT(ws.level >= 1, "pointPosition: call forwardKinematics first");
  return ws.p_WB[b] + ws.R_WB[b] * p_B;
}

template <class T>
Vector3<T> pointVelocity(const SkeletonWorkspace<T>& ws, int b, const InPoint<T>& p_B) {
  DYNOPT_ASSERT(ws.level >= 2, "pointVelocity: call forwardKinematics with velocities first");
  const Vector3<T> p = ws.p_WB[b] + ws.R_WB[b] * p_B;
  const Vector3<T> w = ws.V[b].template head<3>();
  return ws.V[b].template tail<3>() + w.cross(p);
}

template <class T>
void pointJacobian(const SkeletonModel& model, const SkeletonWorkspace<T>& ws, int b,
                   const InPoint<T>& p_B, OutMatrix<T> Jp) {
  DYNOPT_ASSERT(ws.level >= 1, "pointJacobian: call forwardKinematics first");
  DYNOPT_ASSERT(Jp.rows() == 3 && Jp.cols() == model.numCoordinates(),
                "pointJacobian: J must be 3 x nv");
  const Vector3<T> p = ws.p_WB[b] + ws.R_WB[b] * p_B;
  Jp.setZero();
  for (int j = model.body(b).last_dof; j != -1; j = model.coordinateParent(j)) {
    const Vector3<T> w = ws.J[j].template head<3>();
    Jp.col(j) = ws.J[j].template tail<3>() + w.cross(p);
  }
}

template <class T>
void generalizedForceFromPointForce(const SkeletonModel& model, const SkeletonWorkspace<T>& ws,
                                    int b, const InPoint<T>& p_W, const InPoint<T>& F_W,
                                    OutVector<T> Q) {
  DYNOPT_ASSERT(ws.level >= 1, "generalizedForceFromPointForce: call forwardKinematics first");
  DYNOPT_ASSERT(Q.size() == model.numCoordinates(), "generalizedForceFromPointForce: Q size");
  Vector6<T> F;
  F.template head<3>() = p_W.cross(F_W);
  F.template tail<3>() = F_W;
  for (int j = model.body(b).last_dof; j != -1; j = model.coordinateParent(j))
    Q(j) += skeleton_detail::dot6(ws.J[j], F);
}

template <class T>
Vector3<T> centerOfMassPosition(const SkeletonModel& model, const SkeletonWorkspace<T>& ws) {
  DYNOPT_ASSERT(ws.level >= 1, "centerOfMassPosition: call forwardKinematics first");
  Vector3<T> h = Vector3<T>::Zero();
  for (int b = 0; b < model.numBodies(); ++b) h += ws.h_W[b];
  return skeleton_detail::scaled(1.0 / model.totalMass(), h);
}

template <class T>
Vector3<T> centerOfMassVelocity(const SkeletonModel& model, const SkeletonWorkspace<T>& ws) {
  DYNOPT_ASSERT(ws.level >= 2, "centerOfMassVelocity: call forwardKinematics with velocities");
  Vector3<T> p = Vector3<T>::Zero();  // linear momentum
  for (int b = 0; b < model.numBodies(); ++b) {
    const Vector3<T> w = ws.V[b].template head<3>();
    p += skeleton_detail::scaled<T, 3>(model.body(b).spec.mass, ws.V[b].template tail<3>()) +
         w.cross(ws.h_W[b]);
  }
  return skeleton_detail::scaled(1.0 / model.totalMass(), p);
}

template <class T>
T kineticEnergy(const SkeletonModel& model, const SkeletonWorkspace<T>& ws) {
  DYNOPT_ASSERT(ws.level >= 2, "kineticEnergy: call forwardKinematics with velocities first");
  T e(0.0);
  for (int b = 0; b < model.numBodies(); ++b)
    e += skeleton_detail::dot6(
        ws.V[b], skeleton_detail::applyInertia(model.body(b).spec.mass, ws.h_W[b], ws.I_O[b], ws.V[b]));
  return 0.5 * e;
}

template <class T>
T potentialEnergy(const SkeletonModel& model, const SkeletonWorkspace<T>& ws) {
  DYNOPT_ASSERT(ws.level >= 1, "potentialEnergy: call forwardKinematics first");
  T e(0.0);
  const Eigen::Vector3d& g = model.gravity();
  for (int b = 0; b < model.numBodies(); ++b)
    e -= g(0) * ws.h_W[b](0) + g(1) * ws.h_W[b](1) + g(2) * ws.h_W[b](2);
  return e;
}

template <class T>
void inverseDynamics(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>& q,
                     const InVector<T>& qd, const InVector<T>& qdd, OutVector<T> tau,
                     const BodyForces<T>* external) {
  DYNOPT_ASSERT(qdd.size() == model.numCoordinates() && tau.size() == model.numCoordinates(),
                "inverseDynamics: qdd or tau has the wrong size");
  forwardKinematics(model, ws, q, qd);
  skeleton_detail::rneaPass(model, ws, &qdd, external, tau);
}

template <class T>
void biasForces(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>& q,
                const InVector<T>& qd, OutVector<T> h, const BodyForces<T>* external) {
  DYNOPT_ASSERT(h.size() == model.numCoordinates(), "biasForces: h has the wrong size");
  forwardKinematics(model, ws, q, qd);
  skeleton_detail::rneaPass<T>(model, ws, nullptr, external, h);
}

template <class T>
void massMatrix(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>& q,
                OutMatrix<T> M) {
  const int n = model.numCoordinates();
  DYNOPT_ASSERT(M.rows() == n && M.cols() == n, "massMatrix: M must be nv x nv");
  forwardKinematics(model, ws, q);
  skeleton_detail::crbaPass(model, ws, M);
}

template <class T>
void forwardDynamics(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>& q,
                     const InVector<T>& qd, const InVector<T>& tau, OutVector<T> qdd,
                     const BodyForces<T>* external) {
  DYNOPT_ASSERT(tau.size() == model.numCoordinates() && qdd.size() == model.numCoordinates(),
                "forwardDynamics: tau or qdd has the wrong size");
  forwardKinematics(model, ws, q, qd);
  forwardDynamics(model, ws, tau, qdd, external);
}

template <class T>
void forwardDynamics(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>& tau,
                     OutVector<T> qdd, const BodyForces<T>* external) {
  DYNOPT_ASSERT(tau.size() == model.numCoordinates() && qdd.size() == model.numCoordinates(),
                "forwardDynamics: tau or qdd has the wrong size");
  DYNOPT_ASSERT(ws.level >= 2, "forwardDynamics: call forwardKinematics with velocities first");
  skeleton_detail::rneaPass<T>(model, ws, nullptr, external, ws.h);
  skeleton_detail::crbaPass<T>(model, ws, ws.LD);
  skeleton_detail::ltdlFactor(model, ws.LD);
  ws.factored = true;
  for (int i = 0; i < model.numCoordinates(); ++i) qdd(i) = tau(i) - ws.h(i);
  skeleton_detail::ltdlSolve(model, ws.LD, qdd);
}

template <class T>
void solveMassMatrix(const SkeletonModel& model, const SkeletonWorkspace<T>& ws, OutVector<T> x) {
  DYNOPT_ASSERT(ws.factored, "solveMassMatrix: call forwardDynamics first");
  DYNOPT_ASSERT(x.size() == model.numCoordinates(), "solveMassMatrix: x has the wrong size");
  skeleton_detail::ltdlSolve(model, ws.LD, x);
}

}  // namespace dynopt::bodies
