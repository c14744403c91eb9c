#include "bodies/skeleton/bullet_multibody.hpp"

#if defined(DYNOPT_WITH_BULLET) && DYNOPT_WITH_BULLET

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <LinearMath/btScalar.h>

#include <vector>

#include "engine/core/error.hpp"

#ifndef BT_USE_DOUBLE_PRECISION
#error "dynopt needs double-precision Bullet (link the bullet-float64 libraries)"
#endif
static_assert(sizeof(btScalar) == sizeof(double), "btScalar must be double");

namespace dynopt::bodies {

namespace {

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v(0), v(1), v(2)); }

/// Quaternion of a rotation matrix.
btQuaternion btQuat(const Eigen::Matrix3d& R) {
  const btMatrix3x3 m(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
  btQuaternion q;
  m.getRotation(q);
  return q;
}

}  // namespace

struct BulletMultiBody::Impl {
  struct Link {
    int coordinate = -1;  ///< dynopt coordinate, -1 for a fixed link
    double mass = 0.0;
  };
  std::unique_ptr<btMultiBody> mb;
  std::vector<Link> links;
  std::vector<int> body_link;              ///< last (massive) link of each body
  std::vector<RigidTransform> X_BBp;       ///< Bullet link frame B' in the body frame
  Eigen::Vector3d gravity;
  btAlignedObjectArray<btScalar> sr;
  btAlignedObjectArray<btVector3> sv;
  btAlignedObjectArray<btMatrix3x3> sm;
};

BulletMultiBody::BulletMultiBody(const SkeletonModel& model) : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  I.gravity = model.gravity();
  const int nb = model.numBodies();
  int n_links = 0;
  for (int b = 0; b < nb; ++b) {
    const SkeletonModel::Body& B = model.body(b);
    int used = 0;
    for (int k = B.first_primitive; k < B.first_primitive + B.num_primitives; ++k) {
      if (model.primitive(k).function.kind != AxisFunction::Kind::Identity)
        throw InputError("BulletMultiBody: joint '" + B.joint.name +
                         "' has a non-identity axis function, which Bullet links cannot represent");
      ++used;
    }
    if (used != B.num_coordinates)
      throw InputError("BulletMultiBody: joint '" + B.joint.name +
                       "' has a coordinate driving several axes");
    n_links += std::max(1, B.num_primitives);
  }
  I.mb = std::make_unique<btMultiBody>(n_links, 1.0, btVector3(1.0, 1.0, 1.0), /*fixedBase=*/true,
                                       /*canSleep=*/false);
  I.links.resize(n_links);
  I.body_link.resize(nb);
  I.X_BBp.resize(nb);
  std::vector<Eigen::Vector3d> lambda(nb);
  for (int b = 0; b < nb; ++b) {
    const BodySpec& s = model.body(b).spec;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(s.inertia);
    Eigen::Matrix3d Q = es.eigenvectors();
    if (Q.determinant() < 0) Q.col(2) = -Q.col(2);
    lambda[b] = es.eigenvalues().cwiseMax(0.0);
    I.X_BBp[b] = RigidTransform::make(Q, s.com);
  }

  int link = 0;
  for (int b = 0; b < nb; ++b) {
    const SkeletonModel::Body& B = model.body(b);
    const int parent_link = B.parent < 0 ? -1 : I.body_link[B.parent];
    // joint frame F in the parent's Bullet frame (the fixed base frame is the world frame)
    const RigidTransform X_ParF =
        B.parent < 0 ? B.X_PF : I.X_BBp[B.parent].inverse() * B.X_PF;
    const RigidTransform X_MBp = B.X_MB * I.X_BBp[b];
    const double mass = B.spec.mass;
    const btVector3 inertia = bt(lambda[b]);
    if (B.num_primitives == 0) {
      const Eigen::Matrix3d R0 = X_ParF.rotation * X_MBp.rotation;
      const Eigen::Vector3d d = X_MBp.rotation.transpose() * X_MBp.translation;
      I.mb->setupFixed(link, mass, inertia, parent_link, btQuat(R0.transpose()),
                       bt(X_ParF.translation), bt(d));
      I.links[link] = {-1, mass};
      I.body_link[b] = link++;
      continue;
    }
    for (int k = 0; k < B.num_primitives; ++k) {
      const SkeletonModel::Primitive& P = model.primitive(B.first_primitive + k);
      const bool last = k == B.num_primitives - 1;
      const int par = k == 0 ? parent_link : link - 1;
      const RigidTransform X_ParPrev = k == 0 ? X_ParF : RigidTransform::identity();
      const Eigen::Matrix3d R_X = last ? X_MBp.rotation : Eigen::Matrix3d::Identity();
      const Eigen::Vector3d pC = last ? X_MBp.translation : Eigen::Vector3d::Zero();
      const Eigen::Matrix3d R0 = X_ParPrev.rotation * R_X;
      const Eigen::Vector3d axis = R_X.transpose() * P.axis;
      const Eigen::Vector3d d = R_X.transpose() * pC;
      const double m = last ? mass : 0.0;
      const btVector3 in = last ? inertia : btVector3(0, 0, 0);
      if (P.rotation)
        I.mb->setupRevolute(link, m, in, par, btQuat(R0.transpose()), bt(axis),
                            bt(X_ParPrev.translation), bt(d), true);
      else
        I.mb->setupPrismatic(link, m, in, par, btQuat(R0.transpose()), bt(axis),
                             bt(X_ParPrev.translation), bt(d), true);
      I.links[link] = {P.coordinate, m};
      ++link;
    }
    I.body_link[b] = link - 1;
  }
  I.mb->finalizeMultiDof();
  I.mb->setLinearDamping(0.0);
  I.mb->setAngularDamping(0.0);
  I.mb->setUseGyroTerm(true);
  I.mb->setMaxCoordinateVelocity(1e30);
  I.mb->setBasePos(btVector3(0, 0, 0));
  I.mb->setWorldToBaseRot(btQuaternion(0, 0, 0, 1));
  I.mb->setBaseVel(btVector3(0, 0, 0));
  I.mb->setBaseOmega(btVector3(0, 0, 0));
}

BulletMultiBody::~BulletMultiBody() = default;

int BulletMultiBody::numLinks() const { return static_cast<int>(impl_->links.size()); }
btMultiBody& BulletMultiBody::multiBody() { return *impl_->mb; }

void BulletMultiBody::setState(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  Impl& I = *impl_;
  for (int l = 0; l < numLinks(); ++l) {
    const int c = I.links[l].coordinate;
    if (c < 0) continue;
    I.mb->setJointPos(l, q(c));
    I.mb->setJointVel(l, qd(c));
  }
}

void BulletMultiBody::forwardDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                      const Eigen::VectorXd& tau, Eigen::VectorXd& qdd) {
  Impl& I = *impl_;
  btMultiBody& mb = *I.mb;
  mb.clearForcesAndTorques();
  setState(q, qd);
  for (int l = 0; l < numLinks(); ++l) {
    const int c = I.links[l].coordinate;
    if (c >= 0) mb.addJointTorque(l, tau(c));
    if (I.links[l].mass > 0.0) mb.addLinkForce(l, bt(I.links[l].mass * I.gravity));
  }
  mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, I.sr, I.sv, I.sm, false, false, false);
  const btScalar* a = &I.sr[mb.getNumDofs()];
  qdd.resize(q.size());
  for (int l = 0; l < numLinks(); ++l) {
    const int c = I.links[l].coordinate;
    if (c >= 0) qdd(c) = a[6 + mb.getLink(l).m_dofOffset];
  }
}

void BulletMultiBody::bodyPose(int b, Eigen::Matrix3d& R_WB, Eigen::Vector3d& p_WB) const {
  const Impl& I = *impl_;
  const int l = I.body_link[b];
  btMatrix3x3 eye;
  eye.setIdentity();
  const btMatrix3x3 Rw = I.mb->localFrameToWorld(l, eye);
  const btVector3 pw = I.mb->localPosToWorld(l, btVector3(0, 0, 0));
  Eigen::Matrix3d R_WBp;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R_WBp(i, j) = Rw[i][j];
  const Eigen::Vector3d p_WBp(pw.x(), pw.y(), pw.z());
  // X_WB = X_WB' * X_B'B
  const RigidTransform X_WB = RigidTransform::make(R_WBp, p_WBp) * I.X_BBp[b].inverse();
  R_WB = X_WB.rotation;
  p_WB = X_WB.translation;
}

}  // namespace dynopt::bodies

#endif
