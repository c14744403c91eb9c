#include "engine/config/task_config.hpp"

#include <cmath>

#include "engine/config/config_loader.hpp"
#include "engine/core/version.hpp"

namespace dynopt {

void BuildLocation::fail(const std::string& rel, const std::string& what) const {
  const std::string p = sub(rel);
  if (!marks) throw InputError(p.empty() ? what : p + ": " + what);
  marks->fail(p, what);
}

std::string BuildLocation::sub(const std::string& rel) const {
  if (rel.empty()) return path;
  if (rel.front() == '[' || path.empty()) return path + rel;
  return path + "." + rel;
}

void createTaskRegistries(RegistrySet& reg) {
  reg.registry<PlantPtr, PlantContext>("plant");
  reg.registry<CostTerm, GoalContext>("cost");
  reg.registry<PathConstraint, GoalContext>("path_constraint");
  reg.registry<EndpointConstraint, GoalContext>("endpoint_constraint");
  reg.registry<PointConstraint, GoalContext>("point_constraint");
  reg.registry<TranscriptionPtr, TranscriptionContext>("transcription");
  reg.registry<IpoptOptions, SolverContext>("solver");
}

namespace {
/// The registry of one kind, after all task registries exist (so they keep their order).
template <class Product, class Context>
Registry<Product, Context>& taskRegistry(RegistrySet& reg, const char* kind) {
  createTaskRegistries(reg);
  return reg.registry<Product, Context>(kind);
}
}  // namespace

PlantRegistry& plantRegistry(RegistrySet& reg) {
  return taskRegistry<PlantPtr, PlantContext>(reg, "plant");
}
CostRegistry& costRegistry(RegistrySet& reg) {
  return taskRegistry<CostTerm, GoalContext>(reg, "cost");
}
PathConstraintRegistry& pathConstraintRegistry(RegistrySet& reg) {
  return taskRegistry<PathConstraint, GoalContext>(reg, "path_constraint");
}
EndpointConstraintRegistry& endpointConstraintRegistry(RegistrySet& reg) {
  return taskRegistry<EndpointConstraint, GoalContext>(reg, "endpoint_constraint");
}
PointConstraintRegistry& pointConstraintRegistry(RegistrySet& reg) {
  return taskRegistry<PointConstraint, GoalContext>(reg, "point_constraint");
}
TranscriptionRegistry& transcriptionRegistry(RegistrySet& reg) {
  return taskRegistry<TranscriptionPtr, TranscriptionContext>(reg, "transcription");
}
SolverRegistry& solverRegistry(RegistrySet& reg) {
  return taskRegistry<IpoptOptions, SolverContext>(reg, "solver");
}

void TimeConfig::validate(const ConfigChecker& c) const {
  if (!std::isfinite(initial)) c.fail("initial", "must be finite");
  if (!std::isfinite(final.upper) || !std::isfinite(final.lower))
    c.fail("final", "must be finite (give [lo, hi] with finite ends for a free final time)");
  if (final.lower <= initial)
    c.fail("final", "the final time (" + formatNumber(final.lower) +
                        " s) must be greater than the initial time (" + formatNumber(initial) +
                        " s)");
  if (final_guess && (*final_guess < final.lower || *final_guess > final.upper))
    c.fail("final_guess", "must lie within the final time bounds [" + formatNumber(final.lower) +
                              ", " + formatNumber(final.upper) + "] s");
}

TimeSpec TimeConfig::spec() const {
  TimeSpec t;
  t.initial = initial;
  t.final = final.bounds();
  if (final_guess) t.final_guess = *final_guess;
  return t;
}

void GuessConfig::validate(const ConfigChecker& c) const {
  if (!file.empty() && !result.empty())
    c.fail("result", "give either 'file' or 'result', not both");
  if (perturb.amplitude > 0.0 && file.empty() && result.empty())
    c.fail("perturb.amplitude", "perturbs a guess file or result; neither is given");
}

void TiedControlConfig::validate(const ConfigChecker& c) const {
  if (sign != 1.0 && sign != -1.0) c.fail("sign", "must be 1 or -1 (u_to = sign * u_from)");
}

void TaskConfig::validate(const ConfigChecker& c) const {
  if (name.empty()) c.fail("name", "must not be empty");
  for (char ch : name)
    if (ch == '/' || ch == '\\' || ch == '\n')
      c.fail("name", "must not contain '/', '\\' or line breaks (it names a folder)");
}

LoadedTask readTask(const ConfigNode& root, const RegistrySet& reg,
                    const std::filesystem::path& file) {
  LoadedTask t;
  t.file = file;
  t.marks.setFallback(SourceMark{file.string(), root.mark().known() ? 1 : 0, 1});
  ReadContext ctx{&reg, &t.marks};
  t.config = readConfig<TaskConfig>(root, ctx);
  if (t.config.output.dir.empty()) t.config.output.dir = "results/" + t.config.name;
  return t;
}

LoadedTask loadTask(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                    const RegistrySet& reg) {
  const ConfigNode root = loadConfig(file, overrides);
  return readTask(root, reg, file);
}

std::string resolvedYaml(const TaskConfig& task) {
  std::string s = "# Fully resolved dynopt task (dynopt " + std::string(dynoptVersion()) +
                  "): every default filled in, includes and --set applied.\n"
                  "# Rerun with: dynopt run config.resolved.yaml -o NEW_DIR\n";
  return s + emitYaml(writeStruct(task));
}

SchemaRows taskSchema(const RegistrySet& reg) { return schemaOf<TaskConfig>(&reg); }

}  // namespace dynopt
