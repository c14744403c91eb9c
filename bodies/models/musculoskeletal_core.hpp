#pragma once
/// \file musculoskeletal_core.hpp
/// Internal to the musculoskeletal plant (musculoskeletal_*.cpp): `MusculoskeletalPlant::Core`,
/// the model data and variable layout shared by the plant's point functions, its templated
/// pieces of the dynamics, and the two derivative helpers every function uses:
///  - `seedChunk`: seeding of one chunk of forward AD (kChunk directions) over n inputs;
///  - `MusclePathJet`: one muscle's path at (q, v) with the gradient g and Hessian H that
///    chain a function of the muscle's local inputs (..., l, dl/dt) to (q_s, v_s):
///    \f$\partial l/\partial q_s = g\f$, \f$\partial \dot l/\partial q_s = H v_s\f$,
///    \f$\partial \dot l/\partial v_s = g\f$.
///
/// Point input layout w = [t, x, u] with x = [q, v, a, ft (elastic tendons only)] and
/// u = [e, tau reserves, qdd (implicit form only)]: the index functions iq ... iqdd below.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "bodies/contact/ground_contact.hpp"
#include "bodies/metabolics/bhargava2004_metabolics.hpp"
#include "bodies/metabolics/umberger2003_metabolics.hpp"
#include "bodies/models/musculoskeletal_plant.hpp"
#include "bodies/paths/path_surrogate.hpp"
#include "bodies/skeleton/skeleton_algorithms.hpp"

namespace dynopt::bodies {

namespace detail {

/// Derivative direction k of d (0 when d carries no derivatives).
inline double der(const Dual& d, int k) {
  return d.derivatives().size() ? d.derivatives()(k) : 0.0;
}

/// Seeds chunk `cst` of forward AD over n inputs: `dual(i) = Dual(value(i))` for every input,
/// with derivative direction i - cst set to 1 for the chunk's inputs cst <= i < cst + kChunk
/// (all other derivatives 0). Returns the number of directions of the chunk,
/// min(kChunk, n - cst). `value(i)` gives the double, `dual(i)` the Dual& to seed.
template <class Value, class Target>
int seedChunk(int n, int cst, Value&& value, Target&& dual) {
  for (int i = 0; i < n; ++i) {
    Dual& x = dual(i);
    x = Dual(value(i));
    if (i >= cst && i < cst + kChunk) x.derivatives()(i - cst) = 1.0;
  }
  return std::min(kChunk, n - cst);
}
/// The same over arrays: x[i] = Dual(v[i]).
inline int seedChunk(const double* v, int n, int cst, Dual* x) {
  return seedChunk(n, cst, [&](int i) { return v[i]; }, [&](int i) -> Dual& { return x[i]; });
}

/// Most coordinates one muscle path may span (the plant checks it).
inline constexpr int kMaxSpan = 16;

/// One muscle's path at (q, v) with its derivatives: length L (m), lengthening speed
/// \f$\dot L = g \cdot v_s\f$ (m/s), gradient g = dL/dq_s, Hessian H (row-major k x k) and
/// H v_s, over the k spanned coordinates (local order).
struct MusclePathJet {
  int k = 0;
  double L = 0.0, Ldot = 0.0;
  double g[kMaxSpan], H[kMaxSpan * kMaxSpan], Hv[kMaxSpan];
  /// Chain rule of f(..., L, Ldot): df/dq_s[j] from the partials f_L, f_Ld.
  double dq(int j, double f_L, double f_Ld) const { return f_L * g[j] + f_Ld * Hv[j]; }
  /// Chain rule of f(..., L, Ldot): df/dv_s[j].
  double dv(int j, double f_Ld) const { return f_Ld * g[j]; }
};

}  // namespace detail

// ------------------------------------------------------------------------------------------
// Core: model data, layout and the templated pieces of the dynamics
// ------------------------------------------------------------------------------------------
struct MusculoskeletalPlant::Core {
  SkeletonModel skel;
  int nq = 0, nm = 0, nc = 0, nr = 0;
  bool implicit = false;
  double residual_scale = 1.0;  ///< implicit residual rows divided by this (N m or N)
  std::vector<std::string> coord_names, muscle_names, body_names;
  std::vector<HillMuscle> muscles;
  std::vector<MusclePathPtr> paths;
  std::vector<GroundContact> contacts;
  std::vector<int> contact_body;
  std::vector<Eigen::Vector3d> contact_loc;
  std::vector<std::string> groups;  // contact groups (right, left, or body names)
  std::vector<int> contact_group;
  std::vector<int> reserve_coord;
  double reserve_scale = 1.0;
  std::vector<std::string> marker_names;
  std::vector<std::string> contact_names;
  std::vector<int> marker_body;
  std::vector<Eigen::Vector3d> marker_loc;
  struct Limit {
    int coord;
    CoordinateLimitSpec s;
  };
  std::vector<Limit> limits;
  std::vector<MetabolicMuscleParameters> met;
  bool umberger = false;
  Bhargava2004Metabolics bhargava;
  Umberger2003Metabolics umberger_model;
  double basal = 0.0;  // W
  /// Offset of muscle m's tendon-rate row in DynWs::muscle_jac (2 + 2 k values; none for a
  /// rigid tendon: muscle_row[m + 1] == muscle_row[m]).
  std::vector<int> muscle_row;
  std::vector<char> rigid;   // per muscle: rigid tendon (no ft/ state)
  std::vector<int> ft_slot;  // per muscle: index among the tendon-force states, -1 if rigid
  int ne = 0;                // number of tendon-force states (elastic tendons)
  /// Muscles whose paths are polynomial surrogates over the same coordinates and box: the
  /// value path evaluates each group with one set of Chebyshev tables
  /// (PathSurrogate::lengthDerivativesShared; same values as one by one).
  struct PathGroup {
    std::vector<int> muscles;
    std::vector<const PathSurrogate*> surrogates;
  };
  std::vector<PathGroup> path_groups;
  std::vector<char> in_path_group;  // per muscle

  int nx() const { return 2 * nq + nm + ne; }
  int nu() const { return nm + nr + (implicit ? nq : 0); }
  int nw() const { return 1 + nx() + nu(); }
  int iq(int i) const { return 1 + i; }
  int iv(int i) const { return 1 + nq + i; }
  int ia(int m) const { return 1 + 2 * nq + m; }
  int ift(int m) const { return 1 + 2 * nq + nm + ft_slot[m]; }  // elastic tendons only
  /// The variable the muscle's tendon force depends on besides (q, v): F~T, or a (rigid).
  int fcol(int m) const { return rigid[m] ? ia(m) : ift(m); }
  int ie(int m) const { return 1 + nx() + m; }
  int ir(int k) const { return 1 + nx() + nm + k; }
  int iqdd(int i) const { return 1 + nx() + nm + nr + i; }

  /// dF~T/dt (1/s) of muscle m and its derivatives d/d(a, F~T, l^MT, v^MT) (into d[0..3]), by
  /// forward AD over those four inputs.
  double muscleRateDerivatives(int m, double a, double ft, double L, double Ldot,
                               double* d) const {
    const double in[4] = {a, ft, L, Ldot};
    double r = 0.0;
    Dual x[4];
    for (int cst = 0; cst < 4; cst += kChunk) {
      const int nd = detail::seedChunk(in, 4, cst, x);
      const Dual f = muscles[m].calcNormTendonForceDerivative(x[0], x[1], x[2], x[3]);
      r = f.value();
      for (int i = 0; i < nd; ++i) d[cst + i] = f.derivatives()(i);
    }
    return r;
  }

  /// Rigid tendon: F^T (N) of muscle m and its derivatives d/d(a, l^MT, v^MT) (into d[0..2]).
  double rigidForceDerivatives(int m, double a, double L, double Ldot, double* d) const {
    static_assert(kChunk >= 3);
    const double in[3] = {a, L, Ldot};
    Dual x[3];
    detail::seedChunk(in, 3, 0, x);
    const Dual f = muscles[m].calcRigidTendonForce(x[0], x[1], x[2]);
    for (int i = 0; i < 3; ++i) d[i] = f.derivatives()(i);
    return f.value();
  }

  /// Passive joint moments (N m) added to tau.
  template <class T>
  void addPassive(const T* w, T* tau) const {
    using std::exp;
    for (const auto& l : limits) {
      const T& q = w[iq(l.coord)];
      const T& v = w[iv(l.coord)];
      T t = -l.s.stiffness * (q - l.s.rest) - l.s.damping * v;
      if (l.s.limit_stiffness > 0.0)
        t += l.s.limit_stiffness * (exp((l.s.limit_lower - q) / l.s.limit_scale) -
                                    exp((q - l.s.limit_upper) / l.s.limit_scale));
      tau[l.coord] += t;
    }
  }

  /// Muscle m at path length L (m) with gradient g (spanned coordinates, local order) and
  /// spanned speeds vs, in double: adds r F^T = -g F^T to tau (all coordinates) and returns
  /// dF~T/dt (1/s; 0 for a rigid tendon, whose `ft` is not used).
  double addMuscleForce(int m, double a, double ft, double L, const double* g, const double* vs,
                        double* tau) const {
    const auto& sp = paths[m]->spannedCoordinates();
    const int k = static_cast<int>(sp.size());
    double Ldot = 0.0;
    for (int j = 0; j < k; ++j) Ldot += g[j] * vs[j];
    if (rigid[m]) {
      const double F = muscles[m].calcRigidTendonForce(a, L, Ldot);
      for (int j = 0; j < k; ++j) tau[sp[j]] += -g[j] * F;
      return 0.0;
    }
    const double F0 = muscles[m].parameters().max_isometric_force;
    for (int j = 0; j < k; ++j) tau[sp[j]] += -g[j] * (F0 * ft);
    return muscles[m].calcNormTendonForceDerivative(a, ft, L, Ldot);
  }

  /// Muscle m's path at the point input w, with gradient and Hessian (see MusclePathJet).
  void pathJet(int m, const double* w, detail::MusclePathJet& p) const {
    const auto& sp = paths[m]->spannedCoordinates();
    const int k = p.k = static_cast<int>(sp.size());
    double qs[detail::kMaxSpan], vs[detail::kMaxSpan];
    for (int j = 0; j < k; ++j) {
      qs[j] = w[iq(sp[j])];
      vs[j] = w[iv(sp[j])];
    }
    paths[m]->lengthGradientHessian(qs, p.L, p.g, p.H);
    p.Ldot = 0.0;
    for (int j = 0; j < k; ++j) {
      p.Ldot += p.g[j] * vs[j];
      p.Hv[j] = 0.0;
      for (int i = 0; i < k; ++i) p.Hv[j] += p.H[j * k + i] * vs[i];
    }
  }

  /// World force (N) of contact c at the current kinematics (level 2); optionally its point.
  template <class T>
  Vector3<T> contactForce(const SkeletonWorkspace<T>& ws, int c,
                          Vector3<T>* world_point = nullptr) const {
    const Vector3<T> lp = contact_loc[c].cast<T>();
    const Vector3<T> p = pointPosition(ws, contact_body[c], InPoint<T>(lp));
    const Vector3<T> v = pointVelocity(ws, contact_body[c], InPoint<T>(lp));
    if (world_point) *world_point = p;
    return contacts[c].calcForce(p, v);
  }

  /// Contact forces at the current kinematics (level 2), added to tau as J^T F.
  template <class T>
  void addContacts(const SkeletonWorkspace<T>& ws, VectorX<T>& tau) const {
    Vector3<T> p;
    for (int c = 0; c < nc; ++c) {
      const Vector3<T> F = contactForce(ws, c, &p);
      generalizedForceFromPointForce(skel, ws, contact_body[c], InPoint<T>(p), InPoint<T>(F),
                                     OutVector<T>(tau));
    }
  }

  template <class T>
  MetabolicRates<T> metabolicRates(int m, const T& e, const T& a,
                                   const MuscleOutputs<T>& mo) const {
    const MetabolicInputs<T> in = metabolicInputs(e, a, mo);
    return umberger ? umberger_model.calcRates(met[m], in) : bhargava.calcRates(met[m], in);
  }
};

namespace detail {
using Core = MusculoskeletalPlant::Core;

/// The plant's point functions (musculoskeletal_dynamics.cpp, musculoskeletal_implicit.cpp).
PointFunctionPtr makeDynamics(std::shared_ptr<const Core> c);
PointFunctionPtr makeImplicitResidual(std::shared_ptr<const Core> c);

/// The outputs (musculoskeletal_outputs.cpp): all names the model offers with their units,
/// and the point function of a list of them (names checked by the caller).
void listOutputs(const Core& c, std::vector<std::string>& names, std::vector<std::string>& units);
PointFunctionPtr makeOutputs(std::shared_ptr<const Core> c, const std::vector<std::string>& names);
}  // namespace detail

}  // namespace dynopt::bodies
