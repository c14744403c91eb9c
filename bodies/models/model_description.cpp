#include "bodies/models/model_description.hpp"

namespace dynopt::bodies {

SkeletonModel ModelDescription::buildSkeleton() const {
  SkeletonBuilder b;
  b.setGravity(gravity);
  for (const auto& e : bodies) b.addBody(e.body, e.parent, e.joint);
  return b.build();
}

}  // namespace dynopt::bodies
