/// \file post_steps.cpp
#include "engine/study/post_steps.hpp"

#include <cstdio>
#include <exception>
#include <memory>

#include "engine/config/registry.hpp"

namespace dynopt {

namespace {

/// Post steps have no fields in task files; the registry holds them for listing and order.
struct PostStepConfig {
  template <class V>
  void visit(V&) {}
  bool operator==(const PostStepConfig&) const = default;
};

struct PostStepContext {};
using PostStepPtr = std::shared_ptr<const PostStep>;
using PostStepRegistry = Registry<PostStepPtr, PostStepContext>;

}  // namespace

void addPostStep(RegistrySet& reg, const std::string& name, const std::string& summary,
                 PostStepApplies applies, PostStepRun run) {
  auto& r = reg.registry<PostStepPtr, PostStepContext>("post_step");
  if (r.has(name)) throw InternalError("post step '" + name + "' registered twice");
  auto step = std::make_shared<const PostStep>(PostStep{name, std::move(applies), std::move(run)});
  r.add<PostStepConfig>(name, summary,
                        [step](const PostStepConfig&, const PostStepContext&) { return step; });
}

std::vector<PostStep> postSteps(const RegistrySet& reg) {
  const RegistryBase* base = reg.find(typeid(RegistryTag<PostStepPtr, PostStepContext>));
  if (!base) return {};
  const auto& r = static_cast<const PostStepRegistry&>(*base);
  std::vector<PostStep> out;
  for (const auto& type : r.types()) {
    ComponentConfig c;
    c.type = type;
    c.config = r.makeConfig(type);
    out.push_back(*r.build(c, PostStepContext{}));
  }
  return out;
}

std::vector<std::string> runPostSteps(const PostStepInput& in) {
  const auto log = [&](const std::string& line) {
    if (in.log)
      in.log(line);
    else
      std::fprintf(stderr, "%s\n", line.c_str());
  };
  std::vector<std::string> failed;
  for (const auto& s : postSteps(in.reg)) {
    bool applies = false;
    try {
      applies = s.applies && s.applies(in.task.config);
      if (applies && s.run) s.run(in);
    } catch (const std::exception& e) {
      failed.push_back(s.name);
      log("dynopt: post step '" + s.name + "' failed: " + e.what() +
          " (the results in " + in.dir.string() + " are complete)");
    } catch (...) {
      failed.push_back(s.name);
      log("dynopt: post step '" + s.name + "' failed (unknown exception; the results in " +
          in.dir.string() + " are complete)");
    }
  }
  return failed;
}

}  // namespace dynopt
