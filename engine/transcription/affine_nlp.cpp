#include "engine/transcription/affine_nlp.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "engine/core/timer.hpp"

namespace dynopt {

namespace {
/// Turns a recorded list of (row, col) contributions into a unique structure and a slot per
/// contribution (contribution order is the order of the value pass).
void buildSlots(const std::vector<std::pair<int, int>>& contrib, SparsityPattern& structure,
                std::vector<int>& slot) {
  std::vector<int> order(contrib.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return contrib[a] < contrib[b]; });
  structure.clear();
  slot.assign(contrib.size(), -1);
  for (size_t k = 0; k < order.size(); ++k) {
    const auto& rc = contrib[order[k]];
    if (structure.empty() || structure.back() != rc) structure.push_back(rc);
    slot[order[k]] = static_cast<int>(structure.size()) - 1;
  }
}
}  // namespace

AffineNlp::AffRef AffineNlp::store(const Affine& a) {
  AffRef r;
  r.c = a.c;
  r.begin = static_cast<int>(aff_col_.size());
  // merge duplicate columns so structures stay minimal
  std::vector<std::pair<int, double>> terms = a.a;
  std::sort(terms.begin(), terms.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  for (size_t k = 0; k < terms.size(); ++k) {
    if (!aff_col_.empty() && static_cast<int>(aff_col_.size()) > r.begin &&
        aff_col_.back() == terms[k].first) {
      aff_coef_.back() += terms[k].second;
    } else {
      aff_col_.push_back(terms[k].first);
      aff_coef_.push_back(terms[k].second);
    }
  }
  r.end = static_cast<int>(aff_col_.size());
  return r;
}

int AffineNlp::addVariable(const std::string& name, double lower, double upper, double guess,
                           double scale, double offset) {
  DYNOPT_ASSERT(!finalized_, "AffineNlp is finalized");
  DYNOPT_ASSERT(scale > 0.0, "variable scale must be positive: " + name);
  const int j = numVariables();
  var_names_.push_back(name);
  var_scale_.push_back(scale);
  var_offset_.push_back(offset);
  var_lo_.push_back(std::isfinite(lower) ? (lower - offset) / scale : -1e20);
  var_hi_.push_back(std::isfinite(upper) ? (upper - offset) / scale : 1e20);
  double g = std::isfinite(guess) ? guess : 0.0;
  g = std::clamp(g, lower, upper);
  start_.push_back((g - offset) / scale);
  return j;
}

Affine AffineNlp::var(int j) const { return Affine{var_offset_[j], {{j, var_scale_[j]}}}; }

int AffineNlp::addEval(const PointFunctionPtr& fn, std::vector<Affine> inputs) {
  DYNOPT_ASSERT(!finalized_, "AffineNlp is finalized");
  DYNOPT_ASSERT(fn && static_cast<int>(inputs.size()) == fn->numInputs(),
                "addEval: input count mismatch for " + (fn ? fn->name() : std::string("null")));
  auto it = fn_index_.find(fn.get());
  int fi;
  if (it == fn_index_.end()) {
    fi = static_cast<int>(fns_.size());
    Fn rec;
    rec.f = fn;
    rec.ws = fn->createWorkspace();
    rec.rows.resize(fn->numOutputs());
    const auto& sp = fn->jacobianSparsity();
    for (size_t s = 0; s < sp.size(); ++s)
      rec.rows[sp[s].first].emplace_back(sp[s].second, static_cast<int>(s));
    fns_.push_back(std::move(rec));
    fn_index_[fn.get()] = fi;
    if (!fn->hasHessian()) has_hessian_ = false;
  } else {
    fi = it->second;
  }
  Eval e;
  e.fn = fi;
  e.in_begin = static_cast<int>(eval_inputs_.size());
  for (const auto& a : inputs) eval_inputs_.push_back(store(a));
  e.y_off = evals_.empty() ? 0 : evals_.back().y_off + fns_[evals_.back().fn].f->numOutputs();
  e.j_off = evals_.empty() ? 0
                           : evals_.back().j_off +
                                 static_cast<int>(fns_[evals_.back().fn].f->jacobianSparsity().size());
  e.m_off = e.y_off;
  e.h_off = evals_.empty() ? 0
                           : evals_.back().h_off +
                                 static_cast<int>(fns_[evals_.back().fn].f->hessianSparsity().size());
  evals_.push_back(e);
  return static_cast<int>(evals_.size()) - 1;
}

int AffineNlp::addAggregate(double scale) {
  DYNOPT_ASSERT(!finalized_, "AffineNlp is finalized");
  aggs_.push_back(Agg{scale, {}, {}});
  return static_cast<int>(aggs_.size()) - 1;
}

void AffineNlp::addLinear(int agg, const Affine& lin) { aggs_.at(agg).lin.push_back(store(lin)); }

void AffineNlp::addTerm(int agg, int eval, int output, const Affine& weight) {
  DYNOPT_ASSERT(eval >= 0 && eval < numEvals(), "addTerm: bad eval id");
  DYNOPT_ASSERT(output >= 0 && output < fns_[evals_[eval].fn].f->numOutputs(),
                "addTerm: bad output index");
  aggs_.at(agg).terms.push_back(TermRec{eval, output, store(weight)});
}

void AffineNlp::addConstraintRow(int agg, const std::string& name, double lower, double upper) {
  const double s = aggs_.at(agg).scale;
  rows_.push_back(Row{agg, name, std::isfinite(lower) ? lower * s : -1e20,
                      std::isfinite(upper) ? upper * s : 1e20});
}

void AffineNlp::addObjective(const std::string& name, double weight, int num, int den) {
  objs_.push_back(Obj{name, weight, num, den, {}, {}});
}

void AffineNlp::bounds(double* zl, double* zu, double* gl, double* gu) const {
  std::copy(var_lo_.begin(), var_lo_.end(), zl);
  std::copy(var_hi_.begin(), var_hi_.end(), zu);
  for (size_t i = 0; i < rows_.size(); ++i) {
    gl[i] = rows_[i].lo;
    gu[i] = rows_[i].hi;
  }
}

void AffineNlp::startPoint(double* z) const { std::copy(start_.begin(), start_.end(), z); }

void AffineNlp::setPoint(const double* z) {
  const size_t n = var_lo_.size();
  if (z_.size() == n && std::memcmp(z_.data(), z, n * sizeof(double)) == 0) return;
  z_.assign(z, z + n);
  values_ok_ = jac_ok_ = false;
}

void AffineNlp::ensureValues() {
  if (values_ok_) return;
  for (const auto& e : evals_) {
    auto& fn = fns_[e.fn];
    const int m = fn.f->numInputs();
    for (int k = 0; k < m; ++k) w_[k] = affValue(eval_inputs_[e.in_begin + k], z_.data());
    fn.f->eval(fn.ws.get(), w_.data(), y_.data() + e.y_off);
  }
  values_ok_ = true;
}

void AffineNlp::ensureJacobians() {
  if (jac_ok_) return;
  for (const auto& e : evals_) {
    auto& fn = fns_[e.fn];
    const int m = fn.f->numInputs();
    for (int k = 0; k < m; ++k) w_[k] = affValue(eval_inputs_[e.in_begin + k], z_.data());
    fn.f->evalJacobian(fn.ws.get(), w_.data(), y_.data() + e.y_off, jv_.data() + e.j_off);
  }
  values_ok_ = jac_ok_ = true;
}

double AffineNlp::aggValue(int agg) const {
  const Agg& a = aggs_[agg];
  double v = 0.0;
  for (const auto& l : a.lin) v += affValue(l, z_.data());
  for (const auto& t : a.terms) v += affValue(t.w, z_.data()) * y_[evals_[t.eval].y_off + t.out];
  return a.scale * v;
}

template <class Emit>
void AffineNlp::aggGradient(int agg, Emit&& emit) const {
  const Agg& a = aggs_[agg];
  const double s = a.scale;
  for (const auto& l : a.lin)
    for (int q = l.begin; q < l.end; ++q) emit(aff_col_[q], s * aff_coef_[q]);
  for (const auto& t : a.terms) {
    const Eval& e = evals_[t.eval];
    const Fn& fn = fns_[e.fn];
    const double wt = s * affValue(t.w, z_.data());
    for (const auto& [k, slot] : fn.rows[t.out]) {
      const double J = wt * jv_[e.j_off + slot];
      const AffRef& in = eval_inputs_[e.in_begin + k];
      for (int q = in.begin; q < in.end; ++q) emit(aff_col_[q], J * aff_coef_[q]);
    }
    const double y = s * y_[e.y_off + t.out];
    for (int q = t.w.begin; q < t.w.end; ++q) emit(aff_col_[q], y * aff_coef_[q]);
  }
}

template <class Emit>
void AffineNlp::hessianContributions(double sigma, const double* lambda, Emit&& emit) {
  auto sym = [&](int i, int j, double v) {
    if (i == j)
      emit(i, i, 2.0 * v);
    else if (i > j)
      emit(i, j, v);
    else
      emit(j, i, v);
  };
  // multipliers of every aggregate
  std::vector<double> mu(aggs_.size(), 0.0);
  for (size_t r = 0; r < rows_.size(); ++r) mu[rows_[r].agg] += lambda ? lambda[r] : 0.0;
  for (const auto& o : objs_) {
    const double D = o.den >= 0 ? aggValue(o.den) : 1.0;
    mu[o.num] += sigma * o.weight / D;
    if (o.den >= 0) mu[o.den] -= sigma * o.weight * aggValue(o.num) / (D * D);
  }
  std::fill(mult_.begin(), mult_.end(), 0.0);
  for (size_t g = 0; g < aggs_.size(); ++g) {
    const Agg& a = aggs_[g];
    if (mu[g] == 0.0) continue;  // values only; the structure pass below never skips
    for (const auto& t : a.terms)
      mult_[evals_[t.eval].m_off + t.out] += mu[g] * a.scale * affValue(t.w, z_.data());
  }
  // (a) per-point second derivatives pulled back through the affine input maps
  for (const auto& e : evals_) {
    auto& fn = fns_[e.fn];
    const auto& hs = fn.f->hessianSparsity();
    if (hs.empty()) continue;
    const int m = fn.f->numInputs();
    for (int k = 0; k < m; ++k) w_[k] = affValue(eval_inputs_[e.in_begin + k], z_.data());
    double* hv = hv_.data() + e.h_off;
    fn.f->evalHessian(fn.ws.get(), w_.data(), mult_.data() + e.m_off, hv);
    for (size_t s = 0; s < hs.size(); ++s) {
      const auto [k, l] = hs[s];
      const AffRef& ak = eval_inputs_[e.in_begin + k];
      const AffRef& al = eval_inputs_[e.in_begin + l];
      if (k == l) {
        for (int p = ak.begin; p < ak.end; ++p)
          for (int q = ak.begin; q < ak.end; ++q)
            if (aff_col_[p] >= aff_col_[q])
              emit(aff_col_[p], aff_col_[q], hv[s] * aff_coef_[p] * aff_coef_[q]);
      } else {
        for (int p = ak.begin; p < ak.end; ++p)
          for (int q = al.begin; q < al.end; ++q)
            sym(aff_col_[p], aff_col_[q], hv[s] * aff_coef_[p] * aff_coef_[q]);
      }
    }
  }
  // (b) cross terms of non-constant weights with the point function's gradient
  for (size_t g = 0; g < aggs_.size(); ++g) {
    const Agg& a = aggs_[g];
    const double ms = mu[g] * a.scale;
    for (const auto& t : a.terms) {
      if (t.w.begin == t.w.end) continue;
      const Eval& e = evals_[t.eval];
      const Fn& fn = fns_[e.fn];
      for (int b = t.w.begin; b < t.w.end; ++b)
        for (const auto& [k, slot] : fn.rows[t.out]) {
          const double v = ms * aff_coef_[b] * jv_[e.j_off + slot];
          const AffRef& in = eval_inputs_[e.in_begin + k];
          for (int q = in.begin; q < in.end; ++q)
            sym(aff_col_[q], aff_col_[b], v * aff_coef_[q]);
        }
    }
  }
  // (c) ratio objectives: -(w/D^2)(gN gD' + gD gN') + (2 w N / D^3) gD gD'
  for (auto& o : objs_) {
    if (o.den < 0) continue;
    const double D = aggValue(o.den), N = aggValue(o.num);
    const double c1 = -sigma * o.weight / (D * D);
    const double c2 = 2.0 * sigma * o.weight * N / (D * D * D);
    aggGradientDense(o.num, tmp_grad_num_, o.num_cols);
    aggGradientDense(o.den, tmp_grad_den_, o.den_cols);
    for (int i : o.num_cols)
      for (int j : o.den_cols) sym(i, j, c1 * tmp_grad_num_[i] * tmp_grad_den_[j]);
    for (int i : o.den_cols)
      for (int j : o.den_cols)
        if (i >= j)
          emit(i, j, c2 * tmp_grad_den_[i] * tmp_grad_den_[j]);
  }
}

void AffineNlp::aggGradientDense(int agg, std::vector<double>& g,
                                 const std::vector<int>& cols) const {
  g.assign(var_lo_.size(), 0.0);
  aggGradient(agg, [&](int c, double v) { g[c] += v; });
}

void AffineNlp::finalize() {
  DYNOPT_ASSERT(!finalized_, "AffineNlp finalized twice");
  int max_in = 0, ny = 0, nj = 0, nh = 0;
  for (const auto& e : evals_) {
    const auto& f = *fns_[e.fn].f;
    max_in = std::max(max_in, f.numInputs());
    ny += f.numOutputs();
    nj += static_cast<int>(f.jacobianSparsity().size());
    nh += static_cast<int>(f.hessianSparsity().size());
  }
  w_.assign(max_in, 0.0);
  y_.assign(ny, 0.0);
  jv_.assign(nj, 0.0);
  mult_.assign(ny, 0.0);
  hv_.assign(nh, 0.0);
  // non-zero gradient columns of ratio objectives
  setPoint(start_.data());
  ensureJacobians();
  for (auto& o : objs_) {
    auto cols = [&](int agg) {
      std::vector<int> c;
      aggGradient(agg, [&](int col, double) { c.push_back(col); });
      std::sort(c.begin(), c.end());
      c.erase(std::unique(c.begin(), c.end()), c.end());
      return c;
    };
    o.num_cols = cols(o.num);
    if (o.den >= 0) o.den_cols = cols(o.den);
  }
  // Jacobian structure
  std::vector<std::pair<int, int>> contrib;
  for (size_t r = 0; r < rows_.size(); ++r)
    aggGradient(rows_[r].agg, [&](int col, double) { contrib.emplace_back(static_cast<int>(r), col); });
  buildSlots(contrib, jac_structure_, jac_slot_);
  // Hessian structure
  if (has_hessian_) {
    contrib.clear();
    std::vector<double> lam(rows_.size(), 1.0);
    hessianContributions(1.0, lam.data(), [&](int i, int j, double) { contrib.emplace_back(i, j); });
    buildSlots(contrib, hess_structure_, hess_slot_);
  }
  finalized_ = true;
}

double AffineNlp::objective(const double* z) {
  ScopedTimer t(eval_seconds_);
  setPoint(z);
  ensureValues();
  double f = 0.0;
  for (const auto& o : objs_) f += o.weight * aggValue(o.num) / (o.den >= 0 ? aggValue(o.den) : 1.0);
  return f;
}

void AffineNlp::gradient(const double* z, double* grad) {
  ScopedTimer t(eval_seconds_);
  setPoint(z);
  ensureJacobians();
  std::fill(grad, grad + numVariables(), 0.0);
  for (const auto& o : objs_) {
    const double D = o.den >= 0 ? aggValue(o.den) : 1.0;
    const double cn = o.weight / D;
    aggGradient(o.num, [&](int c, double v) { grad[c] += cn * v; });
    if (o.den >= 0) {
      const double cd = -o.weight * aggValue(o.num) / (D * D);
      aggGradient(o.den, [&](int c, double v) { grad[c] += cd * v; });
    }
  }
}

void AffineNlp::constraints(const double* z, double* g) {
  ScopedTimer t(eval_seconds_);
  setPoint(z);
  ensureValues();
  for (size_t r = 0; r < rows_.size(); ++r) g[r] = aggValue(rows_[r].agg);
}

void AffineNlp::jacobianValues(const double* z, double* values) {
  ScopedTimer t(eval_seconds_);
  DYNOPT_ASSERT(finalized_, "AffineNlp not finalized");
  setPoint(z);
  ensureJacobians();
  std::fill(values, values + jac_structure_.size(), 0.0);
  size_t cursor = 0;
  for (size_t r = 0; r < rows_.size(); ++r)
    aggGradient(rows_[r].agg, [&](int, double v) { values[jac_slot_[cursor++]] += v; });
}

void AffineNlp::hessianValues(const double* z, double sigma, const double* lambda,
                              double* values) {
  ScopedTimer t(eval_seconds_);
  DYNOPT_ASSERT(finalized_ && has_hessian_, "AffineNlp has no Hessian");
  setPoint(z);
  ensureJacobians();
  std::fill(values, values + hess_structure_.size(), 0.0);
  size_t cursor = 0;
  hessianContributions(sigma, lambda,
                       [&](int, int, double v) { values[hess_slot_[cursor++]] += v; });
}

double AffineNlp::aggregateValue(const double* z, int agg) {
  setPoint(z);
  ensureValues();
  return aggValue(agg) / aggs_[agg].scale;
}

std::vector<std::pair<std::string, double>> AffineNlp::objectiveTerms(const double* z) {
  setPoint(z);
  ensureValues();
  std::vector<std::pair<std::string, double>> out;
  for (const auto& o : objs_)
    out.emplace_back(o.name,
                     o.weight * aggValue(o.num) / (o.den >= 0 ? aggValue(o.den) : 1.0));
  return out;
}

std::vector<double> AffineNlp::evalOutputs(const double* z, int e) {
  setPoint(z);
  ensureValues();
  const int m = fns_[evals_[e].fn].f->numOutputs();
  return std::vector<double>(y_.begin() + evals_[e].y_off, y_.begin() + evals_[e].y_off + m);
}

}  // namespace dynopt
