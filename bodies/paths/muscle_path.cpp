/// \file muscle_path.cpp
/// Construction of MusclePath and the only instantiation of its templates.
#include <algorithm>
#include <set>

#include "bodies/paths/muscle_path_impl.hpp"
#include "engine/core/names.hpp"

namespace dynopt::bodies {

namespace {

std::vector<std::string> bodyNames(const SkeletonModel& m) {
  std::vector<std::string> v;
  for (int b = 0; b < m.numBodies(); ++b) v.push_back(m.body(b).spec.name);
  return v;
}

int findBody(const SkeletonModel& m, const std::string& name, const std::string& where) {
  for (int b = 0; b < m.numBodies(); ++b)
    if (m.body(b).spec.name == name) return b;
  throw InputError(where + ": unknown body '" + name + "'" + didYouMean(name, bodyNames(m)));
}

int findCoordinate(const SkeletonModel& m, const std::string& name, const std::string& where) {
  for (int j = 0; j < m.numCoordinates(); ++j)
    if (m.coordinate(j).name == name) return j;
  throw InputError(where + ": unknown coordinate '" + name + "'" +
                   didYouMean(name, m.coordinateNames()));
}

/// Bodies on the tree path between a and b, excluding their lowest common ancestor.
void treePath(const SkeletonModel& m, int a, int b, std::set<int>& out) {
  std::vector<int> up_a;
  for (int x = a; x != -1; x = m.body(x).parent) up_a.push_back(x);
  int lca = -1;
  for (int x = b; x != -1; x = m.body(x).parent) {
    if (std::find(up_a.begin(), up_a.end(), x) != up_a.end()) {
      lca = x;
      break;
    }
    out.insert(x);
  }
  for (int x : up_a) {
    if (x == lca) break;
    out.insert(x);
  }
}

}  // namespace

MusclePath::MusclePath(const SkeletonModel& model, const std::vector<PathPointSpec>& points,
                       std::string name)
    : name_(std::move(name)) {
  const std::string where = "muscle path '" + name_ + "'";
  if (points.size() < 2) throw InputError(where + ": needs at least two points");
  std::set<int> spanned, bodies;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PathPointSpec& s = points[i];
    const std::string w = where + " point " + std::to_string(i);
    Point p;
    p.body = findBody(model, s.body, w);
    p.location = s.location;
    if (!p.location.allFinite()) throw InputError(w + ": location is not finite");
    p.conditional = s.conditional;
    p.moving = s.moving;
    if (s.conditional && s.moving)
      throw InputError(w + ": a point cannot be both conditional and moving");
    if (s.conditional || s.moving) {
      if (s.coordinate.empty()) throw InputError(w + ": needs a coordinate");
      p.coordinate = findCoordinate(model, s.coordinate, w);
      spanned.insert(p.coordinate);
    }
    if (s.conditional) {
      if (!(s.range_min <= s.range_max))
        throw InputError(w + ": conditional range is empty (min > max)");
      if (i == 0 || i + 1 == points.size())
        throw InputError(w + ": the first and last points cannot be conditional");
      p.range_min = s.range_min;
      p.range_max = s.range_max;
    }
    if (s.moving) {
      bool any = false;
      for (int k = 0; k < 3; ++k)
        if (s.moving_location[k]) {
          p.moving_component[k] = true;
          p.spline[k] = *s.moving_location[k];
          any = true;
        }
      if (!any) throw InputError(w + ": a moving point needs at least one spline component");
    }
    points_.push_back(std::move(p));
  }
  for (std::size_t i = 0; i + 1 < points_.size(); ++i)
    treePath(model, points_[i].body, points_[i + 1].body, bodies);
  for (int b : bodies) {
    const auto& B = model.body(b);
    for (int c = 0; c < B.num_coordinates; ++c) spanned.insert(B.first_coordinate + c);
  }
  spanned_.assign(spanned.begin(), spanned.end());
  path_bodies_.assign(bodies.begin(), bodies.end());
}

std::vector<std::pair<int, double>> MusclePath::switches() const {
  std::vector<std::pair<int, double>> s;
  for (const Point& p : points_)
    if (p.conditional) {
      s.emplace_back(p.coordinate, p.range_min);
      s.emplace_back(p.coordinate, p.range_max);
    }
  return s;
}

bool MusclePath::isActive(int i, const Eigen::Ref<const Eigen::VectorXd>& q) const {
  const Point& P = points_[i];
  return !P.conditional || P.activeAt(q(P.coordinate));
}

double MusclePath::lengthAt(const SkeletonModel& model, SkeletonWorkspace<double>& ws,
                            const Eigen::VectorXd& q) const {
  forwardKinematics<double>(model, ws, q);
  return length<double>(ws, q);
}

DYNOPT_MUSCLE_PATH_INSTANTIATE(, double)
DYNOPT_MUSCLE_PATH_INSTANTIATE(, Dual)
DYNOPT_MUSCLE_PATH_INSTANTIATE(, Dual2)

}  // namespace dynopt::bodies
