#include "engine/function/nlp.hpp"

namespace dynopt {

const SparsityPattern& Nlp::hessianStructure() const {
  static const SparsityPattern empty;
  return empty;
}

void Nlp::hessianValues(const double*, double, const double*, double*) {
  throw InternalError("this NLP has no exact Hessian; use hessian: limited_memory");
}

}  // namespace dynopt
