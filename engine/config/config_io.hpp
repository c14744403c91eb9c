#pragma once
/// \file config_io.hpp
/// Typed configs from `ConfigNode` trees: one `visit` per config struct, three visitors.
///
/// A config struct has defaults in member initialisers and one visitor that names each field
/// once, with unit and meaning, optionally with checks:
/// ```
/// struct ContactConfig {
///   double stiffness = 1e6;
///   int points = 4;
///   template <class V> void visit(V& v) {
///     v("stiffness", stiffness, "N/m", "contact stiffness", {.min = 0.0, .min_exclusive = true});
///     v("points", points, "-", "contact points per foot", {.min = 1});
///   }
///   void validate(const ConfigChecker& c) const;  // optional: cross-field checks
///   bool operator==(const ContactConfig&) const = default;
/// };
/// ```
/// The same `visit` drives `ReadVisitor` (strict reading: unknown keys with the closest valid key,
/// wrong types, ranges, then `validate`), `WriteVisitor` (every field written, defaults
/// included, for `config.resolved.yaml`) and `SchemaVisitor` (`dynopt describe`).
///
/// Supported field types (see `ConfigTraits`): `bool`, `int`, `double` (`.inf` allowed),
/// `std::string`, `FilePath`, enums with an `EnumNames` table (engine/core/enum_names.hpp),
/// `Interval` (value or [lo, hi]), `std::vector<T>`, `std::optional<T>` (null = unset),
/// `NamedList<T>` (engine/core/named_list.hpp: an ordered map such as glob -> bounds), nested
/// config structs, and `Component<Product, Context>` (a registered component chosen by its
/// `type:` key).
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeindex>
#include <utility>
#include <vector>

#include "engine/config/config_node.hpp"
#include "engine/config/source_map.hpp"
#include "engine/core/enum_names.hpp"
#include "engine/core/named_list.hpp"
#include "engine/core/names.hpp"
#include "engine/core/variable_info.hpp"

namespace dynopt {

class RegistryBase;
class RegistrySet;
class ComponentConfig;

/// Optional checks on a field. Numeric limits apply to `int`, `double` and their optionals.
struct FieldOptions {
  std::optional<double> min;
  std::optional<double> max;
  bool min_exclusive = false;  ///< value > min instead of >=
  bool max_exclusive = false;
  bool required = false;  ///< the key must be written (no default)
};

/// State shared by one reading pass.
struct ReadContext {
  const RegistrySet* registries = nullptr;  ///< for `Component` fields
  SourceMap* marks = nullptr;               ///< filled with every key path read (may be null)
};

/// `[lower, upper]` written as `[lo, hi]`, or a single value for `lo == hi`. Infinite ends are
/// `.inf` / `-.inf` (or `null`). Units are those of the quantity it bounds.
struct Interval {
  double lower = -kInf;
  double upper = kInf;
  static Interval fixed(double v) { return {v, v}; }
  Bounds bounds() const { return {lower, upper}; }
  bool operator==(const Interval&) const = default;
};

/// A file name. Relative names are resolved against the directory of the file they were
/// written in (the current directory for `--set`) and stored absolute, so the resolved config
/// can be rerun from anywhere. Empty = not given.
struct FilePath {
  std::string path;
  bool empty() const { return path.empty(); }
  bool operator==(const FilePath&) const = default;
};

/// Cross-field checks in a config's optional `validate(const ConfigChecker&) const`.
class ConfigChecker {
 public:
  ConfigChecker(const ConfigNode& map, std::string path) : map_(map), path_(std::move(path)) {}
  /// Throws a ConfigError at `key` (or at the map when the key was not written).
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  /// True when the key was written (not a default).
  bool given(const std::string& key) const { return map_.find(key) != nullptr; }
  const std::string& path() const { return path_; }

 private:
  const ConfigNode& map_;
  std::string path_;
};

// ------------------------------------------------------------------------------------------
// Schema rows (dynopt describe)

struct SchemaRow {
  int depth = 0;
  std::string key, type, unit, default_text, doc, checks;
};
using SchemaRows = std::vector<SchemaRow>;
/// Renders rows as an indented table.
std::string renderSchema(const SchemaRows& rows, int base_indent = 2);

// ------------------------------------------------------------------------------------------
// Scalar helpers

/// Shortest text that reads back to the same double; `.inf`, `-.inf` for infinities.
std::string formatNumber(double v);
ConfigNode numberNode(double v);
ConfigNode stringNode(const std::string& s);
[[noreturn]] void failType(const ConfigNode& n, const std::string& path, const std::string& want);
/// Parses a plain scalar as a number (`.inf` etc. allowed, NaN rejected).
double parseNumber(const ConfigNode& n, const std::string& path);

// ------------------------------------------------------------------------------------------
// Traits

template <class T, class Enable = void>
struct ConfigTraits;

template <>
struct ConfigTraits<bool> {
  static void read(const ConfigNode& n, bool& v, const std::string& path, ReadContext&);
  static ConfigNode write(const bool& v) { return ConfigNode::makeScalar(v ? "true" : "false"); }
  static std::string typeName() { return "bool"; }
};
template <>
struct ConfigTraits<int> {
  static void read(const ConfigNode& n, int& v, const std::string& path, ReadContext&);
  static ConfigNode write(const int& v) { return ConfigNode::makeScalar(std::to_string(v)); }
  static std::string typeName() { return "integer"; }
};
template <>
struct ConfigTraits<double> {
  static void read(const ConfigNode& n, double& v, const std::string& path, ReadContext&) {
    v = parseNumber(n, path);
  }
  static ConfigNode write(const double& v) { return numberNode(v); }
  static std::string typeName() { return "number"; }
};
template <>
struct ConfigTraits<std::string> {
  static void read(const ConfigNode& n, std::string& v, const std::string& path, ReadContext&) {
    if (!n.isScalar()) failType(n, path, "a text value");
    v = n.scalar();
  }
  static ConfigNode write(const std::string& v) { return stringNode(v); }
  static std::string typeName() { return "string"; }
};
template <>
struct ConfigTraits<FilePath> {
  static void read(const ConfigNode& n, FilePath& v, const std::string& path, ReadContext&);
  static ConfigNode write(const FilePath& v) { return stringNode(v.path); }
  static std::string typeName() { return "file"; }
};
template <>
struct ConfigTraits<Interval> {
  static void read(const ConfigNode& n, Interval& v, const std::string& path, ReadContext&);
  static ConfigNode write(const Interval& v);
  static std::string typeName() { return "value | [lo, hi]"; }
};

template <class E>
requires NamedEnum<E>
struct ConfigTraits<E> {
  static void read(const ConfigNode& n, E& v, const std::string& path, ReadContext&) {
    const auto names = enumNames<E>();
    if (!n.isScalar()) failType(n, path, "one of: " + join(names));
    for (const auto& [e, name] : EnumNames<E>::names)
      if (n.scalar() == name) {
        v = e;
        return;
      }
    failAt(n.mark(), path,
           "unknown value '" + n.scalar() + "'" + didYouMean(n.scalar(), names) +
               "; expected one of: " + join(names));
  }
  static ConfigNode write(const E& v) { return ConfigNode::makeScalar(std::string(enumName(v))); }
  static std::string typeName() { return join(enumNames<E>(), "|"); }
  static std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
    return s;
  }
};

template <class T>
struct ConfigTraits<std::vector<T>> {
  static void read(const ConfigNode& n, std::vector<T>& v, const std::string& path,
                   ReadContext& ctx);
  static ConfigNode write(const std::vector<T>& v) {
    ConfigNode s = ConfigNode::makeSequence();
    for (const auto& x : v) s.push(ConfigTraits<T>::write(x));
    return s;
  }
  static std::string typeName() { return "list of " + ConfigTraits<T>::typeName(); }
  static void nested(SchemaRows& rows, int depth, const RegistrySet* reg);
};

template <class T>
struct ConfigTraits<std::optional<T>> {
  static void read(const ConfigNode& n, std::optional<T>& v, const std::string& path,
                   ReadContext& ctx) {
    if (n.isNull()) {
      v.reset();
      return;
    }
    T x{};
    ConfigTraits<T>::read(n, x, path, ctx);
    v = std::move(x);
  }
  static ConfigNode write(const std::optional<T>& v) {
    return v ? ConfigTraits<T>::write(*v) : ConfigNode::makeNull();
  }
  static std::string typeName() { return ConfigTraits<T>::typeName() + " | null"; }
};

template <class T>
struct ConfigTraits<NamedList<T>> {
  static void read(const ConfigNode& n, NamedList<T>& v, const std::string& path, ReadContext& ctx);
  static ConfigNode write(const NamedList<T>& v) {
    ConfigNode m = ConfigNode::makeMap();
    for (const auto& [k, x] : v.items) m.set(k, ConfigTraits<T>::write(x));
    return m;
  }
  static std::string typeName() { return "map name -> " + ConfigTraits<T>::typeName(); }
};

// ------------------------------------------------------------------------------------------
// Visitors

/// Strict reader of one map into a config struct.
class ReadVisitor {
 public:
  ReadVisitor(const ConfigNode& map, std::string path, ReadContext& ctx)
      : map_(map), path_(std::move(path)), ctx_(ctx) {}

  template <class T>
  void operator()(const char* key, T& field, const char* unit, const char* doc,
                  const FieldOptions& o = {}) {
    known_.emplace_back(key);
    const std::string p = joinPath(path_, key);
    const ConfigNode::Entry* e = map_.findEntry(key);
    if (!e) {
      if (o.required)
        failAt(map_.mark(), p, std::string("missing required key '") + key + "' (" + doc + ")");
      if constexpr (requires { ConfigTraits<T>::readMissing(field, p, ctx_); })
        ConfigTraits<T>::readMissing(field, p, ctx_);
      return;
    }
    if (ctx_.marks) ctx_.marks->record(p, path_, e->key_mark, e->value.mark());
    ConfigTraits<T>::read(e->value, field, p, ctx_);
    checkLimits(e->value, field, p, o);
  }

  /// A key the config no longer has (see `retiredKey`): fails at it when it is written.
  void retired(const char* key, const char* hint) const;

  /// Rejects keys that no `operator()` call named (plus `extra_known`).
  void finish(const std::vector<std::string>& extra_known = {}) const;

 private:
  template <class T>
  void checkLimits(const ConfigNode& n, const T& field, const std::string& p,
                   const FieldOptions& o) const {
    if constexpr (std::is_same_v<T, int> || std::is_same_v<T, double>) {
      checkNumber(n, static_cast<double>(field), p, o);
    } else if constexpr (std::is_same_v<T, std::optional<int>> ||
                         std::is_same_v<T, std::optional<double>>) {
      if (field) checkNumber(n, static_cast<double>(*field), p, o);
    }
  }
  void checkNumber(const ConfigNode& n, double v, const std::string& p,
                   const FieldOptions& o) const;

  const ConfigNode& map_;
  std::string path_;
  ReadContext& ctx_;
  std::vector<std::string> known_;
};

/// A key a config had and no longer has, named first in its `visit` (so that it is reported
/// before, say, the missing key that replaced it) as
/// `retiredKey(v, "output", "name the output with 'variable'")`: reading a file that still
/// writes it fails at that key with the hint (how to say it now); `dynopt describe` and
/// `config.resolved.yaml` do not show it.
template <class V>
void retiredKey(V& v, const char* key, const char* hint) {
  if constexpr (requires { v.retired(key, hint); }) v.retired(key, hint);
}

/// Writes every field (defaults included).
class WriteVisitor {
 public:
  template <class T>
  void operator()(const char* key, T& field, const char*, const char*, const FieldOptions& = {}) {
    map_.set(key, ConfigTraits<T>::write(field));
  }
  ConfigNode& result() { return map_; }

 private:
  ConfigNode map_ = ConfigNode::makeMap();
};

/// Collects schema rows (key, type, unit, default, meaning, checks).
class SchemaVisitor {
 public:
  SchemaVisitor(SchemaRows& rows, int depth, const RegistrySet* reg)
      : rows_(rows), depth_(depth), reg_(reg) {}
  template <class T>
  void operator()(const char* key, T& field, const char* unit, const char* doc,
                  const FieldOptions& o = {}) {
    SchemaRow r;
    r.depth = depth_;
    r.key = key;
    r.type = ConfigTraits<T>::typeName();
    r.unit = unit;
    r.doc = doc;
    r.checks = checksText(o);
    if (o.required) {
      r.default_text = "(required)";
    } else if constexpr (std::is_base_of_v<ComponentConfig, T>) {
      r.default_text = field.defaultType().empty() ? "(required)" : field.defaultType();
    } else if constexpr (!requires { ConfigTraits<T>::nested(rows_, depth_ + 1, reg_); }) {
      r.default_text = defaultText(ConfigTraits<T>::write(field));
    }
    rows_.push_back(std::move(r));
    if constexpr (requires { ConfigTraits<T>::nested(rows_, depth_ + 1, reg_); })
      ConfigTraits<T>::nested(rows_, depth_ + 1, reg_);
  }

 private:
  static std::string checksText(const FieldOptions& o);
  static std::string defaultText(const ConfigNode& n);
  SchemaRows& rows_;
  int depth_;
  const RegistrySet* reg_;
};

// ------------------------------------------------------------------------------------------
// Nested config structs

template <class C>
concept ConfigStruct = std::is_class_v<C> && requires(C& c, WriteVisitor& w) {
  c.visit(w);
};

/// Reads map `n` into `c` strictly (unknown keys rejected, then `c.validate(...)` if present).
template <class C>
requires ConfigStruct<C>
void readStruct(const ConfigNode& n, C& c, const std::string& path, ReadContext& ctx,
                const std::vector<std::string>& extra_known = {}) {
  if (!n.isMap()) failType(n, path, "a map of keys");
  ReadVisitor r(n, path, ctx);
  c.visit(r);
  r.finish(extra_known);
  if constexpr (requires(const C& cc, const ConfigChecker& ch) { cc.validate(ch); })
    c.validate(ConfigChecker(n, path));
}

template <class C>
requires ConfigStruct<C> ConfigNode writeStruct(const C& c) {
  WriteVisitor w;
  C copy = c;
  copy.visit(w);
  return std::move(w.result());
}

template <class C>
requires ConfigStruct<C>
void describeStruct(SchemaRows& rows, int depth, const RegistrySet* reg) {
  C c{};
  SchemaVisitor s(rows, depth, reg);
  c.visit(s);
}

template <class C>
requires ConfigStruct<C>
struct ConfigTraits<C> {
  static void read(const ConfigNode& n, C& v, const std::string& path, ReadContext& ctx) {
    readStruct(n, v, path, ctx);
  }
  static ConfigNode write(const C& v) { return writeStruct(v); }
  static std::string typeName() { return "map"; }
  static void nested(SchemaRows& rows, int depth, const RegistrySet* reg) {
    describeStruct<C>(rows, depth, reg);
  }
};

// ------------------------------------------------------------------------------------------
// Registered components

/// A type-erased component config (the `Config` of one registered type).
class AnyConfig {
 public:
  virtual ~AnyConfig() = default;
  virtual std::unique_ptr<AnyConfig> clone() const = 0;
  /// Reads the fields of map `n`; the `type` key is known and skipped.
  virtual void read(const ConfigNode& n, const std::string& path, ReadContext& ctx) = 0;
  /// The fields as a map (without `type`).
  virtual ConfigNode write() const = 0;
  virtual void describe(SchemaRows& rows, int depth, const RegistrySet* reg) const = 0;
  virtual std::type_index configType() const = 0;
  virtual const void* data() const = 0;
};

template <class C>
class TypedConfig final : public AnyConfig {
 public:
  TypedConfig() = default;
  explicit TypedConfig(C c) : value(std::move(c)) {}
  std::unique_ptr<AnyConfig> clone() const override { return std::make_unique<TypedConfig>(value); }
  void read(const ConfigNode& n, const std::string& path, ReadContext& ctx) override {
    readStruct(n, value, path, ctx, {"type"});
  }
  ConfigNode write() const override { return writeStruct(value); }
  void describe(SchemaRows& rows, int depth, const RegistrySet* reg) const override {
    describeStruct<C>(rows, depth, reg);
  }
  std::type_index configType() const override { return typeid(C); }
  const void* data() const override { return &value; }
  C value;
};

/// The chosen type of a component and its typed config.
class ComponentConfig {
 public:
  ComponentConfig() = default;
  explicit ComponentConfig(std::string default_type) : default_type_(std::move(default_type)) {}
  ComponentConfig(const ComponentConfig& o)
      : type(o.type),
        config(o.config ? o.config->clone() : nullptr),
        default_type_(o.default_type_) {}
  ComponentConfig& operator=(const ComponentConfig& o) {
    if (this != &o) {
      type = o.type;
      config = o.config ? o.config->clone() : nullptr;
      default_type_ = o.default_type_;
    }
    return *this;
  }
  ComponentConfig(ComponentConfig&&) = default;
  ComponentConfig& operator=(ComponentConfig&&) = default;

  /// Same type and same field values (compared through the writer).
  bool operator==(const ComponentConfig& o) const;

  /// The typed config; throws InternalError when the type does not match.
  template <class C>
  const C& as() const {
    if (!config || config->configType() != std::type_index(typeid(C)))
      throw InternalError("component '" + type + "' does not hold the requested config type");
    return *static_cast<const C*>(config->data());
  }
  template <class C>
  void set(std::string t, C c) {
    type = std::move(t);
    config = std::make_unique<TypedConfig<C>>(std::move(c));
  }
  const std::string& defaultType() const { return default_type_; }

  std::string type;  ///< canonical registered type name
  std::unique_ptr<AnyConfig> config;

 protected:
  std::string default_type_;

  friend struct ComponentIo;
};

/// Reading/writing of components, given the registry they are chosen from.
struct ComponentIo {
  static void read(const ConfigNode& n, ComponentConfig& c, const std::string& path,
                   ReadContext& ctx, std::type_index registry);
  static void readMissing(ComponentConfig& c, const std::string& path, ReadContext& ctx,
                          std::type_index registry);
  static ConfigNode write(const ComponentConfig& c);
  static std::string typeName(const RegistrySet* reg, std::type_index registry);
};

/// Tag naming the registry of a product/context pair.
template <class Product, class Context>
struct RegistryTag {};

/// A config field holding one component of `Registry<Product, Context>`.
template <class Product, class Context>
class Component : public ComponentConfig {
 public:
  using ComponentConfig::ComponentConfig;
  static std::type_index registryId() { return typeid(RegistryTag<Product, Context>); }
};

template <class P, class X>
struct ConfigTraits<Component<P, X>> {
  using T = Component<P, X>;
  static void read(const ConfigNode& n, T& v, const std::string& path, ReadContext& ctx) {
    ComponentIo::read(n, v, path, ctx, T::registryId());
  }
  static void readMissing(T& v, const std::string& path, ReadContext& ctx) {
    ComponentIo::readMissing(v, path, ctx, T::registryId());
  }
  static ConfigNode write(const T& v) { return ComponentIo::write(v); }
  static std::string typeName() { return "component"; }
  static void nested(SchemaRows& rows, int depth, const RegistrySet* reg) {
    SchemaRow r;
    r.depth = depth;
    r.key = "type";
    r.type = "string";
    r.doc = ComponentIo::typeName(reg, T::registryId());
    rows.push_back(r);
  }
};

// ------------------------------------------------------------------------------------------
// Template definitions

template <class T>
void ConfigTraits<std::vector<T>>::read(const ConfigNode& n, std::vector<T>& v,
                                        const std::string& path, ReadContext& ctx) {
  if (!n.isSequence()) failType(n, path, "a list [...]");
  v.clear();
  for (size_t i = 0; i < n.items().size(); ++i) {
    const std::string p = indexPath(path, i);
    const ConfigNode& item = n.items()[i];
    if (ctx.marks) ctx.marks->record(p, path, item.mark(), item.mark());
    T x{};
    ConfigTraits<T>::read(item, x, p, ctx);
    v.push_back(std::move(x));
  }
}

template <class T>
void ConfigTraits<std::vector<T>>::nested(SchemaRows& rows, int depth, const RegistrySet* reg) {
  if constexpr (requires { ConfigTraits<T>::nested(rows, depth, reg); })
    ConfigTraits<T>::nested(rows, depth, reg);
}

template <class T>
void ConfigTraits<NamedList<T>>::read(const ConfigNode& n, NamedList<T>& v, const std::string& path,
                                      ReadContext& ctx) {
  if (!n.isMap()) failType(n, path, "a map { name: value, ... }");
  v.items.clear();
  for (const auto& e : n.entries()) {
    const std::string p = joinPath(path, e.key);
    if (ctx.marks) ctx.marks->record(p, path, e.key_mark, e.value.mark());
    T x{};
    ConfigTraits<T>::read(e.value, x, p, ctx);
    v.items.emplace_back(e.key, std::move(x));
  }
}

/// Reads a whole config struct from a tree (top level), recording marks.
template <class C>
C readConfig(const ConfigNode& root, ReadContext& ctx, const std::string& path = "") {
  C c{};
  if (ctx.marks) ctx.marks->record(path, path, root.mark(), root.mark());
  readStruct(root, c, path, ctx);
  return c;
}

/// Schema of a config struct as rows.
template <class C>
SchemaRows schemaOf(const RegistrySet* reg = nullptr, int depth = 0) {
  SchemaRows rows;
  describeStruct<C>(rows, depth, reg);
  return rows;
}

}  // namespace dynopt
