/// \file musculoskeletal_outputs.cpp
/// The musculoskeletal plant's named outputs: a table of output kinds (`kOutputKinds`) and
/// the point function that evaluates any list of them with its exact Jacobian.
///
/// A kind has a name pattern whose placeholders range over the model ({axis} = x, y, z;
/// {group} = the contact groups and `total`; {marker}; {muscle}; {contact}; {term} = the four
/// metabolic terms; {body}, once per body named), a unit, the parts of the model it needs evaluated
/// (Part), its Jacobian columns, and its evaluation: a *kinematic* value from the skeleton's
/// kinematics at (q, v) (with the mass centre and contact forces on request), differentiated by
/// chunked AD over (q, v); a sum of *muscle* contributions, each from one muscle's Hill outputs
/// and metabolic rates, differentiated by AD over that muscle's local inputs
/// (e, a, [F~T], l, dl/dt) chained with its path (MusclePathJet); and/or a *direct* part, a
/// constant or linear in one variable. Adding an output is adding one entry (and its test):
/// outputNames(), outputUnit() and outputs() all read the table. About 610 lines in one file on
/// purpose: the table's entries call the evaluator's private helpers, and splitting them apart
/// would put the table in a header for one reader.
#include <algorithm>
#include <set>
#include <string_view>
#include <unordered_map>

#include "bodies/models/musculoskeletal_core.hpp"

namespace dynopt::bodies::detail {

namespace {

/// Parts of the model an output needs evaluated (bit flags).
enum Part : unsigned {
  kKinematics = 1u << 0,  ///< forward kinematics at (q, v)
  kCom = 1u << 1,         ///< mass centre position and velocity (with kKinematics)
  kContacts = 1u << 2,    ///< every contact's world force (with kKinematics)
  kMuscles = 1u << 3,     ///< Hill outputs of the muscles the row uses (OutputKind::uses)
  kMetabolics = 1u << 4,  ///< their metabolic rates too (with kMuscles)
};

/// Smoothing speed of com/apex_height (m/s): max(v, 0) ~ smoothMax(v, 0, eps), which exceeds
/// max(v, 0) by at most eps/2 (at v = 0), i.e. the apex by at most eps^2 / (8 g) = 1.3e-6 m.
constexpr double kApexSpeedSmoothing = 0.01;

/// Smoothing length of contact_gap (m): the soft minimum of n sphere-pair gaps lies within
/// [min - eps ln n, min], i.e. at most 2.8 mm below the exact minimum for 4 x 4 spheres.
constexpr double kGapSmoothing = 1e-3;

struct OutputKind;

/// One output resolved against the model: its kind and the values of its placeholders.
struct OutputRow {
  const OutputKind* kind = nullptr;
  int axis = 0;            ///< {axis}: 0, 1, 2 = x, y, z
  int index = -1;          ///< {group} (-1 = total), {marker}, {muscle}, {contact} or {term}
  int body[2] = {-1, -1};  ///< {body}, in the order written
};

/// What kinematic rows read (T = double, or Dual over (q, v)).
template <class T>
struct KinematicPoint {
  const Core& c;
  const SkeletonWorkspace<T>& sk;             ///< forward kinematics at (q, v)
  const Vector3<T>& com;                      ///< mass centre (m), with kCom
  const Vector3<T>& com_velocity;             ///< (m/s), with kCom
  const std::vector<Vector3<T>>& force;       ///< world force per contact (N), with kContacts
};

/// What muscle rows read (T = double, or Dual over the muscle's local inputs).
template <class T>
struct MusclePoint {
  int m;
  const MuscleOutputs<T>& mo;
  const MetabolicRates<T>* rates;  ///< with kMetabolics, else null
};

/// An evaluation `f(point, row, y)` for T = double and T = Dual, made from one captureless
/// generic lambda.
template <template <class> class Point>
struct Evaluation {
  using D = void (*)(const Point<double>&, const OutputRow&, double&);
  using A = void (*)(const Point<Dual>&, const OutputRow&, Dual&);
  D d = nullptr;
  A ad = nullptr;
  constexpr Evaluation() = default;
  template <class L>
  constexpr Evaluation(L) : d(L{}), ad(L{}) {}
  explicit operator bool() const { return d != nullptr; }
  void operator()(const Point<double>& p, const OutputRow& r, double& y) const { d(p, r, y); }
  void operator()(const Point<Dual>& p, const OutputRow& r, Dual& y) const { ad(p, r, y); }
};

/// A direct part: value at w and its slope d/dw[col] (col = -1: constant).
struct Direct {
  double value = 0.0;
  int col = -1;
  double slope = 0.0;
};

using Columns = std::set<int>;

struct OutputKind {
  std::string_view pattern;
  std::string_view unit;
  unsigned parts = 0;
  /// Jacobian columns of a row.
  void (*columns)(const Core&, const OutputRow&, Columns&) = nullptr;
  /// Whether a row is offered (null: every expansion of the pattern).
  bool (*offered)(const Core&, const OutputRow&) = nullptr;
  /// kKinematics: y = value.
  Evaluation<KinematicPoint> kinematic;
  /// kMuscles: y += contribution of each muscle m with uses(c, row, m).
  bool (*uses)(const Core&, const OutputRow&, int m) = nullptr;
  Evaluation<MusclePoint> muscle;
  /// Set before the other parts are added.
  Direct (*direct)(const Core&, const OutputRow&, const double* w) = nullptr;
};

// --- column sets -----------------------------------------------------------------------------

void positionColumns(const Core& c, const OutputRow&, Columns& s) {
  for (int j = 0; j < c.nq; ++j) s.insert(c.iq(j));
}
void stateColumns(const Core& c, const OutputRow&, Columns& s) {
  for (int j = 0; j < c.nq; ++j) s.insert(c.iq(j)), s.insert(c.iv(j));
}
/// Everything muscle m's Hill outputs and metabolic rates depend on.
void addMuscleColumns(const Core& c, int m, Columns& s) {
  s.insert(c.ie(m));
  s.insert(c.ia(m));
  if (!c.rigid[m]) s.insert(c.ift(m));
  for (int j : c.paths[m]->spannedCoordinates()) s.insert(c.iq(j)), s.insert(c.iv(j));
}
void allMuscleColumns(const Core& c, const OutputRow&, Columns& s) {
  for (int m = 0; m < c.nm; ++m) addMuscleColumns(c, m, s);
}
bool allMuscles(const Core&, const OutputRow&, int) { return true; }

// --- evaluations -----------------------------------------------------------------------------

template <class T>
void markerPosition(const KinematicPoint<T>& p, const OutputRow& r, T& y) {
  const Vector3<T> lp = p.c.marker_loc[r.index].template cast<T>();
  y = pointPosition(p.sk, p.c.marker_body[r.index], InPoint<T>(lp))[r.axis];
}
template <class T>
void markerVelocity(const KinematicPoint<T>& p, const OutputRow& r, T& y) {
  const Vector3<T> lp = p.c.marker_loc[r.index].template cast<T>();
  y = pointVelocity(p.sk, p.c.marker_body[r.index], InPoint<T>(lp))[r.axis];
}
template <class T>
void groundForce(const KinematicPoint<T>& p, const OutputRow& r, T& y) {
  T sum = T(0.0);
  for (int c = 0; c < p.c.nc; ++c)
    if (r.index < 0 || p.c.contact_group[c] == r.index) sum += p.force[c][r.axis];
  y = sum;
}
/// com/apex_height: \f$h = \hat u \cdot c + \max_\epsilon(\hat u \cdot \dot c, 0)^2 / (2|g|)\f$
/// with \f$\hat u = -g/|g|\f$ (up), the height the mass centre would reach in free flight.
template <class T>
void apexHeight(const KinematicPoint<T>& p, const OutputRow&, T& y) {
  const Eigen::Vector3d& g = p.c.skel.gravity();
  const double gn = g.norm();
  const Eigen::Vector3d up = -g / gn;
  const T h = up[0] * p.com[0] + up[1] * p.com[1] + up[2] * p.com[2];
  const T vu = up[0] * p.com_velocity[0] + up[1] * p.com_velocity[1] + up[2] * p.com_velocity[2];
  const T s = smoothMax(vu, T(0.0), kApexSpeedSmoothing);
  y = h + s * s / (2.0 * gn);
}
/// contact_clearance/C: height of contact sphere C's lowest point above its ground plane,
/// \f$p_y - r - h\f$ (m; negative = penetration), the geometric lift-off test (the contact force
/// itself is a steep function of it: a task constrains the clearance, not the force).
template <class T>
void contactClearance(const KinematicPoint<T>& p, const OutputRow& r, T& y) {
  const Vector3<T> lp = p.c.contact_loc[r.index].template cast<T>();
  const auto& cp = p.c.contacts[r.index].parameters();
  y = pointPosition(p.sk, p.c.contact_body[r.index], InPoint<T>(lp))[1] - cp.radius -
      cp.ground_height;
}
/// separation/A/B: z of body A's origin minus z of body B's origin (m, ground frame).
template <class T>
void bodySeparation(const KinematicPoint<T>& p, const OutputRow& r, T& y) {
  const Vector3<T> o = Vector3<T>::Zero();
  y = pointPosition(p.sk, r.body[0], InPoint<T>(o))[2] -
      pointPosition(p.sk, r.body[1], InPoint<T>(o))[2];
}
/// contact_gap/A/B: the mediolateral (ground z) gap between the contact spheres of body A and
/// those of body B, positive while every sphere of A lies on the +z side of every sphere of B:
/// \f[ g = -\epsilon \ln \sum_{a \in A, b \in B} \exp(-d_{ab}/\epsilon), \qquad
///     d_{ab} = (z_a - r_a) - (z_b + r_b), \f]
/// a soft minimum of the pair gaps (\f$z\f$ sphere centre, \f$r\f$ radius; \f$\epsilon\f$ =
/// kGapSmoothing), evaluated as
/// \f$d_{min} - \epsilon \ln \sum \exp(-(d_{ab} - d_{min})/\epsilon)\f$.
template <class T>
void contactGap(const KinematicPoint<T>& p, const OutputRow& r, T& y) {
  using std::exp;
  using std::log;
  const Core& c = p.c;
  const auto gap = [&](int a, int b) -> T {  // T, not an AD expression of dead temporaries
    const Vector3<T> la = c.contact_loc[a].template cast<T>();
    const Vector3<T> lb = c.contact_loc[b].template cast<T>();
    const T za = pointPosition(p.sk, c.contact_body[a], InPoint<T>(la))[2];
    const T zb = pointPosition(p.sk, c.contact_body[b], InPoint<T>(lb))[2];
    return (za - c.contacts[a].parameters().radius) - (zb + c.contacts[b].parameters().radius);
  };
  const auto pairs = [&](auto&& f) {
    for (int a = 0; a < c.nc; ++a)
      if (c.contact_body[a] == r.body[0])
        for (int b = 0; b < c.nc; ++b)
          if (c.contact_body[b] == r.body[1]) f(gap(a, b));
  };
  T dmin = T(0.0);
  bool first = true;
  pairs([&](const T& d) {
    if (first || value(d) < value(dmin)) dmin = d;
    first = false;
  });
  T sum = T(0.0);
  pairs([&](const T& d) { sum += exp(-(d - dmin) / kGapSmoothing); });
  y = dmin - kGapSmoothing * log(sum);
}
template <class T>
void metabolicTerm(const MusclePoint<T>& p, const OutputRow& r, T& y) {
  const MetabolicRates<T>& q = *p.rates;
  y += r.index == 0   ? q.activation_heat
       : r.index == 1 ? q.maintenance_heat
       : r.index == 2 ? q.shortening_heat
                      : q.mechanical_work;
}

// --- the table -------------------------------------------------------------------------------

const OutputKind kOutputKinds[] = {
    {.pattern = "com/{axis}",
     .unit = "m",
     .parts = kKinematics | kCom,
     .columns = positionColumns,
     .kinematic = [](const auto& p, const OutputRow& r, auto& y) { y = p.com[r.axis]; }},
    {.pattern = "com_velocity/{axis}",
     .unit = "m/s",
     .parts = kKinematics | kCom,
     .columns = stateColumns,
     .kinematic = [](const auto& p, const OutputRow& r, auto& y) { y = p.com_velocity[r.axis]; }},
    {.pattern = "com/apex_height",
     .unit = "m",
     .parts = kKinematics | kCom,
     .columns = stateColumns,
     .offered = [](const Core& c, const OutputRow&) { return c.skel.gravity().norm() > 0.0; },
     .kinematic = [](const auto& p, const OutputRow& r, auto& y) { apexHeight(p, r, y); }},
    {.pattern = "grf/{group}/{axis}",
     .unit = "N",
     .parts = kKinematics | kContacts,
     .columns = stateColumns,
     .kinematic = [](const auto& p, const OutputRow& r, auto& y) { groundForce(p, r, y); }},
    {.pattern = "contact_clearance/{contact}",
     .unit = "m",
     .parts = kKinematics,
     .columns = positionColumns,
     .kinematic = [](const auto& p, const OutputRow& r, auto& y) { contactClearance(p, r, y); }},
    {.pattern = "marker/{marker}/{axis}",
     .unit = "m",
     .parts = kKinematics,
     .columns = positionColumns,
     .kinematic = [](const auto& p, const OutputRow& r, auto& y) { markerPosition(p, r, y); }},
    {.pattern = "marker_velocity/{marker}/{axis}",
     .unit = "m/s",
     .parts = kKinematics,
     .columns = stateColumns,
     .kinematic = [](const auto& p, const OutputRow& r, auto& y) { markerVelocity(p, r, y); }},
    {.pattern = "separation/{body}/{body}",
     .unit = "m",
     .parts = kKinematics,
     .columns = positionColumns,
     .offered = [](const Core&, const OutputRow& r) { return r.body[0] < r.body[1]; },
     .kinematic = [](const auto& p, const OutputRow& r, auto& y) { bodySeparation(p, r, y); }},
    {.pattern = "contact_gap/{body}/{body}",
     .unit = "m",
     .parts = kKinematics,
     .columns = positionColumns,
     .offered =
         [](const Core& c, const OutputRow& r) {
           const auto has = [&](int b) {
             return std::find(c.contact_body.begin(), c.contact_body.end(), b) !=
                    c.contact_body.end();
           };
           return r.body[0] != r.body[1] && has(r.body[0]) && has(r.body[1]);
         },
     .kinematic = [](const auto& p, const OutputRow& r, auto& y) { contactGap(p, r, y); }},
    {.pattern = "metabolic_rate",
     .unit = "W",
     .parts = kMuscles | kMetabolics,
     .columns = allMuscleColumns,
     .uses = allMuscles,
     .muscle = [](const auto& p, const OutputRow&, auto& y) { y += p.rates->total; }},
    {.pattern = "metabolic_rate_with_basal",
     .unit = "W",
     .parts = kMuscles | kMetabolics,
     .columns = allMuscleColumns,
     .uses = allMuscles,
     .muscle = [](const auto& p, const OutputRow&, auto& y) { y += p.rates->total; },
     .direct = [](const Core& c, const OutputRow&, const double*) { return Direct{c.basal}; }},
    {.pattern = "metabolic/{term}",
     .unit = "W",
     .parts = kMuscles | kMetabolics,
     .columns = allMuscleColumns,
     .uses = allMuscles,
     .muscle = [](const auto& p, const OutputRow& r, auto& y) { metabolicTerm(p, r, y); }},
    // the tendon force F^T (N): F0 F~T (a state) for an elastic tendon, F^T(a, l, dl/dt) for a
    // rigid one
    {.pattern = "muscle_force/{muscle}",
     .unit = "N",
     .parts = kMuscles,
     .columns =
         [](const Core& c, const OutputRow& r, Columns& s) {
           const int m = r.index;
           if (!c.rigid[m]) return void(s.insert(c.ift(m)));
           s.insert(c.ia(m));
           for (int j : c.paths[m]->spannedCoordinates()) s.insert(c.iq(j)), s.insert(c.iv(j));
         },
     .uses = [](const Core& c, const OutputRow& r, int m) { return m == r.index && c.rigid[m]; },
     .muscle = [](const auto& p, const OutputRow&, auto& y) { y += p.mo.tendon_force; },
     .direct =
         [](const Core& c, const OutputRow& r, const double* w) {
           const int m = r.index;
           if (c.rigid[m]) return Direct{};
           const double F0 = c.muscles[m].parameters().max_isometric_force;
           return Direct{F0 * w[c.ift(m)], c.ift(m), F0};
         }},
    {.pattern = "metabolic_rate/{muscle}",
     .unit = "W",
     .parts = kMuscles | kMetabolics,
     .columns = [](const Core& c, const OutputRow& r,
                   Columns& s) { addMuscleColumns(c, r.index, s); },
     .uses = [](const Core&, const OutputRow& r, int m) { return m == r.index; },
     .muscle = [](const auto& p, const OutputRow&, auto& y) { y += p.rates->total; }},
};

// --- names -----------------------------------------------------------------------------------

const char* const kAxes[] = {"x", "y", "z"};
const char* const kTerms[] = {"activation_heat", "maintenance_heat", "shortening_heat",
                              "mechanical_work"};

/// Calls f(name, row) for every offered expansion of the kind's pattern, placeholders varied
/// in the order written (the first outermost).
template <class F>
void expand(const Core& c, const OutputKind& kind, F&& f) {
  const std::string_view pat = kind.pattern;
  auto rec = [&](auto& self, size_t pos, std::string name, OutputRow row, int nbody) -> void {
    const size_t open = pat.find('{', pos);
    if (open == std::string_view::npos) {
      name += pat.substr(pos);
      if (!kind.offered || kind.offered(c, row)) f(name, row);
      return;
    }
    const size_t close = pat.find('}', open);
    name += pat.substr(pos, open - pos);
    const std::string_view ph = pat.substr(open + 1, close - open - 1);
    auto each = [&](const auto& values, auto set) {
      int i = 0;
      for (const auto& v : values) {
        OutputRow r = row;
        set(r, i++);
        self(self, close + 1, name + v, r, nbody + (ph == "body"));
      }
    };
    if (ph == "axis") each(kAxes, [](OutputRow& r, int i) { r.axis = i; });
    else if (ph == "term") each(kTerms, [](OutputRow& r, int i) { r.index = i; });
    else if (ph == "marker") each(c.marker_names, [](OutputRow& r, int i) { r.index = i; });
    else if (ph == "muscle") each(c.muscle_names, [](OutputRow& r, int i) { r.index = i; });
    else if (ph == "contact") each(c.contact_names, [](OutputRow& r, int i) { r.index = i; });
    else if (ph == "body") each(c.body_names, [&](OutputRow& r, int i) { r.body[nbody] = i; });
    else if (ph == "group") {
      std::vector<std::string> g = c.groups;
      g.push_back("total");  // index -1
      const int ng = static_cast<int>(c.groups.size());
      each(g, [&](OutputRow& r, int i) { r.index = i < ng ? i : -1; });
    } else {
      throw InternalError("output pattern '" + std::string(pat) + "': unknown placeholder");
    }
  };
  OutputRow row;
  row.kind = &kind;
  rec(rec, 0, std::string(), row, 0);
}

/// Every offered output of the model, in table order.
template <class F>
void forEachOutput(const Core& c, F&& f) {
  for (const auto& kind : kOutputKinds) expand(c, kind, f);
}

// --- the point function ----------------------------------------------------------------------

class Outputs final : public PointFunction {
 public:
  Outputs(std::shared_ptr<const Core> c, std::vector<OutputRow> rows, std::string name)
      : PointFunction(std::move(name), c->nw(), static_cast<int>(rows.size())),
        c_(std::move(c)),
        rows_(std::move(rows)) {
    const Core& k = *c_;
    const int nw = numInputs();
    SparsityPattern p;
    slot_.assign(rows_.size() * static_cast<size_t>(nw), -1);
    muscle_rows_.resize(k.nm);
    metabolics_.assign(k.nm, 0);
    for (size_t r = 0; r < rows_.size(); ++r) {
      const OutputRow& row = rows_[r];
      const OutputKind& kind = *row.kind;
      Columns cols;
      kind.columns(k, row, cols);
      for (int col : cols) {
        slot_[r * nw + col] = static_cast<int>(p.size());
        p.emplace_back(static_cast<int>(r), col);
        kin_velocity_ = kin_velocity_ || ((kind.parts & kKinematics) && col >= k.iv(0) &&
                                          col < k.iv(0) + k.nq);
      }
      parts_ |= kind.parts;
      if (kind.parts & kKinematics) kin_rows_.push_back(static_cast<int>(r));
      if (kind.direct) direct_rows_.push_back(static_cast<int>(r));
      if (kind.parts & kMuscles)
        for (int m = 0; m < k.nm; ++m)
          if (kind.uses(k, row, m)) {
            muscle_rows_[m].push_back(static_cast<int>(r));
            if (kind.parts & kMetabolics) metabolics_[m] = 1;
          }
    }
    setJacobianSparsity(std::move(p));
  }

  struct Ws final : FunctionWorkspace {
    Ws(const Core& c, size_t rows)
        : sk(c.skel), skd(c.skel), q(c.nq), v(c.nq), qd(c.nq), vd(c.nq), force(c.nc),
          force_d(c.nc), yd(rows), local(5 * rows) {}
    SkeletonWorkspace<double> sk;
    SkeletonWorkspace<Dual> skd;
    VectorX<double> q, v;
    VectorX<Dual> qd, vd;
    std::vector<Vector3<double>> force;
    std::vector<Vector3<Dual>> force_d;
    std::vector<Dual> yd;       // kinematic rows in Dual
    std::vector<double> local;  // d(row)/d(muscle's local input i) at [5 t + i], t-th row of m
  };
  std::unique_ptr<FunctionWorkspace> createWorkspace() const override {
    return std::make_unique<Ws>(*c_, rows_.size());
  }

 private:
  /// Kinematics at (q, v) (T = double or Dual) and the kinematic rows into y.
  template <class T>
  void kinematicRows(SkeletonWorkspace<T>& sk, const VectorX<T>& q, const VectorX<T>& v,
                     std::vector<Vector3<T>>& force, T* y) const {
    const Core& k = *c_;
    forwardKinematics(k.skel, sk, InVector<T>(q), InVector<T>(v));
    if (parts_ & kContacts)
      for (int c = 0; c < k.nc; ++c) force[c] = k.contactForce(sk, c);
    Vector3<T> com, comv;
    if (parts_ & kCom) {
      com = centerOfMassPosition(k.skel, sk);
      comv = centerOfMassVelocity(k.skel, sk);
    }
    const KinematicPoint<T> pt{k, sk, com, comv, force};
    for (int r : kin_rows_) rows_[r].kind->kinematic(pt, rows_[r], y[r]);
  }

  /// Hill outputs (and metabolic rates if a row needs them) of muscle m from its local inputs,
  /// and its rows' contributions added into y (indexed by row).
  template <class T, class Y>
  void muscleRows(int m, const T& e, const T& a, const T& ft, const T& L, const T& Ldot,
                  Y&& y) const {
    const Core& k = *c_;
    const MuscleOutputs<T> mo =
        k.rigid[m] ? k.muscles[m].calcRigid(a, L, Ldot) : k.muscles[m].calcExplicit(a, ft, L, Ldot);
    if (metabolics_[m]) {
      const MetabolicRates<T> rates = k.metabolicRates(m, e, a, mo);
      const MusclePoint<T> pt{m, mo, &rates};
      for (size_t t = 0; t < muscle_rows_[m].size(); ++t)
        rows_[muscle_rows_[m][t]].kind->muscle(pt, rows_[muscle_rows_[m][t]], y(t));
    } else {
      const MusclePoint<T> pt{m, mo, nullptr};
      for (size_t t = 0; t < muscle_rows_[m].size(); ++t)
        rows_[muscle_rows_[m][t]].kind->muscle(pt, rows_[muscle_rows_[m][t]], y(t));
    }
  }

  /// The direct parts, zero elsewhere.
  void directRows(const double* w, double* y) const {
    std::fill(y, y + rows_.size(), 0.0);
    for (int r : direct_rows_) y[r] = rows_[r].kind->direct(*c_, rows_[r], w).value;
  }

  void doEval(FunctionWorkspace* b, const double* w, double* y) const override {
    auto& ws = static_cast<Ws&>(*b);
    const Core& k = *c_;
    directRows(w, y);
    if (parts_ & kKinematics) {
      for (int j = 0; j < k.nq; ++j) ws.q[j] = w[k.iq(j)], ws.v[j] = w[k.iv(j)];
      kinematicRows(ws.sk, ws.q, ws.v, ws.force, y);
    }
    double qs[kMaxSpan], g[kMaxSpan];
    for (int m = 0; m < k.nm; ++m) {
      if (muscle_rows_[m].empty()) continue;
      const auto& sp = k.paths[m]->spannedCoordinates();
      for (size_t j = 0; j < sp.size(); ++j) qs[j] = w[k.iq(sp[j])];
      double L, Ldot = 0.0;
      k.paths[m]->lengthAndGradient(qs, L, g);
      for (size_t j = 0; j < sp.size(); ++j) Ldot += g[j] * w[k.iv(sp[j])];
      muscleRows(m, w[k.ie(m)], w[k.ia(m)], k.rigid[m] ? 0.0 : w[k.ift(m)], L, Ldot,
                 [&](size_t t) -> double& { return y[muscle_rows_[m][t]]; });
    }
  }

  void doEvalJacobian(FunctionWorkspace* b, const double* w, double* y,
                      double* jac) const override {
    auto& ws = static_cast<Ws&>(*b);
    const Core& k = *c_;
    const int nw = numInputs();
    std::fill(jac, jac + jacobianSparsity().size(), 0.0);
    // adds (sets) d(row r)/d(w[col]) where the pattern has it
    auto add = [&](int r, int col, double d) {
      const int s = slot_[static_cast<size_t>(r) * nw + col];
      if (s >= 0) jac[s] += d;
    };
    directRows(w, y);
    for (int r : direct_rows_) {
      const Direct d = rows_[r].kind->direct(k, rows_[r], w);
      if (d.col >= 0) add(r, d.col, d.slope);
    }
    if (parts_ & kKinematics) {
      // values in double (as doEval), derivatives by chunks of AD over (q, v) (over q alone
      // when no kinematic row depends on v)
      for (int j = 0; j < k.nq; ++j) ws.q[j] = w[k.iq(j)], ws.v[j] = w[k.iv(j)];
      kinematicRows(ws.sk, ws.q, ws.v, ws.force, y);
      const int nq = k.nq, ndir = kin_velocity_ ? 2 * nq : nq;
      for (int cst = 0; cst < ndir; cst += kChunk) {
        const int nd = seedChunk(
            2 * nq, cst, [&](int i) { return i < nq ? ws.q[i] : ws.v[i - nq]; },
            [&](int i) -> Dual& { return i < nq ? ws.qd[i] : ws.vd[i - nq]; });
        kinematicRows(ws.skd, ws.qd, ws.vd, ws.force_d, ws.yd.data());
        for (int r : kin_rows_)
          for (int d = 0; d < nd; ++d) {
            const int i = cst + d;
            add(r, i < nq ? k.iq(i) : k.iv(i - nq), der(ws.yd[r], d));
          }
      }
    }
    // muscles: AD over the local inputs (e, a, [F~T], l, dl/dt) (a rigid tendon has no F~T),
    // chained with the path (MusclePathJet); the rows' values come with their derivatives
    MusclePathJet p;
    Dual in[5], yr;
    for (int m = 0; m < k.nm; ++m) {
      const auto& rows = muscle_rows_[m];
      if (rows.empty()) continue;
      const auto& sp = k.paths[m]->spannedCoordinates();
      k.pathJet(m, w, p);
      const bool rig = k.rigid[m] != 0;
      const double x[5] = {w[k.ie(m)], w[k.ia(m)], rig ? p.L : w[k.ift(m)], rig ? p.Ldot : p.L,
                           p.Ldot};
      const int n = rig ? 4 : 5;
      for (int cst = 0; cst < n; cst += kChunk) {
        const int nd = seedChunk(x, n, cst, in);
        muscleRows(m, in[0], in[1], rig ? Dual(0.0) : in[2], in[n - 2], in[n - 1],
                   [&](size_t t) -> Dual& { return ws.yd[t] = Dual(0.0); });
        for (size_t t = 0; t < rows.size(); ++t) {
          if (cst == 0) y[rows[t]] += ws.yd[t].value();
          for (int d = 0; d < nd; ++d) ws.local[5 * t + cst + d] = der(ws.yd[t], d);
        }
      }
      const int iL = n - 2, iLd = n - 1;
      for (size_t t = 0; t < rows.size(); ++t) {
        const double* dy = ws.local.data() + 5 * t;
        const int r = rows[t];
        add(r, k.ie(m), dy[0]);
        add(r, k.ia(m), dy[1]);
        if (!rig) add(r, k.ift(m), dy[2]);
        for (int j = 0; j < p.k; ++j) {
          add(r, k.iq(sp[j]), p.dq(j, dy[iL], dy[iLd]));
          add(r, k.iv(sp[j]), p.dv(j, dy[iLd]));
        }
      }
    }
  }

  std::shared_ptr<const Core> c_;
  std::vector<OutputRow> rows_;
  std::vector<int> slot_;  ///< Jacobian entry of (row, input), -1 outside the pattern
  unsigned parts_ = 0;     ///< union of the rows' parts
  bool kin_velocity_ = false;
  std::vector<int> kin_rows_, direct_rows_;
  std::vector<std::vector<int>> muscle_rows_;  ///< per muscle: the rows it contributes to
  std::vector<char> metabolics_;               ///< per muscle: a row needs its metabolic rates
};

}  // namespace

void listOutputs(const Core& c, std::vector<std::string>& names, std::vector<std::string>& units) {
  forEachOutput(c, [&](const std::string& n, const OutputRow& r) {
    names.push_back(n);
    units.emplace_back(r.kind->unit);
  });
}

PointFunctionPtr makeOutputs(std::shared_ptr<const Core> c, const std::vector<std::string>& names) {
  std::unordered_map<std::string, OutputRow> all;
  forEachOutput(*c, [&](const std::string& n, const OutputRow& r) { all.emplace(n, r); });
  std::vector<OutputRow> rows;
  for (const auto& n : names) {
    const auto it = all.find(n);
    if (it == all.end()) throw InternalError("musculoskeletal plant: no output '" + n + "'");
    rows.push_back(it->second);
  }
  std::string fname = names.size() == 1 ? names[0] : "outputs";
  return std::make_shared<Outputs>(std::move(c), std::move(rows), std::move(fname));
}

}  // namespace dynopt::bodies::detail
