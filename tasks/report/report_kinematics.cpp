/// \file report_kinematics.cpp
#include "tasks/report/report_kinematics.hpp"

#include <map>

#include "bodies/skeleton/skeleton_algorithms.hpp"
#include "engine/core/error.hpp"

namespace dynopt::tasks {

using bodies::SkeletonWorkspace;

std::string contactGroupOf(const std::string& body) {
  if (body.size() > 2 && body.compare(body.size() - 2, 2, "_r") == 0) return "right";
  if (body.size() > 2 && body.compare(body.size() - 2, 2, "_l") == 0) return "left";
  return body;
}

ReportKinematics::ReportKinematics(const MusculoskeletalSetup& setup) : skel_(setup.skeleton) {
  const auto& model = setup.model;
  const int nb = skel_.numBodies();
  const auto add = [&](int body, const Eigen::Vector3d& loc, PointKind kind,
                       const std::string& name = {}) {
    points_.push_back({body, loc, kind, name, -1, -1});
    return static_cast<int>(points_.size()) - 1;
  };
  // joint centres, segments from each body's to its children's
  std::vector<int> jc(nb);
  std::vector<int> children(nb, 0);
  for (int b = 0; b < nb; ++b) {
    jc[b] = add(b, skel_.body(b).joint.child_frame.translation, PointKind::JointCentre);
    if (skel_.body(b).parent >= 0) ++children[skel_.body(b).parent];
  }
  for (int c = 0; c < nb; ++c)
    if (skel_.body(c).parent >= 0) segments_.emplace_back(jc[skel_.body(c).parent], jc[c]);
  // markers
  std::vector<int> marker_count(nb, 0);
  for (const auto& mk : model.markers) {
    const int b = skel_.bodyIndex(mk.body);
    const int p = add(b, mk.location, PointKind::Marker, mk.name);
    ++marker_count[b];
    if (children[b] == 0) segments_.emplace_back(jc[b], p);
  }
  // tips of leaf bodies without markers
  for (int b = 0; b < nb; ++b) {
    if (children[b] > 0 || marker_count[b] > 0) continue;
    const Eigen::Vector3d j = skel_.body(b).joint.child_frame.translation;
    const Eigen::Vector3d c = skel_.body(b).spec.com;
    if ((c - j).norm() < 1e-6) continue;
    segments_.emplace_back(jc[b], add(b, j + 2.0 * (c - j), PointKind::Tip));
  }
  // contacts, grouped as the plant groups them
  std::map<std::string, int> gi;
  for (const auto& cs : model.contacts) {
    const int b = skel_.bodyIndex(cs.body);
    Contact c;
    c.name = cs.name;
    c.group = contactGroupOf(cs.body);
    c.point = add(b, cs.location, PointKind::Contact, cs.name);
    c.radius = cs.parameters.radius;
    if (!gi.count(c.group)) {
      gi[c.group] = static_cast<int>(groups_.size());
      groups_.push_back(c.group);
    }
    contact_group_.push_back(gi[c.group]);
    contacts_.push_back(c);
    laws_.emplace_back(cs.parameters);
  }
  if (!model.contacts.empty()) ground_height_ = model.contacts.front().parameters.ground_height;
  // muscle paths (exact geometry)
  for (size_t m = 0; m < model.muscles.size(); ++m) {
    const auto& ms = model.muscles[m];
    paths_.emplace_back(skel_, ms.path, ms.name);
    const auto& path = paths_.back();
    Muscle mu;
    mu.name = ms.name;
    for (int i = 0; i < path.numPoints(); ++i) {
      const auto& pt = path.point(i);
      const int p = add(pt.body, pt.location, PointKind::PathPoint);
      points_[p].muscle = static_cast<int>(m);
      points_[p].path_index = i;
      mu.points.push_back(p);
      mu.conditional = mu.conditional || pt.conditional;
    }
    muscles_.push_back(std::move(mu));
  }
}

std::vector<std::string> ReportKinematics::bodyNames() const {
  std::vector<std::string> n;
  for (int b = 0; b < skel_.numBodies(); ++b) n.push_back(skel_.body(b).spec.name);
  return n;
}

std::vector<int> ReportKinematics::bodyParents() const {
  std::vector<int> p;
  for (int b = 0; b < skel_.numBodies(); ++b) p.push_back(skel_.body(b).parent);
  return p;
}

ReportKinematics::Pose ReportKinematics::pose(const Eigen::VectorXd& q,
                                              const Eigen::VectorXd& qd) const {
  const int nq = skel_.numCoordinates();
  if (q.size() != nq || qd.size() != nq)
    throw InternalError("ReportKinematics::pose: expected " + std::to_string(nq) +
                        " coordinates and speeds");
  SkeletonWorkspace<double> ws(skel_);
  bodies::forwardKinematics<double>(skel_, ws, q, qd);
  Pose P;
  P.points.resize(points_.size());
  for (size_t k = 0; k < points_.size(); ++k) {
    const Point& pt = points_[k];
    if (pt.kind == PointKind::PathPoint)
      P.points[k] = paths_[pt.muscle].pointPosition<double>(ws, pt.path_index, q);
    else
      P.points[k] = bodies::pointPosition<double>(ws, pt.body, pt.location);
  }
  P.active.resize(muscles_.size());
  for (size_t m = 0; m < muscles_.size(); ++m) {
    P.active[m].resize(muscles_[m].points.size());
    for (size_t i = 0; i < muscles_[m].points.size(); ++i)
      P.active[m][i] = paths_[m].isActive(static_cast<int>(i), q) ? 1 : 0;
  }
  P.com = bodies::centerOfMassPosition<double>(skel_, ws);
  const size_t ng = groups_.size();
  P.group_force.assign(ng, Eigen::Vector3d::Zero());
  P.group_cop.assign(ng, Eigen::Vector3d::Zero());
  std::vector<double> load(ng, 0.0);
  std::vector<Eigen::Vector3d> mean(ng, Eigen::Vector3d::Zero());
  std::vector<int> count(ng, 0);
  for (size_t c = 0; c < contacts_.size(); ++c) {
    const Point& pt = points_[contacts_[c].point];
    const Eigen::Vector3d p = P.points[contacts_[c].point];
    const Eigen::Vector3d v = bodies::pointVelocity<double>(ws, pt.body, pt.location);
    const auto out = laws_[c].calc<double>(p, v);
    P.contact_force.push_back(out.force);
    P.contact_point.push_back(out.contact_point);
    const int g = contact_group_[c];
    P.group_force[g] += out.force;
    P.group_cop[g] += out.normal_force * out.contact_point;
    load[g] += out.normal_force;
    mean[g] += out.contact_point;
    ++count[g];
  }
  for (size_t g = 0; g < ng; ++g)
    P.group_cop[g] = load[g] > 1e-9 ? Eigen::Vector3d(P.group_cop[g] / load[g])
                                    : Eigen::Vector3d(mean[g] / std::max(1, count[g]));
  return P;
}

}  // namespace dynopt::tasks
