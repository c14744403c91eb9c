/// \file fd_hessian.cpp
#include "engine/function/fd_hessian.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace dynopt {

namespace {

struct FdWs final : FunctionWorkspace {
  std::unique_ptr<FunctionWorkspace> inner;
  std::vector<double> w, y, jac, g0, g1, dense;  // dense: n x n, column-major by input
};

}  // namespace

FiniteDifferenceHessian::FiniteDifferenceHessian(PointFunctionPtr inner, double relative_step)
    : PointFunction(inner->name(), inner->numInputs(), inner->numOutputs()),
      inner_(std::move(inner)), eps_(relative_step) {
  const int n = numInputs(), m = numOutputs();
  setJacobianSparsity(inner_->jacobianSparsity());
  std::vector<std::vector<int>> deps(m);
  for (const auto& [r, c] : inner_->jacobianSparsity()) deps[r].push_back(c);
  std::vector<std::set<int>> nb(n);
  for (const auto& d : deps)
    for (int i : d) nb[i].insert(d.begin(), d.end());
  SparsityPattern hp;
  for (int i = 0; i < n; ++i)
    for (int j : nb[i])
      if (j <= i) hp.emplace_back(i, j);
  setHessianSparsity(std::move(hp));
  // greedy grouping: members of a group have pairwise disjoint neighbour sets
  group_of_.assign(n, -1);
  std::vector<std::vector<char>> used;
  for (int i = 0; i < n; ++i) {
    if (nb[i].empty()) continue;
    int g = 0;
    for (; g < static_cast<int>(groups_.size()); ++g) {
      bool free = true;
      for (int k : nb[i])
        if (used[g][k]) {
          free = false;
          break;
        }
      if (free) break;
    }
    if (g == static_cast<int>(groups_.size())) {
      groups_.emplace_back();
      used.emplace_back(n, 0);
    }
    groups_[g].push_back(i);
    for (int k : nb[i]) used[g][k] = 1;
    group_of_[i] = g;
  }
  scatter_.resize(groups_.size());
  for (int i = 0; i < n; ++i)
    if (group_of_[i] >= 0)
      for (int k : nb[i]) scatter_[group_of_[i]].emplace_back(i, k);
}

std::unique_ptr<FunctionWorkspace> FiniteDifferenceHessian::createWorkspace() const {
  auto ws = std::make_unique<FdWs>();
  ws->inner = inner_->createWorkspace();
  const int n = numInputs();
  ws->w.resize(n);
  ws->y.resize(numOutputs());
  ws->jac.resize(jacobianSparsity().size());
  ws->g0.resize(n);
  ws->g1.resize(n);
  ws->dense.assign(static_cast<size_t>(n) * n, 0.0);
  return ws;
}

void FiniteDifferenceHessian::doEval(FunctionWorkspace* b, const double* w, double* y) const {
  inner_->eval(static_cast<FdWs*>(b)->inner.get(), w, y);
}

void FiniteDifferenceHessian::doEvalJacobian(FunctionWorkspace* b, const double* w, double* y,
                                             double* jac) const {
  inner_->evalJacobian(static_cast<FdWs*>(b)->inner.get(), w, y, jac);
}

void FiniteDifferenceHessian::doEvalHessian(FunctionWorkspace* b, const double* w,
                                            const double* lambda, double* hess) const {
  auto& ws = *static_cast<FdWs*>(b);
  const int n = numInputs();
  const auto& sp = jacobianSparsity();
  auto gradient = [&](const double* x, std::vector<double>& g) {
    inner_->evalJacobian(ws.inner.get(), x, ws.y.data(), ws.jac.data());
    std::fill(g.begin(), g.end(), 0.0);
    for (size_t e = 0; e < sp.size(); ++e) g[sp[e].second] += lambda[sp[e].first] * ws.jac[e];
  };
  gradient(w, ws.g0);
  for (size_t g = 0; g < groups_.size(); ++g) {
    std::copy(w, w + n, ws.w.begin());
    for (int i : groups_[g]) ws.w[i] += eps_ * std::max(1.0, std::abs(w[i]));
    gradient(ws.w.data(), ws.g1);
    // column i of H (i in the group) at row k: the gradient change at k over i's step
    for (const auto& [i, k] : scatter_[g])
      ws.dense[static_cast<size_t>(i) * n + k] = (ws.g1[k] - ws.g0[k]) / (ws.w[i] - w[i]);
  }
  const auto& hp = hessianSparsity();
  for (size_t e = 0; e < hp.size(); ++e) {
    const auto [r, c] = hp[e];
    const double a = ws.dense[static_cast<size_t>(c) * n + r];  // column c, row r
    const double bb = ws.dense[static_cast<size_t>(r) * n + c];  // column r, row c
    hess[e] = r == c ? a : 0.5 * (a + bb);
  }
}

PointFunctionPtr withHessian(PointFunctionPtr fn) {
  if (!fn || fn->hasHessian()) return fn;
  return std::make_shared<FiniteDifferenceHessian>(std::move(fn));
}

}  // namespace dynopt
