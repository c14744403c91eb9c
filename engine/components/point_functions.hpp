#pragma once
/// \file point_functions.hpp
/// Point-function combinators used by the registered costs and constraints (exact first and
/// second derivatives, declared sparsity).
#include <string>
#include <vector>

#include "engine/function/point_function.hpp"

namespace dynopt {

/// y = [f_1(w); f_2(w); ...] (all parts take the same input w).
PointFunctionPtr makeStack(std::vector<PointFunctionPtr> parts, std::string name);

/// y = coef * sum_i g_i(w)^2 (scalar). Exact Hessian
/// coef * sum_i 2 (grad g_i grad g_i^T + g_i hess g_i) when g has a Hessian.
PointFunctionPtr makeSumOfSquares(PointFunctionPtr g, double coef, std::string name);

}  // namespace dynopt
