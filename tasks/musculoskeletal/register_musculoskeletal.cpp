/// \file register_musculoskeletal.cpp
#include "tasks/musculoskeletal/register_musculoskeletal.hpp"

#include <filesystem>

#include "engine/config/registry.hpp"
#include "engine/config/task_config.hpp"
#include "engine/core/names.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"

namespace dynopt::tasks {

MusculoskeletalSetup buildMusculoskeletalSetup(const MusculoskeletalPlantConfig& c,
                                               const PlantContext& ctx) {
  namespace fs = std::filesystem;
  fs::path file(c.model.path);
  if (file.is_relative()) file = ctx.base_dir / file;
  std::error_code ec;
  if (!fs::exists(file, ec))
    ctx.fail("model", "model file '" + file.string() + "' does not exist");
  if (!fs::is_regular_file(file, ec))
    ctx.fail("model", "'" + file.string() + "' is not a model file");
  MusculoskeletalSetup s;
  try {
    s = loadMusculoskeletalSetup(file.string(), c.options());
  } catch (const InputError& e) {
    // the plant's "rigid_tendons[k]: ..." errors belong to that key of the task file
    const std::string what = e.what();
    const auto close = what.find("]: ");
    if (what.rfind("rigid_tendons[", 0) != 0 || close == std::string::npos) throw;
    ctx.fail(what.substr(0, close + 1), what.substr(close + 3));
  }
  // every reserve glob must name at least one coordinate
  const auto names = s.skeleton.coordinateNames();
  for (size_t k = 0; k < c.reserve_coordinates.size(); ++k) {
    bool any = false;
    for (const auto& n : names) any = any || globMatch(c.reserve_coordinates[k], n);
    if (!any)
      ctx.fail("reserve_coordinates[" + std::to_string(k) + "]",
               "no coordinate matches '" + c.reserve_coordinates[k] + "'" +
                   didYouMean(c.reserve_coordinates[k], names));
  }
  return s;
}

PlantPtr buildMusculoskeletalPlant(const MusculoskeletalPlantConfig& c, const PlantContext& ctx) {
  return buildMusculoskeletalSetup(c, ctx).plant;
}

void registerMusculoskeletal(RegistrySet& reg) {
  plantRegistry(reg).add<MusculoskeletalPlantConfig>(
      "musculoskeletal",
      "skeleton + Hill muscles (elastic tendons) + ground contacts from a model YAML file: states "
      "q/ v/ a/ ft/, controls e/ and tau/ reserves; outputs com, apex height, grf, markers, body "
      "separations, muscle forces, metabolic rates",
      buildMusculoskeletalPlant);
}

}  // namespace dynopt::tasks
