#include "engine/transcription/collocation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/core/names.hpp"
#include "engine/transcription/scaling.hpp"

namespace dynopt {

std::vector<bool> controlsOnPoints(const Problem& problem, const CollocationOptions& opt) {
  std::vector<bool> on(problem.nu(), opt.controls == ControlMode::MeshPoints);
  for (int c = 0; c < problem.nu(); ++c)
    for (const auto& g : opt.mesh_controls)
      if (globMatch(g, problem.controls[c].name)) on[c] = true;
  return on;
}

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
  VariableLayout& L = vars_;
  if (problem_.time.isFree()) {
    double s, o;
    scaleFromBounds(problem_.time.final, 1.0, s, o);
    L.tf = nlp.addVariable("time/final", problem_.time.final.lower, problem_.time.final.upper,
                           problem_.time.guess(), s, o);
  }
  // Variables are interleaved point by point (x_i, u_i), which keeps the KKT matrix banded in
  // its natural order; MUMPS's orderings then find less fill (measured faster than grouping all
  // states first).
  auto add = [&](const VariableSpec& v) {
    return nlp.addVariable(v.name, v.bounds.lower, v.bounds.upper, v.guess, v.scale, v.offset);
  };
  const bool mesh_controls = opt_.controls == ControlMode::MeshPoints;
  const std::vector<bool> on_points = controlsOnPoints(problem_, opt_);
  const bool mixed = !mesh_controls && !opt_.mesh_controls.empty();
  L.controls = mixed ? ControlLayout(problem_, npts, opt_.control_nodes, on_points)
               : mesh_controls
                   ? ControlLayout(problem_, ControlLayout::Kind::Points, npts)
                   : ControlLayout(problem_, ControlLayout::Kind::Nodes, opt_.control_nodes);
  L.state_tau = tau_;
  L.states.assign(npts, std::vector<int>(nx));
  for (int i = 0; i < npts; ++i) {
    for (int s = 0; s < nx; ++s) {
      const VariableInfo& v = problem_.states[s];
      VariableSpec x{v.name + "@" + std::to_string(i), v.bounds, midpointGuess(v, tau_[i])};
      if (i == 0) x.bounds = x.bounds.intersect(v.initial);
      if (i == npts - 1) x.bounds = x.bounds.intersect(v.final);
      scaleFromBounds(v.bounds, v.scale, x.scale, x.offset);
      L.states[i][s] = add(x);
    }
    L.controls.addSlot(ControlLayout::Kind::Points, i, add);
  }
  for (int m = 0; m < opt_.control_nodes && !mesh_controls; ++m)
    L.controls.addSlot(ControlLayout::Kind::Nodes, m, add);
  for (int l = 0; l < np; ++l) {
    const auto& v = problem_.parameters[l];
    double sc, of;
    scaleFromBounds(v.bounds, v.scale, sc, of);
    L.parameters.push_back(nlp.addVariable(v.name, v.bounds.lower, v.bounds.upper,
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
        nlp.addLinear(a, nlp.var(L.states[k + 1][s]) + (-1.0) * nlp.var(L.states[k][s]));
        nlp.addTerm(a, fe[k], s, -0.5 * h);
        nlp.addTerm(a, fe[k + 1], s, -0.5 * h);
        nlp.addConstraintRow(a, "defect/" + nm + "@" + std::to_string(k), 0.0, 0.0);
      } else {
        const int i0 = 2 * k, im = 2 * k + 1, i1 = 2 * k + 2;
        const int a = nlp.addAggregate(rs);  // Hermite interpolation
        nlp.addLinear(a, nlp.var(L.states[im][s]) + (-0.5) * nlp.var(L.states[i0][s]) +
                             (-0.5) * nlp.var(L.states[i1][s]));
        nlp.addTerm(a, fe[i0], s, (-1.0 / 8.0) * h);
        nlp.addTerm(a, fe[i1], s, (1.0 / 8.0) * h);
        nlp.addConstraintRow(a, "interpolation/" + nm + "@" + std::to_string(k), 0.0, 0.0);
        const int b = nlp.addAggregate(rs);  // Simpson defect
        nlp.addLinear(b, nlp.var(L.states[i1][s]) + (-1.0) * nlp.var(L.states[i0][s]));
        nlp.addTerm(b, fe[i0], s, (-1.0 / 6.0) * h);
        nlp.addTerm(b, fe[im], s, (-4.0 / 6.0) * h);
        nlp.addTerm(b, fe[i1], s, (-1.0 / 6.0) * h);
        nlp.addConstraintRow(b, "defect/" + nm + "@" + std::to_string(k), 0.0, 0.0);
      }
    }
    if (hs && opt_.interpolate_control_midpoints)
      for (int j = 0; j < L.controls.numFree(); ++j) {
        const ControlLayout& cl = L.controls;
        if (cl.kind(j) != ControlLayout::Kind::Points) continue;
        const int a = nlp.addAggregate(1.0);
        nlp.addLinear(a, nlp.var(cl.var(2 * k + 1, j)) + (-0.5) * nlp.var(cl.var(2 * k, j)) +
                             (-0.5) * nlp.var(cl.var(2 * k + 2, j)));
        nlp.addConstraintRow(a, "control_midpoint/" + cl.freeInfo(j).name, 0.0, 0.0);
      }
  }

  // ---- path constraints at mesh points ----------------------------------------------------
  for (const auto& pc : problem_.path_constraints)
    for (int k = 0; k <= (pc.at_final ? N : N - 1); ++k) {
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
    ein[el.x0(s)] = nlp.var(L.states.front()[s]);
    ein[el.xf(s)] = nlp.var(L.states.back()[s]);
  }
  for (int j = 0; j < nu; ++j) {
    ein[el.u0(j)] = controlExpr(0, j);
    ein[el.uf(j)] = controlExpr(npts - 1, j);
  }
  for (int l = 0; l < np; ++l) ein[el.p(l)] = nlp.var(L.parameters[l]);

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
  return vars_.tf >= 0 ? nlp_->physical(z, vars_.tf) : problem_.time.final.lower;
}
double DirectCollocation::finalTime(const double* z) const { return tf(z); }

Affine DirectCollocation::timeAt(double tau) const {
  const double t0 = problem_.time.initial;
  if (vars_.tf < 0) return Affine::constant(t0 + tau * (problem_.time.final.lower - t0));
  return Affine::constant((1.0 - tau) * t0) + tau * nlp_->var(vars_.tf);
}

Affine DirectCollocation::stepH() const {
  const double invN = 1.0 / opt_.intervals;
  return invN * (timeAt(1.0) + Affine::constant(-problem_.time.initial));
}

Affine DirectCollocation::controlExpr(int point, int j) const {
  const ControlTerms t = vars_.controls.terms(j, tau_[point]);
  Affine e = t.terms[0].weight * nlp_->var(t.terms[0].var);
  if (t.count > 1) e += t.terms[1].weight * nlp_->var(t.terms[1].var);
  return e;
}

std::vector<Affine> DirectCollocation::pointInputs(int i) const {
  const PointLayout pl = problem_.pointLayout();
  std::vector<Affine> in(pl.size());
  in[pl.t()] = timeAt(tau_[i]);
  for (int s = 0; s < pl.nx; ++s) in[pl.x(s)] = nlp_->var(vars_.states[i][s]);
  for (int j = 0; j < pl.nu; ++j) in[pl.u(j)] = controlExpr(i, j);
  for (int l = 0; l < pl.np; ++l) in[pl.p(l)] = nlp_->var(vars_.parameters[l]);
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
    for (int s = 0; s < nx; ++s) tr.states(i, s) = nlp_->physical(z, vars_.states[i][s]);
    for (int j = 0; j < nu; ++j) {
      const Affine a = controlExpr(i, j);
      double v = a.c;
      for (const auto& [col, coef] : a.a) v += coef * z[col];
      tr.controls(i, j) = v;
    }
  }
  tr.parameters.resize(np);
  for (int l = 0; l < np; ++l) tr.parameters(l) = nlp_->physical(z, vars_.parameters[l]);
  return tr;
}

void DirectCollocation::setGuess(const Trajectory& g) {
  std::vector<double> z(nlp_->numVariables());
  nlp_->startPoint(z.data());
  applyGuess(g, problem_, vars_, *nlp_,
             [&](int j, double v) { return nlp_->scaledFromPhysical(j, v); }, z);
  nlp_->setStartPoint(z);
}

std::string DirectCollocation::layoutSummary() const {
  std::ostringstream os;
  const bool hs = opt_.scheme == CollocationScheme::HermiteSimpson;
  os << (hs ? "hermite_simpson" : "trapezoidal") << ", " << opt_.intervals << " intervals, "
     << tau_.size() << " collocation points\n";
  os << "  variables:   " << nlp_->numVariables() << " (states " << problem_.nx() << " x "
     << tau_.size() << ", " << vars_.controls.summary();
  os << ", parameters " << problem_.np() << (vars_.tf >= 0 ? ", final time 1" : "") << ")\n";
  os << "  constraints: " << nlp_->numConstraints() << "\n";
  os << "  Jacobian non-zeros: " << nlp_->jacobianStructure().size() << "\n";
  if (nlp_->hasHessian())
    os << "  Hessian non-zeros (lower triangle): " << nlp_->hessianStructure().size() << "\n";
  return os.str();
}

}  // namespace dynopt
