/// \file static_equilibrium.cpp
#include "tasks/musculoskeletal/static_equilibrium.hpp"

#include <algorithm>
#include <cmath>

#include "bodies/skeleton/skeleton_algorithms.hpp"
#include "engine/core/error.hpp"
#include "engine/function/nlp.hpp"

namespace dynopt::tasks {

namespace {

/// Clearance (m) of every contact sphere above its ground plane at q.
std::vector<double> clearances(const MusculoskeletalSetup& s, const Eigen::VectorXd& q) {
  bodies::SkeletonWorkspace<double> ws(s.skeleton);
  bodies::forwardKinematics(s.skeleton, ws, bodies::InVector<double>(q));
  std::vector<double> c;
  for (const auto& cs : s.model.contacts) {
    const int b = s.skeleton.bodyIndex(cs.body);
    const Eigen::Vector3d p = bodies::pointPosition(ws, b, cs.location);
    c.push_back(p.y() - cs.parameters.radius - cs.parameters.ground_height);
  }
  return c;
}

class StaticNlp final : public Nlp {
 public:
  /// Unknowns z = [q (nq), F~T (ne), reserves (nr), a (nm, free activations only)].
  StaticNlp(const MusculoskeletalSetup& s, const StaticEquilibriumOptions& o, double activation,
            Eigen::VectorXd q_ref, Eigen::VectorXd wq, Eigen::MatrixXd M0)
      : s_(s), p_(*s.plant), f_(p_.dynamics()), ws_(f_->createWorkspace()),
        nq_(p_.numCoordinates()), nm_(p_.numMuscles()), nr_(p_.numControls() - nm_),
        nx_(p_.numStates()), ne_(nx_ - 2 * nq_ - nm_), na_(o.free_activations ? nm_ : 0),
        a_(activation), wa_(o.activation_weight), wr_(o.reserve_weight), qref_(std::move(q_ref)),
        wq_(std::move(wq)), fixed_(o.fixed_coordinates), M0_(std::move(M0)) {
    fixed_.resize(nq_, false);
    const auto pl = p_.pointLayout();
    for (int j = 0; j < nq_; ++j) col_.push_back({pl.x(j), -1});
    for (int m = 0; m < ne_; ++m) col_.push_back({pl.x(2 * nq_ + nm_ + m), -1});
    for (int k = 0; k < nr_; ++k) col_.push_back({pl.u(nm_ + k), -1});
    // a free activation is both the state a/<muscle> and the excitation e/<muscle> (a = e: at rest)
    for (int m = 0; m < na_; ++m) col_.push_back({pl.x(2 * nq_ + m), pl.u(m)});
    zof_.assign(pl.size(), -1);
    for (size_t i = 0; i < col_.size(); ++i) {
      zof_[col_[i].first] = static_cast<int>(i);
      if (col_[i].second >= 0) zof_[col_[i].second] = static_cast<int>(i);
    }
    // torque-balance rows are dense in z (M0 mixes the acceleration rows)
    for (int i = 0; i < nq_; ++i)
      for (int z = 0; z < numVariables(); ++z) jac_.emplace_back(i, z);
    // tendon rows: the dynamics pattern restricted to z
    for (const auto& [r, c] : f_->jacobianSparsity())
      if (r >= 2 * nq_ + nm_ && zof_[c] >= 0) jac_.emplace_back(nq_ + r - (2 * nq_ + nm_), zof_[c]);
    std::sort(jac_.begin(), jac_.end());
    jac_.erase(std::unique(jac_.begin(), jac_.end()), jac_.end());
    w_.assign(pl.size(), 0.0);
    for (int m = 0; m < nm_; ++m) {
      w_[pl.x(2 * nq_ + m)] = a_;
      w_[pl.u(m)] = a_;
    }
    y_.resize(nx_);
    jv_.resize(f_->jacobianSparsity().size());
    // start point
    Eigen::VectorXd act = Eigen::VectorXd::Constant(
        nm_, na_ && o.start_activation >= 0.0 ? o.start_activation : a_);
    const Eigen::VectorXd x0 = restingState(s, qref_, act);
    start_.assign(numVariables(), 0.0);
    for (int j = 0; j < nq_; ++j) start_[j] = qref_[j];
    for (int m = 0; m < ne_; ++m) start_[nq_ + m] = x0[2 * nq_ + nm_ + m];
    const double a_start = o.start_activation >= 0.0 ? o.start_activation : a_;
    for (int m = 0; m < na_; ++m) start_[nq_ + ne_ + nr_ + m] = a_start;
    if (o.x_start.size() == nx_) {
      for (int j = 0; j < nq_; ++j) start_[j] = fixed_[j] ? qref_[j] : o.x_start[j];
      for (int m = 0; m < ne_; ++m) start_[nq_ + m] = o.x_start[2 * nq_ + nm_ + m];
      for (int m = 0; m < na_; ++m)
        start_[nq_ + ne_ + nr_ + m] = std::max(a_, o.x_start[2 * nq_ + m]);
    }
  }

  int numVariables() const override { return nq_ + ne_ + nr_ + na_; }
  int numConstraints() const override { return nq_ + ne_; }
  void bounds(double* zl, double* zu, double* gl, double* gu) const override {
    for (int j = 0; j < nq_; ++j) {
      zl[j] = fixed_[j] ? qref_[j] : p_.states()[j].bounds.lower;
      zu[j] = fixed_[j] ? qref_[j] : p_.states()[j].bounds.upper;
    }
    // tendon forces: free below (a slack tendon's isometric equilibrium lies slightly below 0 on
    // the De Groote curve, outside the plant's bound 0); the equality rows determine them
    for (int m = 0; m < ne_; ++m) {
      zl[nq_ + m] = -1.0;
      zu[nq_ + m] = p_.states()[2 * nq_ + nm_ + m].bounds.upper;
    }
    for (int k = 0; k < nr_; ++k) {
      zl[nq_ + ne_ + k] = p_.controls()[nm_ + k].bounds.lower;
      zu[nq_ + ne_ + k] = p_.controls()[nm_ + k].bounds.upper;
    }
    for (int m = 0; m < na_; ++m) {
      zl[nq_ + ne_ + nr_ + m] = std::max(a_, p_.controls()[m].bounds.lower);
      zu[nq_ + ne_ + nr_ + m] = std::min(1.0, p_.controls()[m].bounds.upper);
    }
    for (int i = 0; i < numConstraints(); ++i) gl[i] = gu[i] = 0.0;
  }
  void startPoint(double* z) const override { std::copy(start_.begin(), start_.end(), z); }
  double objective(const double* z) override {
    double f = 0.0;
    for (int k = 0; k < nr_; ++k) f += wr_ * z[nq_ + ne_ + k] * z[nq_ + ne_ + k];
    for (int j = 0; j < nq_; ++j) f += wq_[j] * (z[j] - qref_[j]) * (z[j] - qref_[j]);
    for (int m = 0; m < na_; ++m) f += wa_ * z[nq_ + ne_ + nr_ + m] * z[nq_ + ne_ + nr_ + m];
    return f;
  }
  void gradient(const double* z, double* g) override {
    std::fill(g, g + numVariables(), 0.0);
    for (int k = 0; k < nr_; ++k) g[nq_ + ne_ + k] = 2.0 * wr_ * z[nq_ + ne_ + k];
    for (int j = 0; j < nq_; ++j) g[j] = 2.0 * wq_[j] * (z[j] - qref_[j]);
    for (int m = 0; m < na_; ++m) g[nq_ + ne_ + nr_ + m] = 2.0 * wa_ * z[nq_ + ne_ + nr_ + m];
  }
  void constraints(const double* z, double* g) override {
    load(z);
    f_->eval(ws_.get(), w_.data(), y_.data());
    const Eigen::Map<const Eigen::VectorXd> qdd(y_.data() + nq_, nq_);
    Eigen::Map<Eigen::VectorXd>(g, nq_) = M0_ * qdd;
    for (int m = 0; m < ne_; ++m) g[nq_ + m] = y_[2 * nq_ + nm_ + m];
  }
  const SparsityPattern& jacobianStructure() const override { return jac_; }
  void jacobianValues(const double* z, double* values) override {
    load(z);
    f_->evalJacobian(ws_.get(), w_.data(), y_.data(), jv_.data());
    const int n = numVariables();
    Eigen::MatrixXd Jqdd = Eigen::MatrixXd::Zero(nq_, n);
    Eigen::MatrixXd Jft = Eigen::MatrixXd::Zero(ne_, n);
    const auto& sp = f_->jacobianSparsity();
    for (size_t e = 0; e < sp.size(); ++e) {
      const auto [r, c] = sp[e];
      const int zc = zof_[c];
      if (zc < 0) continue;
      if (r >= nq_ && r < 2 * nq_) Jqdd(r - nq_, zc) += jv_[e];
      else if (r >= 2 * nq_ + nm_) Jft(r - 2 * nq_ - nm_, zc) += jv_[e];
    }
    const Eigen::MatrixXd Jt = M0_ * Jqdd;
    for (size_t e = 0; e < jac_.size(); ++e) {
      const auto [r, c] = jac_[e];
      values[e] = r < nq_ ? Jt(r, c) : Jft(r - nq_, c);
    }
  }
  std::string variableName(int j) const override {
    if (j < nq_) return p_.states()[j].name;
    if (j < nq_ + ne_) return p_.states()[2 * nq_ + nm_ + (j - nq_)].name;
    if (j < nq_ + ne_ + nr_) return p_.controls()[nm_ + (j - nq_ - ne_)].name;
    return p_.states()[2 * nq_ + (j - nq_ - ne_ - nr_)].name;
  }
  std::string constraintName(int i) const override {
    return i < nq_ ? "balance/" + p_.states()[i].name.substr(2)
                   : "tendon_equilibrium/" + p_.states()[2 * nq_ + nm_ + (i - nq_)].name.substr(3);
  }

  /// The full point input w at z.
  const std::vector<double>& load(const double* z) {
    for (size_t i = 0; i < col_.size(); ++i) {
      w_[col_[i].first] = z[i];
      if (col_[i].second >= 0) w_[col_[i].second] = z[i];
    }
    return w_;
  }
  const std::vector<double>& point() const { return w_; }

 private:
  const MusculoskeletalSetup& s_;
  const bodies::MusculoskeletalPlant& p_;
  PointFunctionPtr f_;
  std::unique_ptr<FunctionWorkspace> ws_;
  int nq_, nm_, nr_, nx_, ne_, na_;  // ne_: tendon-force states (elastic tendons)
  double a_, wa_, wr_;
  Eigen::VectorXd qref_, wq_;
  std::vector<bool> fixed_;
  Eigen::MatrixXd M0_;
  std::vector<std::pair<int, int>> col_;  // z index -> w index (and a second w index or -1)
  std::vector<int> zof_;                  // w index -> z index or -1
  SparsityPattern jac_;
  std::vector<double> w_, y_, jv_, start_;
};

}  // namespace

int verticalCoordinate(const MusculoskeletalSetup& s, const Eigen::VectorXd& q) {
  if (s.model.contacts.empty()) return -1;
  const std::vector<double> c0 = clearances(s, q);
  const double d = 1e-3;
  for (int j = 0; j < q.size(); ++j) {
    Eigen::VectorXd qq = q;
    qq[j] += d;
    const std::vector<double> c1 = clearances(s, qq);
    bool vertical = true;
    for (size_t k = 0; k < c0.size() && vertical; ++k)
      vertical = std::abs(c1[k] - c0[k] - d) < 1e-9;
    if (vertical) return j;
  }
  return -1;
}

double lowestContactClearance(const MusculoskeletalSetup& s, const Eigen::VectorXd& q) {
  const std::vector<double> c = clearances(s, q);
  if (c.empty()) throw InputError("the model has no ground contacts");
  return *std::min_element(c.begin(), c.end());
}

Eigen::VectorXd lowerOntoGround(const MusculoskeletalSetup& s, Eigen::VectorXd q,
                                double penetration) {
  if (s.model.contacts.empty()) throw InputError("the model has no ground contacts");
  const int j = verticalCoordinate(s, q);
  if (j < 0)
    throw InputError("no coordinate translates the model vertically (a free or planar root "
                     "joint is needed to lower it onto the ground)");
  q[j] -= lowestContactClearance(s, q) + penetration;
  return q;
}

Eigen::VectorXd lowerToCarryWeight(const MusculoskeletalSetup& s, Eigen::VectorXd q) {
  q = lowerOntoGround(s, q, 0.0);
  const int j = verticalCoordinate(s, q);
  const auto& p = *s.plant;
  const PointFunctionPtr f = p.outputs({"grf/total/y"});
  auto ws = f->createWorkspace();
  const auto pl = p.pointLayout();
  std::vector<double> w(pl.size(), 0.0);
  const double weight = p.totalMass() * s.model.gravity.norm();
  const auto force = [&](double qj) {
    for (int i = 0; i < q.size(); ++i) w[pl.x(i)] = q[i];
    w[pl.x(j)] = qj;
    double fy = 0.0;
    f->eval(ws.get(), w.data(), &fy);
    return fy;
  };
  // bracket: touching (force ~ 0) and 5 cm deeper (far more than the weight for stiff contacts)
  double hi = q[j], lo = q[j] - 0.05;
  if (force(lo) < weight) return q;  // soft contacts: leave it touching
  for (int it = 0; it < 200 && hi - lo > 1e-13; ++it) {
    const double mid = 0.5 * (lo + hi);
    (force(mid) > weight ? lo : hi) = mid;
  }
  q[j] = 0.5 * (lo + hi);
  return q;
}

StaticEquilibriumResult solveStaticEquilibrium(const MusculoskeletalSetup& s,
                                               const StaticEquilibriumOptions& o) {
  const auto& p = *s.plant;
  const int nq = p.numCoordinates(), nm = p.numMuscles();
  double a = o.activation;
  if (a < 0.0) a = nm > 0 ? p.states()[2 * nq].bounds.lower : 0.0;
  Eigen::VectorXd q0 = o.q_start;
  if (q0.size() == 0) q0 = lowerToCarryWeight(s, s.skeleton.defaultCoordinates());
  if (o.x_start.size() != 0 && o.x_start.size() != p.numStates())
    throw InputError("static equilibrium: x_start needs " + std::to_string(p.numStates()) +
                     " values");
  if (q0.size() != nq) throw InputError("static equilibrium: q_start needs " + std::to_string(nq) +
                                        " coordinates");
  bodies::SkeletonWorkspace<double> ws(s.skeleton);
  Eigen::MatrixXd M0(nq, nq);
  bodies::massMatrix(s.skeleton, ws, bodies::InVector<double>(q0), bodies::OutMatrix<double>(M0));

  Eigen::VectorXd wq = o.pose_weights;
  if (wq.size() == 0) wq = Eigen::VectorXd::Constant(nq, o.pose_weight);
  if (wq.size() != nq)
    throw InputError("static equilibrium: pose_weights needs " + std::to_string(nq) + " values");
  StaticNlp nlp(s, o, a, q0, wq, M0);
  IpoptSolver solver(o.ipopt);
  solver.progress_sink = [](const std::string&) {};
  const NlpResult r = solver.solve(nlp);

  StaticEquilibriumResult out;
  out.converged = r.converged();
  out.status = toString(r.status);
  if (r.status == SolveStatus::Failed) out.status += " (" + r.ipopt_message + ")";
  out.iterations = r.iterations;
  out.objective = r.objective;
  std::vector<double> z = r.z;
  if (static_cast<int>(z.size()) != nlp.numVariables()) {
    z.assign(nlp.numVariables(), 0.0);
    nlp.startPoint(z.data());
  }
  const auto& w = nlp.load(z.data());
  const auto pl = p.pointLayout();
  out.x = Eigen::Map<const Eigen::VectorXd>(w.data() + 1, pl.nx);
  out.u = Eigen::Map<const Eigen::VectorXd>(w.data() + 1 + pl.nx, pl.nu);
  std::vector<double> y(pl.nx);
  auto fws = p.dynamics()->createWorkspace();
  p.dynamics()->eval(fws.get(), w.data(), y.data());
  const Eigen::Map<const Eigen::VectorXd> qdd(y.data() + nq, nq);
  out.max_acceleration = qdd.cwiseAbs().maxCoeff();
  out.max_generalised_residual = (M0 * qdd).cwiseAbs().maxCoeff();
  out.max_activation = nm ? out.x.segment(2 * nq, nm).maxCoeff() : 0.0;
  for (int i = 2 * nq + nm; i < pl.nx; ++i)  // tendon-force states (elastic tendons)
    out.max_tendon_rate = std::max(out.max_tendon_rate, std::abs(y[i]));
  return out;
}

}  // namespace dynopt::tasks
