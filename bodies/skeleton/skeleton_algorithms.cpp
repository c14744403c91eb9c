/// \file skeleton_algorithms.cpp
/// The only translation unit that compiles the skeleton templates, for double, Dual and Dual2.
#include "bodies/skeleton/skeleton_algorithms_impl.hpp"

namespace dynopt::bodies {

template struct SkeletonWorkspace<double>;
template struct SkeletonWorkspace<Dual>;
template struct SkeletonWorkspace<Dual2>;

DYNOPT_SKELETON_INSTANTIATE(, double)
DYNOPT_SKELETON_INSTANTIATE(, Dual)
DYNOPT_SKELETON_INSTANTIATE(, Dual2)

}  // namespace dynopt::bodies
