/// \file path_fitting.cpp
/// Least-squares surrogate fitting and validation (see path_fitting.hpp).
#include "bodies/paths/path_fitting.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <algorithm>
#include <random>

#include "engine/core/error.hpp"
#include "engine/core/names.hpp"

namespace dynopt::bodies {

namespace {

constexpr const char* kAlgorithmVersion = "chebyshev-ls-blend-v2";

// ---------------------------------------------------------------------------------------------
// hashing

class Hasher {
 public:
  void add(const std::string& s) {
    for (unsigned char c : s) byte(c);
    byte(0xff);
  }
  void add(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%a", v);
    add(std::string(buf));
  }
  void add(int v) { add(std::to_string(v)); }
  void add(const Eigen::Vector3d& v) {
    for (int k = 0; k < 3; ++k) add(v(k));
  }
  void add(const Eigen::Matrix3d& m) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) add(m(i, j));
  }
  void add(const NaturalCubicSpline& s) {
    add(s.numKnots());
    for (double x : s.knotsX()) add(x);
    for (double y : s.knotsY()) add(y);
  }
  std::string hex() const {
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  void byte(unsigned char c) {
    h_ ^= c;
    h_ *= 1099511628211ull;
  }
  std::uint64_t h_ = 1469598103934665603ull;  // FNV-1a 64
};

// ---------------------------------------------------------------------------------------------
// sampling

double radicalInverse(std::uint64_t i, unsigned base) {
  double f = 1.0, r = 0.0;
  while (i > 0) {
    f /= base;
    r += f * static_cast<double>(i % base);
    i /= base;
  }
  return r;
}

constexpr unsigned kPrimes[PathSurrogate::kMaxSpanned] = {2, 3, 5, 7, 11, 13};

/// Halton point i in (0, 1)^n.
void halton(std::uint64_t i, int n, double* u) {
  for (int k = 0; k < n; ++k) u[k] = radicalInverse(i, kPrimes[k]);
}

struct Sampler {
  const SkeletonModel& model;
  const MusclePath& path;
  const PathFitBox& box;
  SkeletonWorkspace<double> ws;
  Eigen::VectorXd q;

  double width;

  Sampler(const SkeletonModel& m, const MusclePath& p, const PathFitBox& b, double blend_width)
      : model(m), path(p), box(b), ws(m), q(m.defaultCoordinates()), width(blend_width) {}

  void setX(const double* x) {
    for (std::size_t i = 0; i < box.coordinates.size(); ++i)
      q(box.coordinates[i]) = toQ(static_cast<int>(i), x[i]);
  }
  /// Exact length at normalised box coordinates x in [-1, 1]^n.
  double exactAtX(const double* x) {
    setX(x);
    return path.lengthAt(model, ws, q);
  }
  /// Fitting reference at x: the blended length (equal to the exact one outside the bands).
  double lengthAtX(const double* x) {
    setX(x);
    return blendedPathLength(model, path, ws, q, width);
  }
  /// True when some conditional coordinate lies within the blend band of one of its switches.
  bool inBand() const {
    for (const auto& [j, v] : path.switches())
      if (std::abs(q(j) - v) < width) return true;
    return false;
  }
  double toQ(int i, double x) const {
    const double c = 0.5 * (box.lower[i] + box.upper[i]);
    const double h = 0.5 * (box.upper[i] - box.lower[i]);
    return c + h * x;
  }
  double toX(int i, double qv) const {
    const double c = 0.5 * (box.lower[i] + box.upper[i]);
    const double h = 0.5 * (box.upper[i] - box.lower[i]);
    return (qv - c) / h;
  }
};

/// Fills row `r` of A with the basis values at x (terms of degree <= d, canonical order).
void basisRow(const double* x, int n, int d, const std::vector<std::uint8_t>& exps,
              Eigen::MatrixXd& M, int r) {
  double t[PathSurrogate::kMaxSpanned][PathSurrogate::kMaxDegree + 1];
  for (int i = 0; i < n; ++i) {
    t[i][0] = 1.0;
    if (d >= 1) t[i][1] = x[i];
    for (int k = 1; k < d; ++k) t[i][k + 1] = 2.0 * x[i] * t[i][k] - t[i][k - 1];
  }
  const int m = static_cast<int>(M.cols());
  for (int j = 0; j < m; ++j) {
    double p = 1.0;
    for (int i = 0; i < n; ++i) p *= t[i][exps[static_cast<std::size_t>(j) * n + i]];
    M(r, j) = p;
  }
}

}  // namespace

double switchWeight(double v, double lo, double hi, double width) {
  if (!(width > 0.0)) return v >= lo && v <= hi ? 1.0 : 0.0;
  const auto step = [&](double u) {  // 0 for u <= -w, 1 for u >= w, C2 quintic between
    const double t = std::clamp(0.5 * (u / width + 1.0), 0.0, 1.0);
    return t * t * t * (t * (6.0 * t - 15.0) + 10.0);
  };
  return step(v - lo) * step(hi - v);
}

double blendedPathLength(const SkeletonModel& model, const MusclePath& path,
                         SkeletonWorkspace<double>& ws, const Eigen::VectorXd& q, double width) {
  forwardKinematics<double>(model, ws, q);
  const int n = path.numPoints();
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) {
    const MusclePath::Point& P = path.point(i);
    const Eigen::Vector3d p = path.pointPosition<double>(ws, i, q);
    if (!P.conditional) {
      pts.push_back(p);
      continue;
    }
    const double a = switchWeight(q(P.coordinate), P.range_min, P.range_max, width);
    if (a == 0.0) continue;
    if (a == 1.0) {
      pts.push_back(p);
      continue;
    }
    // foot of p on the segment from the previous point to the next fixed (non-conditional) one
    int k = i + 1;
    while (k < n && path.point(k).conditional) ++k;
    const Eigen::Vector3d a0 = pts.back(), a1 = path.pointPosition<double>(ws, k, q);
    const Eigen::Vector3d d = a1 - a0;
    const double t = d.squaredNorm() > 0.0 ? std::clamp((p - a0).dot(d) / d.squaredNorm(), 0.0, 1.0)
                                           : 0.0;
    const Eigen::Vector3d foot = a0 + t * d;
    pts.push_back(foot + a * (p - foot));
  }
  double L = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) L += (pts[i] - pts[i - 1]).norm();
  return L;
}

int defaultMaxDegree(int n) {
  static constexpr int table[] = {0, 16, 14, 14, 10, 8, 7};
  if (n < 0 || n > PathSurrogate::kMaxSpanned) return 0;
  return table[n];
}

PathFitBox pathFitBox(const SkeletonModel& model, const MusclePath& path,
                      const std::vector<PathFitRange>& ranges) {
  PathFitBox box;
  const std::vector<std::string> names = model.coordinateNames();
  for (const PathFitRange& r : ranges)
    if (indexOf(names, r.coordinate) < 0)
      throw InputError("path fitting range: unknown coordinate '" + r.coordinate + "'" +
                       didYouMean(r.coordinate, names));
  for (int j : path.spannedCoordinates()) {
    const Coordinate& c = model.coordinate(j);
    double lo = c.min_value, hi = c.max_value;
    for (const PathFitRange& r : ranges)
      if (r.coordinate == c.name) {
        lo = std::max(lo, r.min);
        hi = std::min(hi, r.max);
      }
    if (!std::isfinite(lo) || !std::isfinite(hi))
      throw InputError("muscle '" + path.name() + "': coordinate '" + c.name +
                       "' has an infinite range; give a path fitting range for it");
    if (!(hi > lo))
      throw InputError("muscle '" + path.name() + "': fitting range of '" + c.name +
                       "' is empty");
    box.coordinates.push_back(j);
    box.lower.push_back(lo);
    box.upper.push_back(hi);
  }
  return box;
}

std::string pathGeometryHash(const SkeletonModel& model, const MusclePath& path,
                             const PathFitBox& box, const PathFitOptions& o) {
  Hasher h;
  h.add(std::string(kAlgorithmVersion));
  for (int i = 0; i < path.numPoints(); ++i) {
    const MusclePath::Point& p = path.point(i);
    h.add(model.body(p.body).spec.name);
    h.add(p.location);
    h.add(p.conditional ? 1 : 0);
    h.add(p.moving ? 1 : 0);
    h.add(p.coordinate >= 0 ? model.coordinate(p.coordinate).name : std::string());
    if (p.conditional) {
      h.add(p.range_min);
      h.add(p.range_max);
    }
    for (int k = 0; k < 3; ++k) {
      h.add(p.moving_component[k] ? 1 : 0);
      if (p.moving_component[k]) h.add(p.spline[k]);
    }
  }
  for (int b : path.pathBodies()) {
    const auto& B = model.body(b);
    h.add(B.spec.name);
    h.add(B.parent >= 0 ? model.body(B.parent).spec.name : std::string("ground"));
    h.add(B.joint.parent_frame.rotation);
    h.add(B.joint.parent_frame.translation);
    h.add(B.joint.child_frame.rotation);
    h.add(B.joint.child_frame.translation);
    for (const auto& c : B.joint.coordinates) h.add(c.name);
    for (const TransformAxis& a : B.joint.axes) {
      h.add(a.motion == TransformAxis::Motion::Rotation ? 1 : 0);
      h.add(a.axis);
      h.add(static_cast<int>(a.function.kind));
      h.add(a.function.slope);
      h.add(a.function.offset);
      if (a.function.kind == AxisFunction::Kind::Spline) h.add(a.function.spline);
      h.add(a.coordinate);
    }
  }
  for (std::size_t i = 0; i < box.coordinates.size(); ++i) {
    h.add(model.coordinate(box.coordinates[i]).name);
    h.add(box.lower[i]);
    h.add(box.upper[i]);
  }
  h.add(o.tolerance);
  h.add(o.target_fraction);
  h.add(o.max_degree);
  h.add(o.samples_per_term);
  h.add(o.min_fit_samples);
  h.add(o.validation_samples);
  h.add(o.test_samples);
  h.add(o.switch_blend_width);
  return h.hex();
}

PathErrorStats measurePathError(const SkeletonModel& model, const MusclePath& path,
                                const PathSurrogate& surrogate, const PathFitBox& box,
                                int samples, double blend_width, unsigned seed) {
  const int n = static_cast<int>(box.coordinates.size());
  DYNOPT_ASSERT(surrogate.numSpanned() == n, "measurePathError: surrogate / box mismatch");
  Sampler S(model, path, box, blend_width);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<std::vector<double>> xs;
  std::vector<double> x(n);
  for (int s = 0; s < samples; ++s) {
    for (int i = 0; i < n; ++i) x[i] = U(rng);
    xs.push_back(x);
  }
  for (int c = 0; c < (1 << n); ++c) {  // box corners
    for (int i = 0; i < n; ++i) x[i] = (c >> i) & 1 ? 1.0 : -1.0;
    xs.push_back(x);
  }
  for (const auto& [j, v] : path.switches()) {  // both sides of every switch inside the box
    int i = -1;
    for (int k = 0; k < n; ++k)
      if (box.coordinates[k] == j) i = k;
    if (i < 0 || !(v > box.lower[i] && v < box.upper[i])) continue;
    for (int s = 0; s < 100; ++s) {  // at the switch and at the band edges
      for (int k = 0; k < n; ++k) x[k] = U(rng);
      const double dv = (s % 4 < 2 ? 1e-9 * (1.0 + std::abs(v)) : blend_width * (1.0 + 1e-9));
      const double qv = s % 2 ? v + dv : v - dv;
      if (!(qv >= box.lower[i] && qv <= box.upper[i])) continue;
      x[i] = S.toX(i, qv);
      xs.push_back(x);
    }
  }
  PathErrorStats st;
  double sum2 = 0.0;
  int outside = 0;
  Eigen::VectorXd qs(n);
  for (const auto& xv : xs) {
    const double exact = S.exactAtX(xv.data());
    for (int i = 0; i < n; ++i) qs(i) = S.toQ(i, xv[i]);
    const double e = std::abs(surrogate.length<double>(qs) - exact);
    if (S.inBand()) {
      st.switch_max_error = std::max(st.switch_max_error, e);
      continue;
    }
    ++outside;
    sum2 += e * e;
    if (e >= st.max_error) {
      st.max_error = e;
      st.worst_q = qs;
    }
  }
  st.samples = outside;
  st.rms_error = std::sqrt(sum2 / std::max(1, outside));
  return st;
}

PathSurrogateSpec fitPathSurrogate(const SkeletonModel& model, const MusclePath& path,
                                   const PathFitOptions& o) {
  const PathFitBox box = pathFitBox(model, path, o.ranges);
  const int n = static_cast<int>(box.coordinates.size());
  if (n > PathSurrogate::kMaxSpanned)
    throw InputError("muscle '" + path.name() + "' spans " + std::to_string(n) +
                     " coordinates; path surrogates support at most " +
                     std::to_string(PathSurrogate::kMaxSpanned));
  PathSurrogateSpec spec;
  spec.muscle = path.name();
  for (int i = 0; i < n; ++i) {
    spec.coordinates.push_back(model.coordinate(box.coordinates[i]).name);
    spec.center.push_back(0.5 * (box.lower[i] + box.upper[i]));
    spec.half_width.push_back(0.5 * (box.upper[i] - box.lower[i]));
  }
  spec.geometry_hash = pathGeometryHash(model, path, box, o);

  Sampler S(model, path, box, o.switch_blend_width);
  if (n == 0) {  // the path does not depend on any coordinate: a constant
    double x = 0.0;
    spec.degree = 0;
    spec.coefficients = {S.lengthAtX(&x)};
    spec.test_samples = 1;
    return spec;
  }
  const int dmax = std::min(o.max_degree > 0 ? o.max_degree : defaultMaxDegree(n),
                            PathSurrogate::kMaxDegree);
  const std::vector<std::uint8_t> exps = polynomialExponents(n, dmax);
  const int mmax = numPolynomialTerms(n, dmax);
  const int nfit = std::max(o.min_fit_samples, static_cast<int>(o.samples_per_term * mmax));

  // fit sample: Halton points with Chebyshev density; validation: shifted Halton, uniform
  Eigen::MatrixXd A(nfit, mmax);
  Eigen::VectorXd y(nfit);
  double u[PathSurrogate::kMaxSpanned], x[PathSurrogate::kMaxSpanned];
  for (int s = 0; s < nfit; ++s) {
    halton(static_cast<std::uint64_t>(s) + 17, n, u);
    for (int i = 0; i < n; ++i) x[i] = -std::cos(M_PI * u[i]);
    y(s) = S.lengthAtX(x);
    basisRow(x, n, dmax, exps, A, s);
  }
  const int nval = o.validation_samples;
  Eigen::MatrixXd V(nval, mmax);
  Eigen::VectorXd yv(nval);
  for (int s = 0; s < nval; ++s) {
    halton(static_cast<std::uint64_t>(s) + 1000003, n, u);
    for (int i = 0; i < n; ++i) x[i] = 2.0 * u[i] - 1.0;
    yv(s) = S.lengthAtX(x);
    basisRow(x, n, dmax, exps, V, s);
  }

  PathSurrogateSpec best;
  double best_err = std::numeric_limits<double>::infinity();
  bool accepted = false;
  for (int d = 1; d <= dmax && !accepted; ++d) {
    const int m = numPolynomialTerms(n, d);
    Eigen::MatrixXd G = A.leftCols(m).transpose() * A.leftCols(m);
    const Eigen::VectorXd b = A.leftCols(m).transpose() * y;
    G.diagonal().array() += 1e-13 * G.trace() / m;
    const Eigen::VectorXd c = G.llt().solve(b);
    const double val_err = (V.leftCols(m) * c - yv).cwiseAbs().maxCoeff();
    PathSurrogateSpec cand = spec;
    cand.degree = d;
    cand.coefficients.assign(c.data(), c.data() + m);
    if (val_err <= o.target_fraction * o.tolerance || d == dmax) {
      const PathSurrogate sur(cand, box.coordinates);
      const PathErrorStats st =
          measurePathError(model, path, sur, box, o.test_samples, o.switch_blend_width);
      cand.max_error = st.max_error;
      cand.rms_error = st.rms_error;
      cand.switch_max_error = st.switch_max_error;
      cand.test_samples = st.samples;
      if (st.max_error <= o.tolerance) accepted = true;
      if (accepted || st.max_error < best_err) {
        best = cand;
        best_err = st.max_error;
      }
    }
  }
  return best;
}

}  // namespace dynopt::bodies
