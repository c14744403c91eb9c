/// \file run_folder.cpp
#include "tasks/results/run_folder.hpp"

#include <algorithm>
#include <fstream>

#include "engine/core/error.hpp"
#include "engine/io/table_io.hpp"
#include "tasks/musculoskeletal/register_musculoskeletal.hpp"

namespace fs = std::filesystem;

namespace dynopt::tasks {

namespace {

nlohmann::ordered_json readJsonFile(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw InputError(p.string() + ": cannot open");
  try {
    return nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(p.string() + ": not valid JSON (" + e.what() + ")");
  }
}

/// The folder's config and summary (no plant).
RunFolder readConfigAndSummary(const fs::path& dir, const RegistrySet& reg) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir.string() + ": no such results folder");
  for (const char* f : {"config.resolved.yaml", "summary.json"})
    if (!fs::is_regular_file(dir / f, ec))
      throw InputError(dir.string() + ": no " + f + " (not a dynopt results folder?)");
  {
    std::ifstream in(dir / "config.resolved.yaml");
    std::string first;
    std::getline(in, first);
    if (first.rfind("# dynopt simulate settings", 0) == 0)
      throw InputError(dir.string() +
                       ": a dynopt simulate folder, not a run folder (its states.csv and "
                       "grf.csv hold the simulation)");
  }
  RunFolder r;
  r.dir = dir;
  r.task = loadTask(dir / "config.resolved.yaml", {}, reg);
  r.summary = readJsonFile(dir / "summary.json");
  if (!r.summary.is_object())
    throw InputError((dir / "summary.json").string() + ": expected a JSON object");
  return r;
}

PlantContext plantContext(const RunFolder& r) {
  PlantContext ctx;
  ctx.marks = &r.task.marks;
  ctx.path = "plant";
  ctx.base_dir = r.dir;
  return ctx;
}

}  // namespace

bool RunFolder::has(const std::string& file) const {
  std::error_code ec;
  return fs::is_regular_file(dir / file, ec);
}

std::optional<nlohmann::ordered_json> RunFolder::json(const std::string& file) const {
  if (!has(file)) return std::nullopt;
  return readJsonFile(dir / file);
}

void readTrajectory(RunFolder& r) {
  if (!r.plant) throw InternalError("readTrajectory: the run folder has no plant");
  const Plant& plant = *r.plant;
  std::vector<Table> tables;
  for (const char* f : {"states.csv", "controls.csv"}) {
    const fs::path p = r.dir / f;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      throw InputError(r.dir.string() + ": no " + f + " (not a dynopt results folder?)");
    tables.push_back(readTable(p));
  }
  const auto sn = plant.stateNames(), cn = plant.controlNames();
  // every state must be a column of states.csv, every control one of controls.csv
  const auto require = [&](const Table& t, const std::vector<std::string>& names,
                           const char* file) {
    for (const auto& n : names)
      if (std::find(t.columns.begin(), t.columns.end(), n) == t.columns.end())
        throw InputError((r.dir / file).string() + ": no column '" + n +
                         "' of the plant (the folder does not match its config.resolved.yaml)");
  };
  require(tables[0], sn, "states.csv");
  require(tables[1], cn, "controls.csv");
  if (tables[0].rows() != tables[1].rows())
    throw InputError(r.dir.string() + ": states.csv has " + std::to_string(tables[0].rows()) +
                     " rows but controls.csv " + std::to_string(tables[1].rows()));
  r.trajectory = trajectoryFromTables(tables, sn, cn);
  const auto pn = plant.parameterNames();
  r.trajectory.parameter_names = pn;
  r.trajectory.parameters = Eigen::VectorXd::Zero(static_cast<int>(pn.size()));
  const auto params = r.summary.find("parameters");
  for (size_t l = 0; l < pn.size(); ++l) {
    if (params == r.summary.end() || !params->contains(pn[l]) || !(*params)[pn[l]].is_number())
      throw InputError((r.dir / "summary.json").string() + ": no value of the parameter '" +
                       pn[l] + "' under \"parameters\"");
    r.trajectory.parameters(static_cast<int>(l)) = (*params)[pn[l]].get<double>();
  }
}

RunFolder readRunFolder(const fs::path& dir, const RegistrySet& reg,
                        const RunFolderOptions& options) {
  RunFolder r = readConfigAndSummary(dir, reg);
  if (!options.build_plant) return r;
  const PlantContext ctx = plantContext(r);
  r.plant = reg.get<PlantPtr, PlantContext>().build(r.task.config.plant, ctx, &r.task.marks,
                                                    "plant");
  if (!r.plant) throw InternalError("plant builder returned nothing");
  readTrajectory(r);
  return r;
}

MusculoskeletalRun readMusculoskeletalRun(const fs::path& dir, const RegistrySet& reg) {
  MusculoskeletalRun m;
  m.run = readConfigAndSummary(dir, reg);
  const auto& pc = m.run.task.config.plant;
  if (pc.type != "musculoskeletal")
    m.run.task.marks.fail("plant.type", "expected a musculoskeletal plant, not '" + pc.type + "'");
  const PlantContext ctx = plantContext(m.run);
  try {
    m.setup = buildMusculoskeletalSetup(pc.as<MusculoskeletalPlantConfig>(), ctx);
  } catch (const ConfigError&) {
    throw;
  } catch (const InputError& e) {
    m.run.task.marks.fail("plant", e.what());
  }
  m.run.plant = m.setup.plant;
  readTrajectory(m.run);
  return m;
}

std::vector<std::vector<double>> evaluateOutputs(const Plant& plant, const Trajectory& tr,
                                                 const std::vector<std::string>& names) {
  const int n = tr.size();
  std::vector<std::vector<double>> Y(names.size(), std::vector<double>(n));
  if (names.empty()) return Y;
  const PointFunctionPtr fn = plant.outputs(names);
  auto ws = fn->createWorkspace();
  const PointLayout L = plant.pointLayout();
  if (tr.states.cols() != L.nx || tr.controls.cols() != L.nu)
    throw InternalError("evaluateOutputs: trajectory does not match the plant");
  std::vector<double> w(L.size()), y(names.size());
  for (int k = 0; k < n; ++k) {
    w[L.t()] = tr.time[k];
    for (int i = 0; i < L.nx; ++i) w[L.x(i)] = tr.states(k, i);
    for (int j = 0; j < L.nu; ++j) w[L.u(j)] = tr.controls(k, j);
    for (int l = 0; l < L.np; ++l) w[L.p(l)] = l < tr.parameters.size() ? tr.parameters(l) : 0.0;
    fn->eval(ws.get(), w.data(), y.data());
    for (size_t r = 0; r < names.size(); ++r) Y[r][k] = y[r];
  }
  return Y;
}

}  // namespace dynopt::tasks
