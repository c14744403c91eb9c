#include "engine/transcription/collocation.hpp"

#include "engine/core/names.hpp"
#include "engine/transcription/scaling.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dynopt {


DirectCollocation::DirectCollocation(const Problem& problem, const CollocationOptions& opt)
    : problem_(problem), opt_(opt), nlp_(std::make_unique<AffineNlp>()) {
  problem_.validate();
  const int N = opt_.intervals;
  if (N < 1) throw InputError("transcription.intervals must be >= 1");
  if (opt_.controls == ControlMode::Nodes && opt_.control_nodes < 2)
    throw InputError("transcription.control_nodes must be >= 2");
  const bool hs = opt_.scheme == CollocationScheme::HermiteSimpson;
  mid_stride_ = hs ? 2 : 1;
  const int npts = hs ? 2 * N + 1 : N + 1;
  const int nx = problem_.nx(), nu = problem_.nu(), np = problem_.np();
  AffineNlp& nlp = *nlp_;

  tau_.resize(npts);
  for (int i = 0; i < npts; ++i) tau_[i] = static_cast<double>(i) / (npts - 1);
  for (int k = 0; k <= N; ++k) mesh_point_.push_back(k * mid_stride_);

  // ---- variables --------------------------------------------------------------------------
  if (problem_.time.isFree()) {
    double s, o;
    scaleFromBounds(problem_.time.final, 1.0, s, o);
    tf_var_ = nlp.addVariable("time/final", problem_.time.final.lower,
                              problem_.time.final.upper, problem_.time.guess(), s, o);
  }
  // Variables are interleaved point by point (x_i, u_i), which keeps the KKT matrix banded in
  // its natural order; MUMPS's orderings then find less fill (measured faster than grouping all
  // states first).
  // One scaled NLP variable for v at normalised time tau; `first` / `last` add the initial /
  // final bounds.
  auto addVar = [&](const VariableInfo& v, const std::string& name, double tau, bool first,
                    bool last) {
    Bounds b = v.bounds;
    if (first) b = b.intersect(v.initial);
    if (last) b = b.intersect(v.final);
    double sc, of;
    scaleFromBounds(v.bounds, v.scale, sc, of);
    return nlp.addVariable(name, b.lower, b.upper, midpointGuess(v, tau), sc, of);
  };
  xv_.assign(npts, std::vector<int>(nx));
  if (opt_.controls == ControlMode::MeshPoints) uv_.assign(npts, std::vector<int>(nu));
  for (int i = 0; i < npts; ++i) {
    const std::string at = "@" + std::to_string(i);
    for (int s = 0; s < nx; ++s)
      xv_[i][s] = addVar(problem_.states[s], problem_.states[s].name + at, tau_[i], i == 0,
                         i == npts - 1);
    if (opt_.controls != ControlMode::MeshPoints) continue;
    for (int j = 0; j < nu; ++j)
      uv_[i][j] = addVar(problem_.controls[j], problem_.controls[j].name + at, tau_[i], i == 0,
                         i == npts - 1);
  }
  if (opt_.controls == ControlMode::Nodes) {
    const int M = opt_.control_nodes;
    nodes_.assign(M, std::vector<int>(nu));
    for (int m = 0; m < M; ++m)
      for (int j = 0; j < nu; ++j)
        nodes_[m][j] = addVar(problem_.controls[j],
                              problem_.controls[j].name + "#node" + std::to_string(m),
                              static_cast<double>(m) / (M - 1), m == 0, m == M - 1);
  }
  for (int l = 0; l < np; ++l) {
    const auto& v = problem_.parameters[l];
    double sc, of;
    scaleFromBounds(v.bounds, v.scale, sc, of);
    pv_.push_back(nlp.addVariable(v.name, v.bounds.lower, v.bounds.upper,
                                  midpointGuess(v, 0.0), sc, of));
  }

  // ---- dynamics at every point ------------------------------------------------------------
  const PointFunctionPtr f = problem_.plant->dynamics();
  DYNOPT_ASSERT(f->numInputs() == problem_.pointLayout().size() && f->numOutputs() == nx,
                "plant dynamics has the wrong size");
  std::vector<int> fe(npts);
  for (int i = 0; i < npts; ++i) fe[i] = nlp.addEval(f, pointInputs(i));
  const Affine h = stepH();
  auto stateScale = [&](int s) {
    double sc, of;
    scaleFromBounds(problem_.states[s].bounds, problem_.states[s].scale, sc, of);
    return sc;
  };
  for (int k = 0; k < N; ++k) {
    for (int s = 0; s < nx; ++s) {
      const double rs = 1.0 / stateScale(s);
      const std::string nm = problem_.states[s].name;
      if (!hs) {
        const int a = nlp.addAggregate(rs);
        nlp.addLinear(a, nlp.var(xv_[k + 1][s]) + (-1.0) * nlp.var(xv_[k][s]));
        nlp.addTerm(a, fe[k], s, -0.5 * h);
        nlp.addTerm(a, fe[k + 1], s, -0.5 * h);
        nlp.addConstraintRow(a, "defect/" + nm + "@" + std::to_string(k), 0.0, 0.0);
      } else {
        const int i0 = 2 * k, im = 2 * k + 1, i1 = 2 * k + 2;
        const int a = nlp.addAggregate(rs);  // Hermite interpolation
        nlp.addLinear(a, nlp.var(xv_[im][s]) + (-0.5) * nlp.var(xv_[i0][s]) +
                             (-0.5) * nlp.var(xv_[i1][s]));
        nlp.addTerm(a, fe[i0], s, (-1.0 / 8.0) * h);
        nlp.addTerm(a, fe[i1], s, (1.0 / 8.0) * h);
        nlp.addConstraintRow(a, "interpolation/" + nm + "@" + std::to_string(k), 0.0, 0.0);
        const int b = nlp.addAggregate(rs);  // Simpson defect
        nlp.addLinear(b, nlp.var(xv_[i1][s]) + (-1.0) * nlp.var(xv_[i0][s]));
        nlp.addTerm(b, fe[i0], s, (-1.0 / 6.0) * h);
        nlp.addTerm(b, fe[im], s, (-4.0 / 6.0) * h);
        nlp.addTerm(b, fe[i1], s, (-1.0 / 6.0) * h);
        nlp.addConstraintRow(b, "defect/" + nm + "@" + std::to_string(k), 0.0, 0.0);
      }
    }
    if (hs && opt_.interpolate_control_midpoints && opt_.controls == ControlMode::MeshPoints)
      for (int j = 0; j < nu; ++j) {
        const int a = nlp.addAggregate(1.0);
        nlp.addLinear(a, nlp.var(uv_[2 * k + 1][j]) + (-0.5) * nlp.var(uv_[2 * k][j]) +
                             (-0.5) * nlp.var(uv_[2 * k + 2][j]));
        nlp.addConstraintRow(a, "control_midpoint/" + problem_.controls[j].name, 0.0, 0.0);
      }
  }

  // ---- path constraints at mesh points ----------------------------------------------------
  for (const auto& pc : problem_.path_constraints)
    for (int k = 0; k <= N; ++k) {
      const int e = nlp.addEval(pc.fn, pointInputs(mesh_point_[k]));
      for (int r = 0; r < pc.fn->numOutputs(); ++r) {
        const int a = nlp.addAggregate(1.0);
        nlp.addTerm(a, e, r, Affine::constant(1.0));
        nlp.addConstraintRow(a, "path/" + pc.name + "[" + std::to_string(r) + "]@" +
                                    std::to_string(k), pc.lower[r], pc.upper[r]);
      }
    }

  // ---- point constraints at a given normalised time ---------------------------------------
  for (const auto& pc : problem_.point_constraints) {
    int at = -1;
    for (int i = 0; i < npts; ++i)
      if (std::abs(tau_[i] - pc.tau) < 1e-9) at = i;
    if (at < 0)
      throw InputError("point constraint '" + pc.name + "' at normalised time " +
                       std::to_string(pc.tau) + " is not on the collocation grid; choose "
                       "transcription.intervals so that it is (e.g. even for 0.5)");
    const int e = nlp.addEval(pc.fn, pointInputs(at));
    for (int r = 0; r < pc.fn->numOutputs(); ++r) {
      const int a = nlp.addAggregate(1.0);
      nlp.addTerm(a, e, r, Affine::constant(1.0));
      nlp.addConstraintRow(a, "point/" + pc.name + "[" + std::to_string(r) + "]", pc.lower[r],
                           pc.upper[r]);
    }
  }

  // ---- endpoint input ---------------------------------------------------------------------
  const EndpointLayout el = problem_.endpointLayout();
  std::vector<Affine> ein(el.size());
  ein[el.t0()] = Affine::constant(problem_.time.initial);
  ein[el.tf()] = timeAt(1.0);
  for (int s = 0; s < nx; ++s) {
    ein[el.x0(s)] = nlp.var(xv_.front()[s]);
    ein[el.xf(s)] = nlp.var(xv_.back()[s]);
  }
  for (int j = 0; j < nu; ++j) {
    ein[el.u0(j)] = controlExpr(0, j);
    ein[el.uf(j)] = controlExpr(npts - 1, j);
  }
  for (int l = 0; l < np; ++l) ein[el.p(l)] = nlp.var(pv_[l]);

  for (const auto& ec : problem_.endpoint_constraints) {
    const int e = nlp.addEval(ec.fn, ein);
    for (int r = 0; r < ec.fn->numOutputs(); ++r) {
      const int a = nlp.addAggregate(1.0);
      nlp.addTerm(a, e, r, Affine::constant(1.0));
      nlp.addConstraintRow(a, "endpoint/" + ec.name + "[" + std::to_string(r) + "]",
                           ec.lower[r], ec.upper[r]);
    }
  }

  // ---- costs ------------------------------------------------------------------------------
  for (const auto& c : problem_.costs) {
    const int num = nlp.addAggregate(1.0);
    if (c.kind == CostKind::Integral) {
      for (int i = 0; i < npts; ++i) {
        double wq;
        if (!hs) {
          wq = (i == 0 || i == N) ? 0.5 : 1.0;
        } else {
          wq = (i == 0 || i == npts - 1) ? 1.0 / 6.0 : (i % 2 == 1 ? 4.0 / 6.0 : 2.0 / 6.0);
        }
        const int e = nlp.addEval(c.fn, pointInputs(i));
        nlp.addTerm(num, e, 0, wq * h);
      }
    } else {
      const int e = nlp.addEval(c.fn, ein);
      nlp.addTerm(num, e, 0, Affine::constant(1.0));
    }
    int den = -1;
    if (c.normalise == Normalisation::Duration) {
      den = nlp.addAggregate(1.0);
      nlp.addLinear(den, timeAt(1.0) + Affine::constant(-problem_.time.initial));
    } else if (c.normalise == Normalisation::Displacement) {
      den = nlp.addAggregate(1.0);
      const int e = nlp.addEval(c.displacement, ein);
      nlp.addTerm(den, e, 0, Affine::constant(1.0));
    }
    nlp.addObjective(c.name, c.weight, num, den);
  }
  nlp.finalize();
}

double DirectCollocation::tf(const double* z) const {
  return tf_var_ >= 0 ? nlp_->physical(z, tf_var_) : problem_.time.final.lower;
}
double DirectCollocation::finalTime(const double* z) const { return tf(z); }

Affine DirectCollocation::timeAt(double tau) const {
  const double t0 = problem_.time.initial;
  if (tf_var_ < 0) return Affine::constant(t0 + tau * (problem_.time.final.lower - t0));
  return Affine::constant((1.0 - tau) * t0) + tau * nlp_->var(tf_var_);
}

Affine DirectCollocation::stepH() const {
  const double invN = 1.0 / opt_.intervals;
  return invN * (timeAt(1.0) + Affine::constant(-problem_.time.initial));
}

Affine DirectCollocation::controlExpr(int point, int j) const {
  if (opt_.controls == ControlMode::MeshPoints) return nlp_->var(uv_[point][j]);
  const int M = opt_.control_nodes;
  const double s = tau_[point] * (M - 1);
  int m = std::min(static_cast<int>(std::floor(s)), M - 2);
  const double a = s - m;
  if (a <= 1e-14) return nlp_->var(nodes_[m][j]);
  if (a >= 1.0 - 1e-14) return nlp_->var(nodes_[m + 1][j]);
  return (1.0 - a) * nlp_->var(nodes_[m][j]) + a * nlp_->var(nodes_[m + 1][j]);
}

std::vector<Affine> DirectCollocation::pointInputs(int i) const {
  const PointLayout pl = problem_.pointLayout();
  std::vector<Affine> in(pl.size());
  in[pl.t()] = timeAt(tau_[i]);
  for (int s = 0; s < pl.nx; ++s) in[pl.x(s)] = nlp_->var(xv_[i][s]);
  for (int j = 0; j < pl.nu; ++j) in[pl.u(j)] = controlExpr(i, j);
  for (int l = 0; l < pl.np; ++l) in[pl.p(l)] = nlp_->var(pv_[l]);
  return in;
}

Trajectory DirectCollocation::unpack(const double* z) const {
  Trajectory tr;
  const int npts = static_cast<int>(tau_.size());
  const int nx = problem_.nx(), nu = problem_.nu(), np = problem_.np();
  for (const auto& v : problem_.states) tr.state_names.push_back(v.name);
  for (const auto& v : problem_.controls) tr.control_names.push_back(v.name);
  for (const auto& v : problem_.parameters) tr.parameter_names.push_back(v.name);
  const double t0 = problem_.time.initial, t1 = tf(z);
  tr.time.resize(npts);
  tr.states.resize(npts, nx);
  tr.controls.resize(npts, nu);
  for (int i = 0; i < npts; ++i) {
    tr.time[i] = t0 + tau_[i] * (t1 - t0);
    for (int s = 0; s < nx; ++s) tr.states(i, s) = nlp_->physical(z, xv_[i][s]);
    for (int j = 0; j < nu; ++j) {
      const Affine a = controlExpr(i, j);
      double v = a.c;
      for (const auto& [col, coef] : a.a) v += coef * z[col];
      tr.controls(i, j) = v;
    }
  }
  tr.parameters.resize(np);
  for (int l = 0; l < np; ++l) tr.parameters(l) = nlp_->physical(z, pv_[l]);
  return tr;
}

void DirectCollocation::setGuess(const Trajectory& g) {
  std::vector<double> z(nlp_->numVariables());
  nlp_->startPoint(z.data());
  const int npts = static_cast<int>(tau_.size());
  if (!g.time.empty() && tf_var_ >= 0) {
    const double t1 =
        std::clamp(g.time.back(), problem_.time.final.lower, problem_.time.final.upper);
    z[tf_var_] = nlp_->scaledFromPhysical(tf_var_, t1);
  }
  // guess times are mapped by normalised time so that guesses of another duration still fit
  const double g0 = g.time.empty() ? 0.0 : g.time.front();
  const double g1 = g.time.empty() ? 1.0 : g.time.back();
  std::vector<double> zl(z.size()), zu(z.size()), gl(nlp_->numConstraints()),
      gu(nlp_->numConstraints());
  nlp_->bounds(zl.data(), zu.data(), gl.data(), gu.data());
  auto put = [&](int var, double v) { z[var] = std::clamp(nlp_->scaledFromPhysical(var, v), zl[var], zu[var]); };
  for (int s = 0; s < problem_.nx(); ++s) {
    const int c = indexOf(g.state_names, problem_.states[s].name);
    if (c < 0) continue;
    for (int i = 0; i < npts; ++i)
      put(xv_[i][s], Trajectory::interpolate(g.time, g.states, c, g0 + tau_[i] * (g1 - g0)));
  }
  for (int j = 0; j < problem_.nu(); ++j) {
    const int c = indexOf(g.control_names, problem_.controls[j].name);
    if (c < 0) continue;
    if (opt_.controls == ControlMode::MeshPoints) {
      for (int i = 0; i < npts; ++i)
        put(uv_[i][j], Trajectory::interpolate(g.time, g.controls, c, g0 + tau_[i] * (g1 - g0)));
    } else {
      const int M = opt_.control_nodes;
      for (int m = 0; m < M; ++m)
        put(nodes_[m][j], Trajectory::interpolate(g.time, g.controls, c,
                                                  g0 + (static_cast<double>(m) / (M - 1)) * (g1 - g0)));
    }
  }
  for (int l = 0; l < problem_.np(); ++l) {
    const int c = indexOf(g.parameter_names, problem_.parameters[l].name);
    if (c >= 0 && c < g.parameters.size()) put(pv_[l], g.parameters(c));
  }
  nlp_->setStartPoint(z);
}

std::string DirectCollocation::layoutSummary() const {
  std::ostringstream os;
  const bool hs = opt_.scheme == CollocationScheme::HermiteSimpson;
  os << (hs ? "hermite_simpson" : "trapezoidal") << ", " << opt_.intervals << " intervals, "
     << tau_.size() << " collocation points\n";
  os << "  variables:   " << nlp_->numVariables() << " (states " << problem_.nx() << " x "
     << tau_.size() << ", controls ";
  if (opt_.controls == ControlMode::MeshPoints)
    os << problem_.nu() << " x " << tau_.size();
  else
    os << problem_.nu() << " x " << opt_.control_nodes << " nodes";
  os << ", parameters " << problem_.np() << (tf_var_ >= 0 ? ", final time 1" : "") << ")\n";
  os << "  constraints: " << nlp_->numConstraints() << "\n";
  os << "  Jacobian non-zeros: " << nlp_->jacobianStructure().size() << "\n";
  if (nlp_->hasHessian())
    os << "  Hessian non-zeros (lower triangle): " << nlp_->hessianStructure().size() << "\n";
  return os.str();
}

double DirectCollocation::maxViolation(const double* z) {
  const int n = nlp_->numVariables(), m = nlp_->numConstraints();
  std::vector<double> zl(n), zu(n), gl(m), gu(m), g(m);
  nlp_->bounds(zl.data(), zu.data(), gl.data(), gu.data());
  nlp_->constraints(z, g.data());
  double v = 0.0;
  for (int i = 0; i < m; ++i) v = std::max({v, gl[i] - g[i], g[i] - gu[i]});
  for (int j = 0; j < n; ++j) v = std::max({v, zl[j] - z[j], z[j] - zu[j]});
  return v;
}

}  // namespace dynopt
