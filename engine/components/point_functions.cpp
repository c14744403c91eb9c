#include "engine/components/point_functions.hpp"

#include <algorithm>
#include <map>
#include <memory>

namespace dynopt {

namespace {

using SlotMap = std::map<std::pair<int, int>, int>;

int slotOf(SlotMap& m, SparsityPattern& p, int r, int c) {
  const auto key = std::make_pair(r, c);
  const auto it = m.find(key);
  if (it != m.end()) return it->second;
  const int s = static_cast<int>(p.size());
  m[key] = s;
  p.emplace_back(r, c);
  return s;
}

class Stack final : public PointFunction {
 public:
  Stack(std::vector<PointFunctionPtr> parts, int n, int m, std::string name)
      : PointFunction(std::move(name), n, m), parts_(std::move(parts)) {
    SparsityPattern jp, hp;
    SlotMap hm;
    int row = 0;
    for (const auto& f : parts_) {
      DYNOPT_ASSERT(f->numInputs() == n, "makeStack: parts differ in input size");
      row0_.push_back(row);
      for (const auto& [r, c] : f->jacobianSparsity()) jp.emplace_back(row + r, c);
      std::vector<int> slots;
      for (const auto& [r, c] : f->hessianSparsity()) slots.push_back(slotOf(hm, hp, r, c));
      hslot_.push_back(std::move(slots));
      row += f->numOutputs();
    }
    setJacobianSparsity(std::move(jp));
    setHessianSparsity(std::move(hp));
  }
  bool hasHessian() const override {
    return std::all_of(parts_.begin(), parts_.end(), [](const auto& f) { return f->hasHessian(); });
  }
  struct Ws final : FunctionWorkspace {
    std::vector<std::unique_ptr<FunctionWorkspace>> inner;
    std::vector<double> hess;
  };
  std::unique_ptr<FunctionWorkspace> createWorkspace() const override {
    auto ws = std::make_unique<Ws>();
    size_t hmax = 0;
    for (const auto& f : parts_) {
      ws->inner.push_back(f->createWorkspace());
      hmax = std::max(hmax, f->hessianSparsity().size());
    }
    ws->hess.resize(hmax);
    return ws;
  }

 private:
  void doEval(FunctionWorkspace* b, const double* w, double* y) const override {
    auto& ws = static_cast<Ws&>(*b);
    for (size_t k = 0; k < parts_.size(); ++k) parts_[k]->eval(ws.inner[k].get(), w, y + row0_[k]);
  }
  void doEvalJacobian(FunctionWorkspace* b, const double* w, double* y,
                      double* jac) const override {
    auto& ws = static_cast<Ws&>(*b);
    size_t off = 0;
    for (size_t k = 0; k < parts_.size(); ++k) {
      parts_[k]->evalJacobian(ws.inner[k].get(), w, y + row0_[k], jac + off);
      off += parts_[k]->jacobianSparsity().size();
    }
  }
  void doEvalHessian(FunctionWorkspace* b, const double* w, const double* lambda,
                     double* hess) const override {
    auto& ws = static_cast<Ws&>(*b);
    std::fill(hess, hess + hessianSparsity().size(), 0.0);
    for (size_t k = 0; k < parts_.size(); ++k) {
      const auto& f = parts_[k];
      if (f->hessianSparsity().empty()) continue;
      f->evalHessian(ws.inner[k].get(), w, lambda + row0_[k], ws.hess.data());
      for (size_t s = 0; s < hslot_[k].size(); ++s) hess[hslot_[k][s]] += ws.hess[s];
    }
  }
  std::vector<PointFunctionPtr> parts_;
  std::vector<int> row0_;
  std::vector<std::vector<int>> hslot_;
};

class SumOfSquares final : public PointFunction {
 public:
  SumOfSquares(PointFunctionPtr g, double coef, std::string name)
      : PointFunction(std::move(name), g->numInputs(), 1), g_(std::move(g)), coef_(coef) {
    const auto& gj = g_->jacobianSparsity();
    SparsityPattern jp, hp;
    SlotMap jm, hm;
    for (const auto& [r, c] : gj) jslot_.push_back(slotOf(jm, jp, 0, c));
    // outer products of each row's gradient, lower triangle
    rows_.resize(g_->numOutputs());
    for (size_t s = 0; s < gj.size(); ++s) rows_[gj[s].first].push_back(static_cast<int>(s));
    for (const auto& row : rows_)
      for (int a : row)
        for (int b : row) {
          const int ca = gj[a].second, cb = gj[b].second;
          if (ca < cb) continue;
          outer_.push_back({a, b, slotOf(hm, hp, ca, cb)});
        }
    for (const auto& [r, c] : g_->hessianSparsity()) inner_slot_.push_back(slotOf(hm, hp, r, c));
    setJacobianSparsity(std::move(jp));
    setHessianSparsity(std::move(hp));
  }
  bool hasHessian() const override { return g_->hasHessian(); }
  struct Ws final : FunctionWorkspace {
    std::unique_ptr<FunctionWorkspace> inner;
    std::vector<double> y, jac, lam, hess;
  };
  std::unique_ptr<FunctionWorkspace> createWorkspace() const override {
    auto ws = std::make_unique<Ws>();
    ws->inner = g_->createWorkspace();
    ws->y.resize(g_->numOutputs());
    ws->jac.resize(g_->jacobianSparsity().size());
    ws->lam.resize(g_->numOutputs());
    ws->hess.resize(g_->hessianSparsity().size());
    return ws;
  }

 private:
  struct Outer {
    int a, b, slot;
  };
  void doEval(FunctionWorkspace* b, const double* w, double* y) const override {
    auto& ws = static_cast<Ws&>(*b);
    g_->eval(ws.inner.get(), w, ws.y.data());
    double v = 0.0;
    for (double gi : ws.y) v += gi * gi;
    y[0] = coef_ * v;
  }
  void doEvalJacobian(FunctionWorkspace* b, const double* w, double* y,
                      double* jac) const override {
    auto& ws = static_cast<Ws&>(*b);
    g_->evalJacobian(ws.inner.get(), w, ws.y.data(), ws.jac.data());
    double v = 0.0;
    for (double gi : ws.y) v += gi * gi;
    y[0] = coef_ * v;
    std::fill(jac, jac + jacobianSparsity().size(), 0.0);
    const auto& gj = g_->jacobianSparsity();
    for (size_t s = 0; s < gj.size(); ++s)
      jac[jslot_[s]] += 2.0 * coef_ * ws.y[gj[s].first] * ws.jac[s];
  }
  void doEvalHessian(FunctionWorkspace* b, const double* w, const double* lambda,
                     double* hess) const override {
    auto& ws = static_cast<Ws&>(*b);
    std::fill(hess, hess + hessianSparsity().size(), 0.0);
    g_->evalJacobian(ws.inner.get(), w, ws.y.data(), ws.jac.data());
    const double c = 2.0 * coef_ * lambda[0];
    for (const auto& o : outer_) hess[o.slot] += c * ws.jac[o.a] * ws.jac[o.b];
    if (!inner_slot_.empty()) {
      for (size_t i = 0; i < ws.y.size(); ++i) ws.lam[i] = c * ws.y[i];
      g_->evalHessian(ws.inner.get(), w, ws.lam.data(), ws.hess.data());
      for (size_t s = 0; s < inner_slot_.size(); ++s) hess[inner_slot_[s]] += ws.hess[s];
    }
  }
  PointFunctionPtr g_;
  double coef_;
  std::vector<int> jslot_;
  std::vector<std::vector<int>> rows_;
  std::vector<Outer> outer_;
  std::vector<int> inner_slot_;
};

}  // namespace

PointFunctionPtr makeStack(std::vector<PointFunctionPtr> parts, std::string name) {
  DYNOPT_ASSERT(!parts.empty(), "makeStack: no parts");
  if (parts.size() == 1) return parts.front();
  int m = 0;
  for (const auto& p : parts) m += p->numOutputs();
  const int n = parts.front()->numInputs();
  return std::make_shared<Stack>(std::move(parts), n, m, std::move(name));
}

PointFunctionPtr makeSumOfSquares(PointFunctionPtr g, double coef, std::string name) {
  return std::make_shared<SumOfSquares>(std::move(g), coef, std::move(name));
}

}  // namespace dynopt
