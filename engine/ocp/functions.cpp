#include "engine/ocp/functions.hpp"

#include <cmath>
#include <map>

#include "engine/function/autodiff_function.hpp"

namespace dynopt {

namespace {

class LinearFunction final : public PointFunction {
 public:
  LinearFunction(int n, std::vector<LinearRow> rows, std::string name)
      : PointFunction(std::move(name), n, static_cast<int>(rows.size())), rows_(std::move(rows)) {
    SparsityPattern p;
    for (size_t r = 0; r < rows_.size(); ++r) {
      std::map<int, double> merged;
      for (const auto& [i, c] : rows_[r].terms) {
        DYNOPT_ASSERT(i >= 0 && i < n, "linear function index out of range");
        merged[i] += c;
      }
      rows_[r].terms.assign(merged.begin(), merged.end());
      for (const auto& [i, c] : rows_[r].terms) p.emplace_back(static_cast<int>(r), i);
    }
    setJacobianSparsity(std::move(p));
    setHessianSparsity({});
  }
  bool hasHessian() const override { return true; }

 private:
  void doEval(FunctionWorkspace*, const double* w, double* y) const override {
    for (size_t r = 0; r < rows_.size(); ++r) {
      double v = rows_[r].constant;
      for (const auto& [i, c] : rows_[r].terms) v += c * w[i];
      y[r] = v;
    }
  }
  void doEvalJacobian(FunctionWorkspace* ws, const double* w, double* y,
                      double* jac) const override {
    doEval(ws, w, y);
    size_t s = 0;
    for (const auto& row : rows_)
      for (const auto& [i, c] : row.terms) jac[s++] = c;
  }
  void doEvalHessian(FunctionWorkspace*, const double*, const double*, double*) const override {}
  std::vector<LinearRow> rows_;
};

class PowerSum final : public PointFunction {
 public:
  PowerSum(int n, std::vector<PowerTerm> terms, double exponent, double eps, std::string name)
      : PointFunction(std::move(name), n, 1), exponent_(exponent), eps_(eps) {
    std::map<std::pair<int, double>, double> merged;  // (index, target) -> coef
    for (const auto& t : terms) {
      DYNOPT_ASSERT(t.index >= 0 && t.index < n, "power sum index out of range");
      merged[{t.index, t.target}] += t.coef;
    }
    for (const auto& [k, c] : merged) terms_.push_back({k.first, c, k.second});
    if (eps_ == 0.0 && !(std::fmod(exponent_, 2.0) == 0.0 && exponent_ >= 2.0))
      throw InputError(name_() + ": exponent must be an even integer unless smoothing > 0");
    SparsityPattern jp, hp;
    std::map<int, int> seen;
    for (const auto& t : terms_)
      if (!seen.count(t.index)) {
        seen[t.index] = 1;
        jp.emplace_back(0, t.index);
      }
    std::sort(jp.begin(), jp.end());
    for (const auto& [r, c] : jp) hp.emplace_back(c, c);
    setJacobianSparsity(jp);
    setHessianSparsity(hp);
  }
  bool hasHessian() const override { return true; }

 private:
  std::string name_() const { return name(); }
  // phi(d) and derivatives for one term
  void term(double d, double& f, double& df, double& d2f) const {
    const double p = exponent_;
    if (eps_ == 0.0) {
      f = std::pow(d, p);
      df = p * std::pow(d, p - 1.0);
      d2f = p * (p - 1.0) * (p >= 2.0 ? std::pow(d, p - 2.0) : 0.0);
      return;
    }
    const double s = d * d + eps_ * eps_;
    f = std::pow(s, 0.5 * p) - std::pow(eps_, p);
    df = p * d * std::pow(s, 0.5 * p - 1.0);
    d2f = p * std::pow(s, 0.5 * p - 1.0) + p * (p - 2.0) * d * d * std::pow(s, 0.5 * p - 2.0);
  }
  void doEval(FunctionWorkspace*, const double* w, double* y) const override {
    double v = 0.0, f, df, d2f;
    for (const auto& t : terms_) {
      term(w[t.index] - t.target, f, df, d2f);
      v += t.coef * f;
    }
    y[0] = v;
  }
  void doEvalJacobian(FunctionWorkspace*, const double* w, double* y,
                      double* jac) const override {
    const auto& jp = jacobianSparsity();
    for (size_t s = 0; s < jp.size(); ++s) jac[s] = 0.0;
    double v = 0.0, f, df, d2f;
    for (const auto& t : terms_) {
      term(w[t.index] - t.target, f, df, d2f);
      v += t.coef * f;
      for (size_t s = 0; s < jp.size(); ++s)
        if (jp[s].second == t.index) jac[s] += t.coef * df;
    }
    y[0] = v;
  }
  void doEvalHessian(FunctionWorkspace*, const double* w, const double* lambda,
                     double* hess) const override {
    const auto& hp = hessianSparsity();
    for (size_t s = 0; s < hp.size(); ++s) hess[s] = 0.0;
    double f, df, d2f;
    for (const auto& t : terms_) {
      term(w[t.index] - t.target, f, df, d2f);
      for (size_t s = 0; s < hp.size(); ++s)
        if (hp[s].first == t.index) hess[s] += lambda[0] * t.coef * d2f;
    }
  }
  std::vector<PowerTerm> terms_;
  double exponent_, eps_;
};

/// Evaluates f at inputs gathered from a larger vector through an index map.
class Remapped final : public PointFunction {
 public:
  Remapped(PointFunctionPtr f, int num_inputs, std::vector<int> map, std::string name)
      : PointFunction(std::move(name), num_inputs, f->numOutputs()), f_(std::move(f)),
        map_(std::move(map)) {
    SparsityPattern jp, hp;
    for (const auto& [r, c] : f_->jacobianSparsity()) jp.emplace_back(r, map_[c]);
    for (const auto& [r, c] : f_->hessianSparsity()) {
      const int a = map_[r], b = map_[c];
      hp.emplace_back(std::max(a, b), std::min(a, b));
    }
    setJacobianSparsity(jp);
    setHessianSparsity(hp);
  }
  bool hasHessian() const override { return f_->hasHessian(); }
  struct Ws final : FunctionWorkspace {
    std::unique_ptr<FunctionWorkspace> inner;
    std::vector<double> w;
  };
  std::unique_ptr<FunctionWorkspace> createWorkspace() const override {
    auto ws = std::make_unique<Ws>();
    ws->inner = f_->createWorkspace();
    ws->w.resize(map_.size());
    return ws;
  }

 private:
  Ws& gather(FunctionWorkspace* b, const double* w) const {
    auto& ws = static_cast<Ws&>(*b);
    for (size_t k = 0; k < map_.size(); ++k) ws.w[k] = w[map_[k]];
    return ws;
  }
  void doEval(FunctionWorkspace* b, const double* w, double* y) const override {
    auto& ws = gather(b, w);
    f_->eval(ws.inner.get(), ws.w.data(), y);
  }
  void doEvalJacobian(FunctionWorkspace* b, const double* w, double* y,
                      double* jac) const override {
    auto& ws = gather(b, w);
    f_->evalJacobian(ws.inner.get(), ws.w.data(), y, jac);
  }
  void doEvalHessian(FunctionWorkspace* b, const double* w, const double* lambda,
                     double* hess) const override {
    auto& ws = gather(b, w);
    f_->evalHessian(ws.inner.get(), ws.w.data(), lambda, hess);
  }
  PointFunctionPtr f_;
  std::vector<int> map_;
};

class Selected final : public PointFunction {
 public:
  Selected(PointFunctionPtr f, std::vector<int> which, std::vector<double> coef)
      : PointFunction(f->name(), f->numInputs(), static_cast<int>(which.size())),
        f_(std::move(f)), which_(std::move(which)), coef_(std::move(coef)) {
    DYNOPT_ASSERT(which_.size() == coef_.size(), "selectOutputs: size mismatch");
    SparsityPattern jp;
    const auto& fs = f_->jacobianSparsity();
    for (size_t r = 0; r < which_.size(); ++r)
      for (size_t s = 0; s < fs.size(); ++s)
        if (fs[s].first == which_[r]) {
          jp.emplace_back(static_cast<int>(r), fs[s].second);
          src_.push_back(static_cast<int>(s));
        }
    setJacobianSparsity(jp);
    setHessianSparsity(f_->hessianSparsity());
  }
  bool hasHessian() const override { return f_->hasHessian(); }
  struct Ws final : FunctionWorkspace {
    std::unique_ptr<FunctionWorkspace> inner;
    std::vector<double> y, jac, lam;
  };
  std::unique_ptr<FunctionWorkspace> createWorkspace() const override {
    auto ws = std::make_unique<Ws>();
    ws->inner = f_->createWorkspace();
    ws->y.resize(f_->numOutputs());
    ws->jac.resize(f_->jacobianSparsity().size());
    ws->lam.resize(f_->numOutputs());
    return ws;
  }

 private:
  void doEval(FunctionWorkspace* b, const double* w, double* y) const override {
    auto& ws = static_cast<Ws&>(*b);
    f_->eval(ws.inner.get(), w, ws.y.data());
    for (size_t r = 0; r < which_.size(); ++r) y[r] = coef_[r] * ws.y[which_[r]];
  }
  void doEvalJacobian(FunctionWorkspace* b, const double* w, double* y,
                      double* jac) const override {
    auto& ws = static_cast<Ws&>(*b);
    f_->evalJacobian(ws.inner.get(), w, ws.y.data(), ws.jac.data());
    for (size_t r = 0; r < which_.size(); ++r) y[r] = coef_[r] * ws.y[which_[r]];
    const auto& jp = jacobianSparsity();
    for (size_t s = 0; s < jp.size(); ++s) jac[s] = coef_[jp[s].first] * ws.jac[src_[s]];
  }
  void doEvalHessian(FunctionWorkspace* b, const double* w, const double* lambda,
                     double* hess) const override {
    auto& ws = static_cast<Ws&>(*b);
    std::fill(ws.lam.begin(), ws.lam.end(), 0.0);
    for (size_t r = 0; r < which_.size(); ++r) ws.lam[which_[r]] += coef_[r] * lambda[r];
    f_->evalHessian(ws.inner.get(), w, ws.lam.data(), hess);
  }
  PointFunctionPtr f_;
  std::vector<int> which_;
  std::vector<double> coef_;
  std::vector<int> src_;
};

}  // namespace

PointFunctionPtr makeLinearFunction(int num_inputs, std::vector<LinearRow> rows,
                                    std::string name) {
  return std::make_shared<LinearFunction>(num_inputs, std::move(rows), std::move(name));
}

PointFunctionPtr makePowerSum(int num_inputs, std::vector<PowerTerm> terms, double exponent,
                              double eps, std::string name) {
  return std::make_shared<PowerSum>(num_inputs, std::move(terms), exponent, eps, std::move(name));
}

PointFunctionPtr atEndpoint(const PointFunctionPtr& f, const EndpointLayout& el,
                            EndpointSide side) {
  const PointLayout pl{el.nx, el.nu, el.np};
  DYNOPT_ASSERT(f->numInputs() == pl.size(), "atEndpoint: not a point function");
  std::vector<int> map(pl.size());
  const bool fin = side == EndpointSide::Final;
  map[pl.t()] = fin ? el.tf() : el.t0();
  for (int i = 0; i < pl.nx; ++i) map[pl.x(i)] = fin ? el.xf(i) : el.x0(i);
  for (int j = 0; j < pl.nu; ++j) map[pl.u(j)] = fin ? el.uf(j) : el.u0(j);
  for (int l = 0; l < pl.np; ++l) map[pl.p(l)] = el.p(l);
  return std::make_shared<Remapped>(f, el.size(), std::move(map),
                                    f->name() + (fin ? "@final" : "@initial"));
}

PointFunctionPtr selectOutputs(const PointFunctionPtr& f, std::vector<int> which,
                               std::vector<double> coef) {
  return std::make_shared<Selected>(f, std::move(which), std::move(coef));
}

}  // namespace dynopt
