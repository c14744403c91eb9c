#pragma once
/// \file skeleton_algorithms.hpp
/// Kinematics and dynamics of a SkeletonModel, templated on the scalar T (double, Dual, Dual2).
///
/// Equations of motion: \f$ M(q)\,\ddot q + h(q, \dot q) = \tau + \sum_b J_b^T f^{ext}_b \f$,
/// with h the Coriolis, centrifugal and gravity terms. Every joint is treated as a chain of
/// one-dof primitive axes through massless intermediate frames; primitive k moves by
/// \f$\theta_k(q_j)\f$, so its joint-space velocity is \f$\theta_k' \dot q_j\f$ and its
/// acceleration \f$\theta_k' \ddot q_j + \theta_k'' \dot q_j^2\f$, and the axis twist
/// \f$S_k\f$ (fixed in the frame preceding the primitive, moving with velocity \f$V_{k-1}\f$)
/// changes as \f$\dot S_k = V_{k-1} \times S_k\f$. This gives the exact q-dependent motion
/// subspace and velocity-product term for spline-driven joints. The recursions run in world
/// coordinates about the world origin (see skeleton_workspace.hpp): RNEA (Featherstone 2008,
/// ch. 5), CRBA with composite inertias (ch. 6) and the branch-sparse \f$L^T D L\f$
/// factorisation of M (Featherstone 2005, "Efficient factorization of the joint-space inertia
/// matrix for branched kinematic trees").
///
/// Sizes: q, qd, qdd, tau, Q are nv = model.numCoordinates(); M is nv x nv; point Jacobians are
/// 3 x nv. Functions reading "the last kinematics" require forwardKinematics (with velocities
/// where stated) on the same workspace first; they check `ws.level` with DYNOPT_ASSERT.
/// Nothing allocates on the heap after the workspace is constructed (inputs passed as Eigen
/// vectors or contiguous segments).
#include <type_traits>

#include "bodies/skeleton/skeleton_model.hpp"
#include "bodies/skeleton/skeleton_workspace.hpp"

namespace dynopt::bodies {

/// Input vector of scalar T (T is deduced from the workspace only).
template <class T>
using InVector = Eigen::Ref<const VectorX<std::type_identity_t<T>>>;
template <class T>
using OutVector = Eigen::Ref<VectorX<std::type_identity_t<T>>>;
template <class T>
using OutMatrix = Eigen::Ref<MatrixX<std::type_identity_t<T>>>;
template <class T>
using InPoint = Vector3<std::type_identity_t<T>>;

/// Body poses, axis twists and joint Jacobian columns at q (sets ws.level = 1).
template <class T>
void forwardKinematics(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>& q);
/// Positions and spatial velocities at (q, qd) (sets ws.level = 2).
template <class T>
void forwardKinematics(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>& q,
                       const InVector<T>& qd);

/// World position (m) of the point p_B (m, body frame) fixed in body b; needs level >= 1.
template <class T>
Vector3<T> pointPosition(const SkeletonWorkspace<T>& ws, int b, const InPoint<T>& p_B);
/// World velocity (m/s) of the point p_B fixed in body b: \f$ v_O + \omega \times p_W \f$;
/// needs level 2.
template <class T>
Vector3<T> pointVelocity(const SkeletonWorkspace<T>& ws, int b, const InPoint<T>& p_B);
/// Point Jacobian \f$ J = \partial v_p / \partial \dot q \f$ (3 x nv, zero columns for
/// coordinates not moving b) of the point p_B fixed in body b; needs level >= 1.
template <class T>
void pointJacobian(const SkeletonModel& model, const SkeletonWorkspace<T>& ws, int b,
                   const InPoint<T>& p_B, OutMatrix<T> J);
/// Adds \f$ J_p^T F \f$ to Q: the generalised force (N or N m per coordinate) of a world force
/// F_W (N) applied at the world point p_W (m) of body b. Needs level >= 1. Q is accumulated,
/// not overwritten.
template <class T>
void generalizedForceFromPointForce(const SkeletonModel& model, const SkeletonWorkspace<T>& ws,
                                    int b, const InPoint<T>& p_W, const InPoint<T>& F_W,
                                    OutVector<T> Q);

/// Whole-model mass centre (m, world); needs level >= 1.
template <class T>
Vector3<T> centerOfMassPosition(const SkeletonModel& model, const SkeletonWorkspace<T>& ws);
/// Whole-model mass-centre velocity (m/s, world); needs level 2.
template <class T>
Vector3<T> centerOfMassVelocity(const SkeletonModel& model, const SkeletonWorkspace<T>& ws);
/// Kinetic energy \f$ \tfrac12 \sum_b V_b^T I_b V_b \f$ (J); needs level 2.
template <class T>
T kineticEnergy(const SkeletonModel& model, const SkeletonWorkspace<T>& ws);
/// Gravitational potential energy \f$ -\sum_b m_b\, g \cdot c_b \f$ (J, zero at the world
/// origin); needs level >= 1.
template <class T>
T potentialEnergy(const SkeletonModel& model, const SkeletonWorkspace<T>& ws);

/// Inverse dynamics by RNEA: \f$ \tau = M \ddot q + h - \sum J^T f^{ext} \f$ (N or N m).
/// `external` (optional) holds world spatial forces acting on the bodies.
template <class T>
void inverseDynamics(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>& q,
                     const InVector<T>& qd, const InVector<T>& qdd, OutVector<T> tau,
                     const BodyForces<T>* external = nullptr);
/// Bias forces \f$ h(q, \dot q) - \sum J^T f^{ext} \f$ = inverseDynamics at qdd = 0.
template <class T>
void biasForces(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>& q,
                const InVector<T>& qd, OutVector<T> h, const BodyForces<T>* external = nullptr);
/// Joint-space mass matrix M(q) (kg, kg m, kg m^2 entries) by CRBA; full symmetric output.
template <class T>
void massMatrix(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>& q,
                OutMatrix<T> M);
/// Forward dynamics \f$ \ddot q = M^{-1} (\tau - h + \sum J^T f^{ext}) \f$: RNEA bias, CRBA,
/// branch-sparse \f$ L^T D L \f$ factorisation (kept in ws for solveMassMatrix).
template <class T>
void forwardDynamics(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>& q,
                     const InVector<T>& qd, const InVector<T>& tau, OutVector<T> qdd,
                     const BodyForces<T>* external = nullptr);
/// Same at the kinematics already in ws (forwardKinematics with velocities, level 2), e.g.
/// after computing contact forces there: skips the repeated kinematics pass.
template <class T>
void forwardDynamics(const SkeletonModel& model, SkeletonWorkspace<T>& ws, const InVector<T>& tau,
                     OutVector<T> qdd, const BodyForces<T>* external = nullptr);
/// Overwrites x with \f$ M^{-1} x \f$ using the factor of the last forwardDynamics call.
template <class T>
void solveMassMatrix(const SkeletonModel& model, const SkeletonWorkspace<T>& ws, OutVector<T> x);

// Convenience overloads taking body-frame points in double for AD scalars.
template <class T>
  requires(!std::is_same_v<T, double>)
Vector3<T> pointPosition(const SkeletonWorkspace<T>& ws, int b, const Eigen::Vector3d& p_B) {
  return pointPosition(ws, b, InPoint<T>(p_B.cast<T>()));
}
template <class T>
  requires(!std::is_same_v<T, double>)
Vector3<T> pointVelocity(const SkeletonWorkspace<T>& ws, int b, const Eigen::Vector3d& p_B) {
  return pointVelocity(ws, b, InPoint<T>(p_B.cast<T>()));
}

#define DYNOPT_SKELETON_INSTANTIATE(PREFIX, T)                                                   \
  PREFIX template void forwardKinematics<T>(const SkeletonModel&, SkeletonWorkspace<T>&,         \
                                            const InVector<T>&);                                 \
  PREFIX template void forwardKinematics<T>(const SkeletonModel&, SkeletonWorkspace<T>&,         \
                                            const InVector<T>&, const InVector<T>&);             \
  PREFIX template Vector3<T> pointPosition<T>(const SkeletonWorkspace<T>&, int,                  \
                                              const InPoint<T>&);                                \
  PREFIX template Vector3<T> pointVelocity<T>(const SkeletonWorkspace<T>&, int,                  \
                                              const InPoint<T>&);                                \
  PREFIX template void pointJacobian<T>(const SkeletonModel&, const SkeletonWorkspace<T>&, int,  \
                                        const InPoint<T>&, OutMatrix<T>);                        \
  PREFIX template void generalizedForceFromPointForce<T>(                                        \
      const SkeletonModel&, const SkeletonWorkspace<T>&, int, const InPoint<T>&,                 \
      const InPoint<T>&, OutVector<T>);                                                          \
  PREFIX template Vector3<T> centerOfMassPosition<T>(const SkeletonModel&,                       \
                                                     const SkeletonWorkspace<T>&);               \
  PREFIX template Vector3<T> centerOfMassVelocity<T>(const SkeletonModel&,                       \
                                                     const SkeletonWorkspace<T>&);               \
  PREFIX template T kineticEnergy<T>(const SkeletonModel&, const SkeletonWorkspace<T>&);         \
  PREFIX template T potentialEnergy<T>(const SkeletonModel&, const SkeletonWorkspace<T>&);       \
  PREFIX template void inverseDynamics<T>(const SkeletonModel&, SkeletonWorkspace<T>&,           \
                                          const InVector<T>&, const InVector<T>&,                \
                                          const InVector<T>&, OutVector<T>,                      \
                                          const BodyForces<T>*);                                 \
  PREFIX template void biasForces<T>(const SkeletonModel&, SkeletonWorkspace<T>&,                \
                                     const InVector<T>&, const InVector<T>&, OutVector<T>,       \
                                     const BodyForces<T>*);                                      \
  PREFIX template void massMatrix<T>(const SkeletonModel&, SkeletonWorkspace<T>&,                \
                                     const InVector<T>&, OutMatrix<T>);                          \
  PREFIX template void forwardDynamics<T>(const SkeletonModel&, SkeletonWorkspace<T>&,           \
                                          const InVector<T>&, const InVector<T>&,                \
                                          const InVector<T>&, OutVector<T>,                      \
                                          const BodyForces<T>*);                                 \
  PREFIX template void forwardDynamics<T>(const SkeletonModel&, SkeletonWorkspace<T>&,           \
                                          const InVector<T>&, OutVector<T>,                      \
                                          const BodyForces<T>*);                                 \
  PREFIX template void solveMassMatrix<T>(const SkeletonModel&, const SkeletonWorkspace<T>&,     \
                                          OutVector<T>);

DYNOPT_SKELETON_INSTANTIATE(extern, double)
DYNOPT_SKELETON_INSTANTIATE(extern, Dual)
DYNOPT_SKELETON_INSTANTIATE(extern, Dual2)

}  // namespace dynopt::bodies
