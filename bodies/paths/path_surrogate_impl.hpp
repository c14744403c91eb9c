#pragma once
/// \file path_surrogate_impl.hpp
/// Template bodies of path_surrogate.hpp; included only by path_surrogate.cpp.
#include <type_traits>

#include "bodies/paths/path_surrogate.hpp"
#include "engine/core/error.hpp"

namespace dynopt::bodies {

template <class T>
void PathSurrogate::calc(const T* q_s, const T* qd_s, T* length, T* speed,
                         T* moment_arms) const {
  DYNOPT_ASSERT(speed == nullptr || qd_s != nullptr, "PathSurrogate::calc: speed needs qd_s");
  const int ns = numSpanned();
  const bool want_grad = speed != nullptr || moment_arms != nullptr;
  if constexpr (std::is_same_v<T, double>) {
    double L, g[kMaxSpanned];
    lengthDerivatives(q_s, L, want_grad ? g : nullptr, nullptr);
    if (length) *length = L;
    if (moment_arms)
      for (int i = 0; i < ns; ++i) moment_arms[i] = -g[i];
    if (speed) {
      double s = 0.0;
      for (int i = 0; i < ns; ++i) s += g[i] * qd_s[i];
      *speed = s;
    }
  } else if constexpr (std::is_same_v<T, Dual>) {
    // chain rule through the double evaluation: dL = g . dq, dg = H dq
    double qv[kMaxSpanned], L, g[kMaxSpanned], H[kMaxSpanned * kMaxSpanned];
    for (int i = 0; i < ns; ++i) qv[i] = q_s[i].value();
    lengthDerivatives(qv, L, g, want_grad ? H : nullptr);
    if (length) {
      Dual l(L);
      for (int i = 0; i < ns; ++i) l.derivatives() += g[i] * q_s[i].derivatives();
      *length = l;
    }
    if (!want_grad) return;
    Dual gd[kMaxSpanned];
    for (int i = 0; i < ns; ++i) {
      gd[i] = Dual(g[i]);
      for (int j = 0; j < ns; ++j) gd[i].derivatives() += H[i * ns + j] * q_s[j].derivatives();
    }
    if (moment_arms)
      for (int i = 0; i < ns; ++i) moment_arms[i] = -gd[i];
    if (speed) {
      Dual s(0.0);
      for (int i = 0; i < ns; ++i) s += gd[i] * qd_s[i];
      *speed = s;
    }
  } else {
    calcTerms<T>(q_s, qd_s, length, speed, moment_arms);
  }
}

template <class T>
void PathSurrogate::calcTerms(const T* q_s, const T* qd_s, T* length, T* speed,
                              T* moment_arms) const {
  const int ns = numSpanned();
  const int d = spec_.degree;
  const bool want_grad = speed != nullptr || moment_arms != nullptr;
  // Chebyshev values and x-derivatives per variable (stack scratch, no heap)
  T tv[kMaxSpanned][kMaxDegree + 1];
  T td[kMaxSpanned][kMaxDegree + 1];
  for (int i = 0; i < ns; ++i) {
    const T x = (q_s[i] - spec_.center[i]) * (1.0 / spec_.half_width[i]);
    tv[i][0] = T(1.0);
    td[i][0] = T(0.0);
    if (d >= 1) {
      tv[i][1] = x;
      td[i][1] = T(1.0);
    }
    for (int k = 1; k < d; ++k) {
      tv[i][k + 1] = 2.0 * (x * tv[i][k]) - tv[i][k - 1];
      if (want_grad) td[i][k + 1] = 2.0 * tv[i][k] + 2.0 * (x * td[i][k]) - td[i][k - 1];
    }
  }
  T L(0.0);
  T g[kMaxSpanned];
  for (int i = 0; i < ns; ++i) g[i] = T(0.0);
  T pre[kMaxSpanned + 1];
  T suf[kMaxSpanned + 1];
  const std::uint8_t* e = exponents_.data();
  for (int t = 0; t < num_terms_; ++t, e += ns) {
    const double a = spec_.coefficients[t];
    if (a == 0.0) continue;
    if (!want_grad) {
      T p(a);
      for (int i = 0; i < ns; ++i)
        if (e[i]) p = p * tv[i][e[i]];
      L += p;
      continue;
    }
    pre[0] = T(a);
    for (int i = 0; i < ns; ++i) pre[i + 1] = e[i] ? pre[i] * tv[i][e[i]] : pre[i];
    L += pre[ns];
    suf[ns] = T(1.0);
    for (int i = ns - 1; i >= 0; --i) suf[i] = e[i] ? suf[i + 1] * tv[i][e[i]] : suf[i + 1];
    for (int i = 0; i < ns; ++i)
      if (e[i]) g[i] += pre[i] * td[i][e[i]] * suf[i + 1];
  }
  if (length) *length = L;
  if (want_grad) {
    for (int i = 0; i < ns; ++i) g[i] = g[i] * (1.0 / spec_.half_width[i]);  // d/dq = d/dx / h
    if (moment_arms)
      for (int i = 0; i < ns; ++i) moment_arms[i] = -g[i];
    if (speed) {
      DYNOPT_ASSERT(qd_s != nullptr, "PathSurrogate::calc: speed needs qd_s");
      T s(0.0);
      for (int i = 0; i < ns; ++i) s += g[i] * qd_s[i];
      *speed = s;
    }
  }
}

template <class T>
T PathSurrogate::length(const VectorX<T>& q_s) const {
  DYNOPT_ASSERT(q_s.size() == numSpanned(), "PathSurrogate::length: q_s size");
  T L;
  calc<T>(q_s.data(), nullptr, &L, nullptr, nullptr);
  return L;
}

template <class T>
T PathSurrogate::lengtheningSpeed(const VectorX<T>& q_s, const VectorX<T>& qd_s) const {
  DYNOPT_ASSERT(q_s.size() == numSpanned() && qd_s.size() == numSpanned(),
                "PathSurrogate::lengtheningSpeed: sizes");
  T s;
  calc<T>(q_s.data(), qd_s.data(), nullptr, &s, nullptr);
  return s;
}

template <class T>
void PathSurrogate::momentArms(const VectorX<T>& q_s, VectorX<T>& r) const {
  DYNOPT_ASSERT(q_s.size() == numSpanned(), "PathSurrogate::momentArms: q_s size");
  r.resize(numSpanned());
  calc<T>(q_s.data(), nullptr, nullptr, nullptr, r.data());
}

}  // namespace dynopt::bodies
