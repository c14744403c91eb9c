#pragma once
/// \file skeleton_derivatives.hpp
/// Jacobians of the skeleton's forward dynamics for the double-typed engine trunk.
#include "bodies/skeleton/skeleton_algorithms.hpp"

namespace dynopt::bodies {

/// Forward dynamics \f$\ddot q = FD(q, \dot q, \tau)\f$ and its Jacobians, using
/// \f$ \partial \ddot q/\partial x = -M^{-1}\, \partial ID(q, \dot q, \ddot q)/\partial x \f$
/// at fixed \f$\ddot q = FD(\cdot)\f$ for x in {q, qd}, and
/// \f$ \partial \ddot q / \partial \tau = M^{-1} \f$ (Carpentier & Mansard 2018, sec. III-C).
/// \f$\partial ID/\partial(q, \dot q)\f$ is taken by chunked forward AD (Dual, kChunk
/// directions per pass, 2 nv / kChunk inverse-dynamics passes). External forces, if given, are
/// held constant (chain their own derivatives outside). Owns its workspaces: allocate once,
/// reuse; not thread-safe (one instance per thread).
class ForwardDynamicsDerivatives {
 public:
  explicit ForwardDynamicsDerivatives(const SkeletonModel& model);

  /// Evaluates qdd and the three nv x nv Jacobians.
  void compute(const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& qd,
               const Eigen::Ref<const Eigen::VectorXd>& tau,
               const BodyForces<double>* external = nullptr);

  const Eigen::VectorXd& qdd() const { return qdd_; }
  const Eigen::MatrixXd& dqdd_dq() const { return dqdd_dq_; }
  const Eigen::MatrixXd& dqdd_dqd() const { return dqdd_dqd_; }
  const Eigen::MatrixXd& dqdd_dtau() const { return dqdd_dtau_; }

 private:
  const SkeletonModel& model_;
  SkeletonWorkspace<double> ws_;
  SkeletonWorkspace<Dual> ws_dual_;
  BodyForces<Dual> ext_dual_;
  VectorX<Dual> q_dual_, qd_dual_, qdd_dual_, tau_dual_;
  Eigen::VectorXd qdd_, col_;
  Eigen::MatrixXd dqdd_dq_, dqdd_dqd_, dqdd_dtau_;
};

}  // namespace dynopt::bodies
