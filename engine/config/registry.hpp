#pragma once
/// \file registry.hpp
/// `Registry<Product, Context>`: type string -> typed Config + builder + one-line summary, and
/// `RegistrySet`, the registries of one program.
///
/// Registration is explicit: each module has one function (`registerEngine(RegistrySet&)`,
/// `tasks::registerExamples(RegistrySet&)`, ...) called from `main` and from the tests; nothing
/// registers itself from a static initialiser. A registered type is described by its Config
/// struct (see config_io.hpp), so the reader, the resolved-config writer and `dynopt describe`
/// need no per-type code.
///
/// ```
/// RegistrySet reg;
/// auto& costs = reg.registry<CostTerm, GoalContext>("cost");
/// costs.add<FinalTimeConfig>("final_time", "t_f (endpoint)",
///     [](const FinalTimeConfig& c, const GoalContext& ctx) { return makeFinalTimeCost(c, ctx); });
/// ```
#include <functional>
#include <memory>
#include <string>
#include <typeindex>
#include <utility>
#include <vector>

#include "engine/config/config_io.hpp"

namespace dynopt {

/// The type-independent part of a registry (listing, schemas, config creation).
class RegistryBase {
 public:
  explicit RegistryBase(std::string kind) : kind_(std::move(kind)) {}
  virtual ~RegistryBase() = default;

  /// What the registry holds, as written in messages ("plant", "cost", "transcription", ...).
  const std::string& kind() const { return kind_; }
  /// Canonical type names in registration order.
  std::vector<std::string> types() const;
  /// Canonical name of a type or alias; empty when unknown.
  std::string canonical(const std::string& name) const;
  bool has(const std::string& name) const { return !canonical(name).empty(); }
  std::string summary(const std::string& type) const;
  std::vector<std::string> aliases(const std::string& type) const;
  /// A default-initialised config of `type` (canonical or alias); null when unknown.
  std::unique_ptr<AnyConfig> makeConfig(const std::string& type) const;
  /// Schema rows of one type's fields.
  SchemaRows schema(const std::string& type, const RegistrySet* reg, int depth = 0) const;

 protected:
  struct Info {
    std::string type, summary;
    std::vector<std::string> aliases;
    std::function<std::unique_ptr<AnyConfig>()> make;
  };
  const Info* info(const std::string& name) const;
  void addInfo(Info i);

 private:
  std::string kind_;
  std::vector<Info> infos_;
};

template <class Product, class Context>
class Registry final : public RegistryBase {
 public:
  template <class Config>
  using Builder = std::function<Product(const Config&, const Context&)>;

  using RegistryBase::RegistryBase;

  /// Registers `type` with config struct `Config` and a builder.
  template <class Config>
  Registry& add(const std::string& type, const std::string& summary, Builder<Config> build,
                std::vector<std::string> aliases = {}) {
    Info i{type, summary, std::move(aliases),
           [] { return std::unique_ptr<AnyConfig>(new TypedConfig<Config>()); }};
    addInfo(std::move(i));
    builders_.push_back({type, [b = std::move(build)](const AnyConfig& c, const Context& ctx) {
                           return b(static_cast<const TypedConfig<Config>&>(c).value, ctx);
                         }});
    return *this;
  }

  /// Registers a class `T` with a nested `T::Config` and a constructor
  /// `T(const T::Config&, const Context&)`; `Product` must be constructible from
  /// `std::make_shared<T>(...)` (e.g. `std::shared_ptr<const Base>`).
  template <class T>
  Registry& add(const std::string& type, const std::string& summary,
                std::vector<std::string> aliases = {}) {
    return add<typename T::Config>(
        type, summary,
        [](const typename T::Config& c, const Context& ctx) -> Product {
          return std::make_shared<T>(c, ctx);
        },
        std::move(aliases));
  }

  /// Builds the component. Errors the builder throws as plain InputError are re-thrown as
  /// ConfigError at the component's mark (`path` names it, e.g. "problem.costs[1]").
  Product build(const ComponentConfig& c, const Context& ctx, const SourceMap* marks = nullptr,
                const std::string& path = "") const {
    for (const auto& b : builders_)
      if (b.first == c.type) {
        if (!c.config) throw InternalError(kind() + " '" + c.type + "' has no config");
        try {
          return b.second(*c.config, ctx);
        } catch (const ConfigError&) {
          throw;
        } catch (const InputError& e) {
          if (!marks) throw;
          marks->fail(path, e.what());
        }
      }
    throw InternalError("no " + kind() + " builder for '" + c.type + "'");
  }

 private:
  std::vector<std::pair<std::string, std::function<Product(const AnyConfig&, const Context&)>>>
      builders_;
};

/// The registries of one program, looked up by product and context type.
class RegistrySet {
 public:
  RegistrySet() = default;
  RegistrySet(const RegistrySet&) = delete;
  RegistrySet& operator=(const RegistrySet&) = delete;

  /// The registry for (Product, Context), created on first use with the given kind name.
  template <class Product, class Context>
  Registry<Product, Context>& registry(const std::string& kind) {
    const std::type_index id = typeid(RegistryTag<Product, Context>);
    for (auto& [k, r] : regs_)
      if (k == id) return static_cast<Registry<Product, Context>&>(*r);
    regs_.emplace_back(id, std::make_unique<Registry<Product, Context>>(kind));
    return static_cast<Registry<Product, Context>&>(*regs_.back().second);
  }
  /// The registry for (Product, Context); throws InternalError when it was never created.
  template <class Product, class Context>
  const Registry<Product, Context>& get() const {
    const RegistryBase* r = find(typeid(RegistryTag<Product, Context>));
    if (!r) throw InternalError("registry not created (call the register functions first)");
    return static_cast<const Registry<Product, Context>&>(*r);
  }
  const RegistryBase* find(std::type_index id) const;
  const RegistryBase* findKind(const std::string& kind) const;
  /// Every registry, in creation order.
  std::vector<const RegistryBase*> all() const;

 private:
  std::vector<std::pair<std::type_index, std::unique_ptr<RegistryBase>>> regs_;
};

}  // namespace dynopt
