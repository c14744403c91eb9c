#pragma once
/// \file functions.hpp
/// Generic, task-agnostic point functions used to build costs and constraints from names:
/// affine combinations of inputs, sums of powers, and an adapter that evaluates a point
/// function of w = [t, x, u, p] at the initial or final point of the endpoint input e.
#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/enum_names.hpp"
#include "engine/function/point_function.hpp"
#include "engine/ocp/plant.hpp"

namespace dynopt {

/// One output row: constant + sum coef * w[index].
struct LinearRow {
  double constant = 0.0;
  std::vector<std::pair<int, double>> terms;
};

/// y = affine function of the inputs (exact, zero Hessian).
PointFunctionPtr makeLinearFunction(int num_inputs, std::vector<LinearRow> rows,
                                    std::string name);

/// One term of a sum of powers: coef * |w[index] - target|^exponent, smoothed as
/// coef * ((w - target)^2 + eps^2)^(exponent/2) - coef * eps^exponent when eps > 0
/// (eps = 0 requires an even integer exponent).
struct PowerTerm {
  int index;
  double coef = 1.0;
  double target = 0.0;
};
PointFunctionPtr makePowerSum(int num_inputs, std::vector<PowerTerm> terms, double exponent,
                              double eps, std::string name);

enum class EndpointSide { Initial, Final };
template <>
struct EnumNames<EndpointSide> {
  static constexpr std::array<std::pair<EndpointSide, std::string_view>, 2> names{
      {{EndpointSide::Initial, "initial"}, {EndpointSide::Final, "final"}}};
};
/// g(e) = f(w(e)) with w = [t0|tf, x0|xf, u0|uf, p] taken from the endpoint input e.
PointFunctionPtr atEndpoint(const PointFunctionPtr& f, const EndpointLayout& el,
                            EndpointSide side);

/// Picks outputs `which` of f, each multiplied by `coef` (same size), as a new function.
PointFunctionPtr selectOutputs(const PointFunctionPtr& f, std::vector<int> which,
                               std::vector<double> coef);

}  // namespace dynopt
