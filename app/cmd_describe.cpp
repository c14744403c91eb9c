/// \file cmd_describe.cpp
/// `dynopt describe [NAME]`: the task file layout and the registered components with their
/// fields (key, type, unit, default, meaning, checks), all from the configs' `visit`.
#include <iostream>

#include "app/commands.hpp"
#include "app/register_all.hpp"
#include "engine/config/registry.hpp"
#include "engine/config/task_config.hpp"
#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "engine/sweep/sweep.hpp"

namespace dynopt::app {

namespace {

const char* const kDescribeUsage =
    "usage: dynopt describe [NAME]\n"
    "\n"
    "Without NAME: the task file layout and every registered component with its fields (key,\n"
    "type, unit, default, meaning). NAME may be 'task', 'sweep' (the sweep file), a kind (plant, cost, path_constraint,\n"
    "endpoint_constraint, point_constraint, transcription, solver) or a type name (e.g.\n"
    "control_effort).\n";

void describeRegistry(const RegistryBase& r, const RegistrySet& reg,
                      const std::string& only = "") {
  for (const auto& type : r.types()) {
    if (!only.empty() && type != only) continue;
    std::cout << "  " << r.kind() << " " << type;
    const auto al = r.aliases(type);
    if (!al.empty()) {
      std::cout << " (alias";
      for (const auto& a : al) std::cout << " " << a;
      std::cout << ")";
    }
    std::cout << ": " << r.summary(type) << "\n";
    const auto rows = r.schema(type, &reg);
    if (rows.empty())
      std::cout << "      (no fields besides type)\n";
    else
      std::cout << renderSchema(rows, 6);
  }
}

}  // namespace

int cmdDescribe(const Args& args) {
  std::string name;
  for (const auto& a : args) {
    if (a == "-h" || a == "--help") {
      std::cout << kDescribeUsage;
      return kExitOk;
    }
    if (!a.empty() && a[0] == '-') throw InputError("unknown option '" + a + "'");
    if (!name.empty()) throw InputError("describe takes at most one name");
    name = a;
  }
  RegistrySet reg;
  registerAll(reg);
  const std::string header = "(columns: key, type, unit, default, meaning, checks)\n";
  if (name.empty() || name == "task") {
    std::cout << "Task file layout " << header;
    std::cout << renderSchema(taskSchema(reg), 2);
    if (name == "task") return kExitOk;
    std::cout << "\nRegistered components " << header;
    for (const auto* r : reg.all()) {
      std::cout << "\n" << r->kind() << " types:\n";
      describeRegistry(*r, reg);
    }
    return kExitOk;
  }
  if (name == "sweep") {
    std::cout << "Sweep file layout " << header << renderSchema(schemaOf<SweepConfig>(), 2);
    return kExitOk;
  }
  if (const auto* r = reg.findKind(name)) {
    std::cout << r->kind() << " types " << header;
    describeRegistry(*r, reg);
    return kExitOk;
  }
  bool found = false;
  std::vector<std::string> all = {"task", "sweep"};
  for (const auto* r : reg.all()) {
    all.push_back(r->kind());
    for (const auto& t : r->types()) all.push_back(t);
    const std::string c = r->canonical(name);
    if (c.empty()) continue;
    if (!found) std::cout << header;
    found = true;
    describeRegistry(*r, reg, c);
  }
  if (!found)
    throw InputError("nothing registered under the name '" + name + "'" + didYouMean(name, all) +
                     " (dynopt describe lists everything)");
  return kExitOk;
}

}  // namespace dynopt::app
