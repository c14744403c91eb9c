#include "bodies/skeleton/skeleton_model.hpp"

#include <cmath>
#include <set>

#include "engine/core/error.hpp"

namespace dynopt::bodies {

namespace {

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
  return s;
}

void checkRotation(const Eigen::Matrix3d& R, const std::string& what) {
  if (!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-9 ||
      R.determinant() < 0.0)
    throw InputError(what + ": rotation is not orthonormal with determinant +1");
}

}  // namespace

int SkeletonModel::bodyIndex(std::string_view name) const {
  for (int b = 0; b < numBodies(); ++b)
    if (bodies_[b].spec.name == name) return b;
  std::vector<std::string> names;
  for (const Body& b : bodies_) names.push_back(b.spec.name);
  throw InputError("skeleton: unknown body '" + std::string(name) + "'; known: " + joinNames(names));
}

int SkeletonModel::coordinateIndex(std::string_view name) const {
  for (int j = 0; j < numCoordinates(); ++j)
    if (coordinates_[j].name == name) return j;
  throw InputError("skeleton: unknown coordinate '" + std::string(name) +
                   "'; known: " + joinNames(coordinateNames()));
}

std::vector<std::string> SkeletonModel::coordinateNames() const {
  std::vector<std::string> names;
  for (const Coordinate& c : coordinates_) names.push_back(c.name);
  return names;
}

Eigen::VectorXd SkeletonModel::defaultCoordinates() const {
  Eigen::VectorXd q(numCoordinates());
  for (int j = 0; j < numCoordinates(); ++j) q(j) = coordinates_[j].default_value;
  return q;
}

int SkeletonBuilder::addBody(BodySpec body, int parent, JointSpec joint) {
  if (parent < -1 || parent >= static_cast<int>(entries_.size()))
    throw InputError("skeleton: body '" + body.name + "' has parent index " +
                     std::to_string(parent) + ", which is not an existing body");
  entries_.push_back({std::move(body), parent, std::move(joint)});
  return static_cast<int>(entries_.size()) - 1;
}

int SkeletonBuilder::addBody(BodySpec body, std::string_view parent, JointSpec joint) {
  if (parent == "ground") return addBody(std::move(body), -1, std::move(joint));
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].body.name == parent)
      return addBody(std::move(body), static_cast<int>(i), std::move(joint));
  throw InputError("skeleton: body '" + body.name + "' has unknown parent '" +
                   std::string(parent) + "'");
}

SkeletonModel SkeletonBuilder::build() const {
  SkeletonModel m;
  if (!gravity_.allFinite()) throw InputError("skeleton: gravity is not finite");
  m.gravity_ = gravity_;
  std::set<std::string> body_names, coord_names;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    const std::string where = "skeleton body '" + e.body.name + "'";
    if (e.body.name.empty() || e.body.name == "ground" || !body_names.insert(e.body.name).second)
      throw InputError(where + ": body names must be unique, non-empty and not 'ground'");
    if (!(e.body.mass >= 0.0) || !std::isfinite(e.body.mass))
      throw InputError(where + ": mass must be finite and >= 0");
    if (!e.body.com.allFinite() || !e.body.inertia.allFinite())
      throw InputError(where + ": COM and inertia must be finite");
    if ((e.body.inertia - e.body.inertia.transpose()).norm() > 1e-12 * (1.0 + e.body.inertia.norm()))
      throw InputError(where + ": inertia must be symmetric");
    const Eigen::Vector3d ev =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(e.body.inertia).eigenvalues();
    if (ev.minCoeff() < -1e-12 * (1.0 + ev.maxCoeff()))
      throw InputError(where + ": inertia must be positive semi-definite");
    checkRotation(e.joint.parent_frame.rotation, where + " joint '" + e.joint.name + "' parent frame");
    checkRotation(e.joint.child_frame.rotation, where + " joint '" + e.joint.name + "' child frame");
    if (e.joint.axes.size() > 6)
      throw InputError(where + ": joint '" + e.joint.name + "' has more than 6 transform axes");

    SkeletonModel::Body b;
    b.spec = e.body;
    b.joint = e.joint;
    b.parent = e.parent;
    b.X_PF = e.joint.parent_frame;
    b.X_MB = e.joint.child_frame.inverse();
    b.X_PF_rotation_identity = b.X_PF.rotation == Eigen::Matrix3d::Identity();
    b.X_MB_rotation_identity = b.X_MB.rotation == Eigen::Matrix3d::Identity();
    b.first_coordinate = m.numCoordinates();
    b.num_coordinates = static_cast<int>(e.joint.coordinates.size());
    b.first_primitive = m.numPrimitives();
    b.num_primitives = static_cast<int>(e.joint.axes.size());
    std::vector<int> used(e.joint.coordinates.size(), 0);
    for (const TransformAxis& a : e.joint.axes) {
      SkeletonModel::Primitive p;
      p.rotation = a.motion == TransformAxis::Motion::Rotation;
      const double n = a.axis.norm();
      if (!(n > 1e-12) || !a.axis.allFinite())
        throw InputError(where + ": joint '" + e.joint.name + "' has a zero or non-finite axis");
      p.axis = a.axis / n;
      for (int c = 0; c < 3; ++c) {
        const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
        if (p.axis(c1) == 0.0 && p.axis(c2) == 0.0) {
          p.principal = c;
          p.principal_sign = p.axis(c) > 0 ? 1.0 : -1.0;
        }
      }
      p.function = a.function;
      if (a.function.kind == AxisFunction::Kind::Constant) {
        p.coordinate = -1;
      } else {
        if (a.coordinate < 0 || a.coordinate >= static_cast<int>(e.joint.coordinates.size()))
          throw InputError(where + ": joint '" + e.joint.name + "' axis coordinate index " +
                           std::to_string(a.coordinate) + " is out of range");
        used[a.coordinate] = 1;
        p.coordinate = b.first_coordinate + a.coordinate;
      }
      p.curved = a.function.kind == AxisFunction::Kind::Spline;
      m.primitives_.push_back(std::move(p));
    }
    for (std::size_t c = 0; c < e.joint.coordinates.size(); ++c) {
      const Coordinate& co = e.joint.coordinates[c];
      if (!used[c])
        throw InputError(where + ": coordinate '" + co.name + "' drives no transform axis");
      if (co.name.empty() || !coord_names.insert(co.name).second)
        throw InputError(where + ": coordinate names must be unique and non-empty ('" + co.name +
                         "')");
      if (!(co.min_value <= co.max_value))
        throw InputError(where + ": coordinate '" + co.name + "' has min > max");
      m.coordinates_.push_back(co);
      m.coordinate_body_.push_back(static_cast<int>(i));
    }
    // lambda array: previous coordinate in the same joint, else nearest ancestor's last one
    const int ancestor_last = b.parent >= 0 ? m.bodies_[b.parent].last_dof : -1;
    for (int c = 0; c < b.num_coordinates; ++c)
      m.coordinate_parent_.push_back(c == 0 ? ancestor_last : b.first_coordinate + c - 1);
    b.last_dof = b.num_coordinates > 0 ? b.first_coordinate + b.num_coordinates - 1 : ancestor_last;
    m.total_mass_ += e.body.mass;
    m.bodies_.push_back(std::move(b));
  }
  for (int i = m.numBodies() - 1; i >= 0; --i) {
    m.bodies_[i].subtree_mass += m.bodies_[i].spec.mass;
    if (m.bodies_[i].parent >= 0) m.bodies_[m.bodies_[i].parent].subtree_mass += m.bodies_[i].subtree_mass;
  }
  return m;
}

}  // namespace dynopt::bodies
