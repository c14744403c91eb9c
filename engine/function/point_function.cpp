#include "engine/function/point_function.hpp"

namespace dynopt {

void PointFunction::setDenseSparsity() {
  jac_sparsity_.clear();
  for (int i = 0; i < num_outputs_; ++i)
    for (int j = 0; j < num_inputs_; ++j) jac_sparsity_.emplace_back(i, j);
  hess_sparsity_.clear();
  for (int i = 0; i < num_inputs_; ++i)
    for (int j = 0; j <= i; ++j) hess_sparsity_.emplace_back(i, j);
}

}  // namespace dynopt
