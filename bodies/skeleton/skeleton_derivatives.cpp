#include "bodies/skeleton/skeleton_derivatives.hpp"

namespace dynopt::bodies {

ForwardDynamicsDerivatives::ForwardDynamicsDerivatives(const SkeletonModel& model)
    : model_(model), ws_(model), ws_dual_(model), ext_dual_(model) {
  const int n = model.numCoordinates();
  q_dual_ = VectorX<Dual>::Constant(n, Dual(0.0));
  qd_dual_ = q_dual_;
  qdd_dual_ = q_dual_;
  tau_dual_ = q_dual_;
  qdd_ = Eigen::VectorXd::Zero(n);
  col_ = Eigen::VectorXd::Zero(n);
  dqdd_dq_ = Eigen::MatrixXd::Zero(n, n);
  dqdd_dqd_ = dqdd_dq_;
  dqdd_dtau_ = dqdd_dq_;
}

void ForwardDynamicsDerivatives::compute(const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd,
                                         const Eigen::Ref<const Eigen::VectorXd>& tau,
                                         const BodyForces<double>* external) {
  const int n = model_.numCoordinates();
  forwardDynamics(model_, ws_, q, qd, tau, qdd_, external);
  if (external) {
    ext_dual_.setZero();
    for (int b = 0; b < model_.numBodies(); ++b) {
      Vector6<Dual> f;
      for (int i = 0; i < 6; ++i) f(i) = Dual((*external)[b](i));
      ext_dual_.addSpatialForce(b, f);
    }
  }
  for (int i = 0; i < n; ++i) {
    qdd_dual_(i) = Dual(qdd_(i));
    tau_dual_(i) = Dual(0.0);
  }
  // Seeds over x = (q, qd), kChunk directions per pass.
  for (int c0 = 0; c0 < 2 * n; c0 += kChunk) {
    for (int i = 0; i < n; ++i) {
      q_dual_(i) = Dual(q(i));
      qd_dual_(i) = Dual(qd(i));
    }
    for (int k = 0; k < kChunk && c0 + k < 2 * n; ++k) {
      const int x = c0 + k;
      if (x < n)
        q_dual_(x).derivatives()(k) = 1.0;
      else
        qd_dual_(x - n).derivatives()(k) = 1.0;
    }
    inverseDynamics(model_, ws_dual_, q_dual_, qd_dual_, qdd_dual_, tau_dual_,
                    external ? &ext_dual_ : nullptr);
    for (int k = 0; k < kChunk && c0 + k < 2 * n; ++k) {
      const int x = c0 + k;
      for (int i = 0; i < n; ++i) col_(i) = -tau_dual_(i).derivatives()(k);
      solveMassMatrix(model_, ws_, col_);
      if (x < n)
        dqdd_dq_.col(x) = col_;
      else
        dqdd_dqd_.col(x - n) = col_;
    }
  }
  for (int j = 0; j < n; ++j) {
    col_.setZero();
    col_(j) = 1.0;
    solveMassMatrix(model_, ws_, col_);
    dqdd_dtau_.col(j) = col_;
  }
}

}  // namespace dynopt::bodies
