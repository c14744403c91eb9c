/// \file musculoskeletal_options.cpp
#include "bodies/models/musculoskeletal_options.hpp"

#include "engine/core/error.hpp"
#include "engine/core/names.hpp"

namespace dynopt {

void ConfigTraits<bodies::MetabolicModel>::read(const ConfigNode& n, bodies::MetabolicModel& v,
                                                const std::string& path, ReadContext& ctx) {
  if (!n.isScalar()) failType(n, path, "a text value");
  for (const auto& [e, name] : EnumNames<bodies::MetabolicModel>::names)
    if (n.scalar() == name) {
      v = e;
      return;
    }
  const std::string what = "unknown model '" + n.scalar() + "'" +
                           didYouMean(n.scalar(), {"bhargava2004", "umberger2003"}) +
                           "; expected bhargava2004, umberger2003 or \"\" (the model's)";
  if (ctx.marks && ctx.marks->has(path)) ctx.marks->fail(path, what);  // at the key
  failAt(n.mark(), path, what);
}

}  // namespace dynopt

namespace dynopt::bodies {

MetabolicModel metabolicModelNamed(const std::string& name) {
  for (const auto& [e, n] : EnumNames<MetabolicModel>::names)
    if (name == n && e != MetabolicModel::ModelFile) return e;
  throw InputError("metabolic model '" + name + "': expected bhargava2004 or umberger2003");
}

void MusculoskeletalPlantOptions::validate(const ConfigChecker& c) const {
  for (size_t k = 0; k < reserve_coordinates.size(); ++k)
    if (reserve_coordinates[k].empty())
      c.fail("reserve_coordinates[" + std::to_string(k) + "]", "must not be empty");
  for (size_t k = 0; k < rigid_tendons.size(); ++k)
    if (rigid_tendons[k].empty())
      c.fail("rigid_tendons[" + std::to_string(k) + "]", "must not be empty");
  for (size_t k = 0; k < passive_scaling.muscles.size(); ++k)
    if (passive_scaling.muscles[k].empty())
      c.fail("passive_scaling.muscles[" + std::to_string(k) + "]", "must not be empty");
  if (passive_scaling.muscles.empty() && passive_scaling.factor != 1.0)
    c.fail("passive_scaling.factor", "scales no muscle: passive_scaling.muscles is empty");
  // (the default value is allowed: config.resolved.yaml writes every key and must read back)
  if (c.given("acceleration_bound") && !implicit_multibody &&
      acceleration_bound != MusculoskeletalPlantOptions{}.acceleration_bound)
    c.fail("acceleration_bound", "is only used with implicit_multibody: true");
  if (c.given("implicit_residual_scale") && !implicit_multibody &&
      implicit_residual_scale != MusculoskeletalPlantOptions{}.implicit_residual_scale)
    c.fail("implicit_residual_scale", "is only used with implicit_multibody: true");
}

}  // namespace dynopt::bodies
