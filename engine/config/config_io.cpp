#include "engine/config/config_io.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <sstream>

#include "engine/config/registry.hpp"

namespace dynopt {

namespace fs = std::filesystem;

namespace {
std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
std::string joinNames(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}
std::string shown(const ConfigNode& n) {
  if (n.isScalar())
    return n.style() == ConfigNode::Style::Quoted ? "the text \"" + n.scalar() + "\""
                                                  : "'" + n.scalar() + "'";
  return n.kindName();
}
}  // namespace

// ---------------------------------------------------------------------------------------------

std::string formatNumber(double v) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  if (std::isnan(v)) return ".nan";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

ConfigNode numberNode(double v) { return ConfigNode::makeScalar(formatNumber(v)); }
ConfigNode stringNode(const std::string& s) {
  return ConfigNode::makeScalar(s, ConfigNode::Style::Quoted);
}

void failType(const ConfigNode& n, const std::string& path, const std::string& want) {
  failAt(n.mark(), path, "expected " + want + ", got " + shown(n));
}

double parseNumber(const ConfigNode& n, const std::string& path) {
  if (!n.isScalar() || n.style() == ConfigNode::Style::Quoted) failType(n, path, "a number");
  const std::string t = n.scalar();
  const std::string l = lower(t);
  if (l == ".inf" || l == "+.inf" || l == "inf" || l == "+inf" || l == "infinity") return kInf;
  if (l == "-.inf" || l == "-inf" || l == "-infinity") return -kInf;
  if (l.find("nan") != std::string::npos) failAt(n.mark(), path, "NaN is not allowed here");
  if (l.find("0x") != std::string::npos) failType(n, path, "a decimal number");
  double v = 0.0;
  const char* b = t.data();
  const char* e = t.data() + t.size();
  if (b != e && *b == '+') ++b;
  const auto r = std::from_chars(b, e, v);
  if (r.ec == std::errc::result_out_of_range)
    failAt(n.mark(), path, "number '" + t + "' is out of the double range");
  if (r.ec != std::errc() || r.ptr != e || b == e) failType(n, path, "a number");
  return v;
}

void ConfigTraits<bool>::read(const ConfigNode& n, bool& v, const std::string& path, ReadContext&) {
  if (n.isScalar() && n.style() == ConfigNode::Style::Plain) {
    const std::string l = lower(n.scalar());
    if (l == "true" || l == "yes" || l == "on") {
      v = true;
      return;
    }
    if (l == "false" || l == "no" || l == "off") {
      v = false;
      return;
    }
  }
  failType(n, path, "true or false");
}

void ConfigTraits<int>::read(const ConfigNode& n, int& v, const std::string& path, ReadContext&) {
  if (!n.isScalar() || n.style() == ConfigNode::Style::Quoted) failType(n, path, "an integer");
  const std::string& t = n.scalar();
  long long x = 0;
  const char* b = t.data();
  const char* e = t.data() + t.size();
  if (b != e && *b == '+') ++b;
  const auto r = std::from_chars(b, e, x);
  if (r.ec == std::errc() && r.ptr == e && b != e) {
    if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max())
      failAt(n.mark(), path, "integer " + t + " is out of range");
    v = static_cast<int>(x);
    return;
  }
  // 1e3 is accepted when it is an exact integer
  double d = 0.0;
  const auto rd = std::from_chars(b, e, d);
  if (rd.ec == std::errc() && rd.ptr == e && std::isfinite(d) && d == std::floor(d) &&
      std::abs(d) <= std::numeric_limits<int>::max()) {
    v = static_cast<int>(d);
    return;
  }
  failType(n, path, "an integer");
}

void ConfigTraits<FilePath>::read(const ConfigNode& n, FilePath& v, const std::string& path,
                                  ReadContext&) {
  if (!n.isScalar()) failType(n, path, "a file name");
  const std::string t = n.scalar();
  if (t.empty()) {
    v.path.clear();
    return;
  }
  fs::path p(t);
  if (p.is_relative()) {
    const std::string& f = n.mark().file;
    const bool from_file = !f.empty() && f.rfind("--set", 0) != 0;
    if (from_file) p = fs::path(f).parent_path() / p;
  }
  v.path = fs::absolute(p).lexically_normal().string();
}

void ConfigTraits<Interval>::read(const ConfigNode& n, Interval& v, const std::string& path,
                                  ReadContext&) {
  auto end = [&](const ConfigNode& x, double inf) {
    if (x.isNull()) return inf;
    if (x.isScalar() && x.style() == ConfigNode::Style::Plain && lower(x.scalar()) == "null")
      return inf;
    return parseNumber(x, path);
  };
  if (n.isScalar()) {
    const double x = parseNumber(n, path);
    if (std::isinf(x)) failAt(n.mark(), path, "a fixed value must be finite");
    v = {x, x};
    return;
  }
  if (!n.isSequence() || n.items().size() != 2)
    failType(n, path, "a value or a pair [lower, upper]");
  v.lower = end(n.items()[0], -kInf);
  v.upper = end(n.items()[1], kInf);
  if (v.lower > v.upper)
    failAt(n.mark(), path,
           "empty interval [" + formatNumber(v.lower) + ", " + formatNumber(v.upper) +
               "]: lower bound exceeds upper bound");
  if (v.lower == kInf || v.upper == -kInf)
    failAt(n.mark(), path,
           "interval [" + formatNumber(v.lower) + ", " + formatNumber(v.upper) +
               "] contains no value");
}

ConfigNode ConfigTraits<Interval>::write(const Interval& v) {
  if (v.lower == v.upper) return numberNode(v.lower);
  ConfigNode s = ConfigNode::makeSequence();
  s.push(numberNode(v.lower));
  s.push(numberNode(v.upper));
  return s;
}

// ---------------------------------------------------------------------------------------------

void ConfigChecker::fail(const std::string& key, const std::string& what) const {
  // dotted keys ("ipopt.linear_solver") walk into nested maps
  const ConfigNode* cur = &map_;
  SourceMark mark = map_.mark();
  std::string path = path_;
  size_t start = 0;
  while (start <= key.size()) {
    const size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
    path = joinPath(path, part);
    const ConfigNode::Entry* e = cur && cur->isMap() ? cur->findEntry(part) : nullptr;
    if (e) mark = e->key_mark;
    cur = e ? &e->value : nullptr;
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  failAt(mark, path, what);
}

void ReadVisitor::retired(const char* key, const char* hint) const {
  if (const ConfigNode::Entry* e = map_.findEntry(key))
    failAt(e->key_mark, joinPath(path_, key),
           std::string("'") + key + "' is no longer a key here: " + hint);
}

void ReadVisitor::finish(const std::vector<std::string>& extra_known) const {
  std::vector<std::string> valid = known_;
  valid.insert(valid.end(), extra_known.begin(), extra_known.end());
  for (const auto& e : map_.entries()) {
    if (std::find(valid.begin(), valid.end(), e.key) != valid.end()) continue;
    failAt(e.key_mark, joinPath(path_, e.key),
           "unknown key '" + e.key + "'" + didYouMean(e.key, valid) +
               "; valid keys here: " + joinNames(valid));
  }
}

void ReadVisitor::checkNumber(const ConfigNode& n, double v, const std::string& p,
                              const FieldOptions& o) const {
  if (o.min) {
    const bool bad = o.min_exclusive ? !(v > *o.min) : !(v >= *o.min);
    if (bad)
      failAt(n.mark(), p,
             "must be " + std::string(o.min_exclusive ? "> " : ">= ") + formatNumber(*o.min) +
                 ", got " + formatNumber(v));
  }
  if (o.max) {
    const bool bad = o.max_exclusive ? !(v < *o.max) : !(v <= *o.max);
    if (bad)
      failAt(n.mark(), p,
             "must be " + std::string(o.max_exclusive ? "< " : "<= ") + formatNumber(*o.max) +
                 ", got " + formatNumber(v));
  }
}

std::string SchemaVisitor::checksText(const FieldOptions& o) {
  std::string s;
  if (o.min) s += std::string(o.min_exclusive ? "> " : ">= ") + formatNumber(*o.min);
  if (o.max)
    s += std::string(s.empty() ? "" : ", ") + (o.max_exclusive ? "< " : "<= ") +
         formatNumber(*o.max);
  return s;
}

std::string SchemaVisitor::defaultText(const ConfigNode& n) {
  std::string t = emitYaml(n);
  while (!t.empty() && t.back() == '\n') t.pop_back();
  if (t.find('\n') != std::string::npos) return "(see below)";
  return t;
}

std::string renderSchema(const SchemaRows& rows, int base_indent) {
  size_t wk = 0, wt = 0, wu = 0, wd = 0;
  for (const auto& r : rows) {
    wk = std::max(wk, r.key.size() + 2 * r.depth);
    wt = std::max(wt, r.type.size());
    wu = std::max(wu, r.unit.size());
    wd = std::max(wd, std::min<size_t>(r.default_text.size(), 16));
  }
  std::ostringstream os;
  auto pad = [](std::string s, size_t w) {
    if (s.size() < w) s.append(w - s.size(), ' ');
    return s;
  };
  for (const auto& r : rows) {
    os << std::string(base_indent, ' ') << pad(std::string(2 * r.depth, ' ') + r.key, wk) << "  "
       << pad(r.type, wt) << "  " << pad(r.unit.empty() ? "" : r.unit, wu) << "  "
       << pad(r.default_text, wd) << "  " << r.doc;
    if (!r.checks.empty()) os << " (" << r.checks << ")";
    os << "\n";
  }
  return os.str();
}

// ---------------------------------------------------------------------------------------------
// Components

bool ComponentConfig::operator==(const ComponentConfig& o) const {
  if (type != o.type) return false;
  if (!config || !o.config) return !config && !o.config;
  return config->write().sameAs(o.config->write());
}

void ComponentIo::read(const ConfigNode& n, ComponentConfig& c, const std::string& path,
                       ReadContext& ctx, std::type_index registry) {
  if (!ctx.registries) throw InternalError("reading a component needs the registries");
  const RegistryBase* reg = ctx.registries->find(registry);
  if (!reg) throw InternalError("component registry missing for " + path);
  const std::string kind = reg->kind();
  const auto types = reg->types();
  if (!n.isMap())
    failType(n, path, "a map with a 'type' key (" + kind + " types: " + joinNames(types) + ")");
  const ConfigNode::Entry* te = n.findEntry("type");
  std::string name;
  if (te) {
    const std::string tpath = joinPath(path, "type");
    if (ctx.marks) ctx.marks->record(tpath, path, te->key_mark, te->value.mark());
    if (!te->value.isScalar()) failType(te->value, tpath, "a " + kind + " type name");
    name = te->value.scalar();
    if (!reg->has(name)) {
      std::vector<std::string> all = types;
      for (const auto& t : types)
        for (const auto& a : reg->aliases(t)) all.push_back(a);
      failAt(te->value.mark(), tpath,
             "unknown " + kind + " type '" + name + "'" + didYouMean(name, all) + "; registered " +
                 kind + " types: " + joinNames(types));
    }
  } else if (!c.defaultType().empty()) {
    name = c.defaultType();
  } else {
    failAt(n.mark(), joinPath(path, "type"),
           "missing key 'type' (registered " + kind + " types: " + joinNames(types) + ")");
  }
  c.type = reg->canonical(name);
  c.config = reg->makeConfig(c.type);
  c.config->read(n, path, ctx);
}

void ComponentIo::readMissing(ComponentConfig& c, const std::string& path, ReadContext& ctx,
                              std::type_index registry) {
  if (c.defaultType().empty() || !ctx.registries) return;
  const RegistryBase* reg = ctx.registries->find(registry);
  if (!reg || !reg->has(c.defaultType())) return;
  c.type = reg->canonical(c.defaultType());
  c.config = reg->makeConfig(c.type);
}

ConfigNode ComponentIo::write(const ComponentConfig& c) {
  ConfigNode m = ConfigNode::makeMap();
  m.set("type", ConfigNode::makeScalar(c.type.empty() ? c.defaultType() : c.type));
  if (c.config) {
    const ConfigNode fields = c.config->write();
    for (const auto& e : fields.entries()) m.set(e.key, e.value);
  }
  return m;
}

std::string ComponentIo::typeName(const RegistrySet* reg, std::type_index registry) {
  const RegistryBase* r = reg ? reg->find(registry) : nullptr;
  if (!r) return "component type";
  return "one of the registered " + r->kind() + " types: " + joinNames(r->types()) +
         " (dynopt describe " + r->kind() + ")";
}

// ---------------------------------------------------------------------------------------------
// Registries

std::vector<std::string> RegistryBase::types() const {
  std::vector<std::string> t;
  for (const auto& i : infos_) t.push_back(i.type);
  return t;
}

const RegistryBase::Info* RegistryBase::info(const std::string& name) const {
  for (const auto& i : infos_) {
    if (i.type == name) return &i;
    for (const auto& a : i.aliases)
      if (a == name) return &i;
  }
  return nullptr;
}

void RegistryBase::addInfo(Info i) {
  if (info(i.type)) throw InternalError(kind_ + " type '" + i.type + "' registered twice");
  for (const auto& a : i.aliases)
    if (info(a)) throw InternalError(kind_ + " alias '" + a + "' registered twice");
  infos_.push_back(std::move(i));
}

std::string RegistryBase::canonical(const std::string& name) const {
  const Info* i = info(name);
  return i ? i->type : std::string();
}
std::string RegistryBase::summary(const std::string& type) const {
  const Info* i = info(type);
  return i ? i->summary : std::string();
}
std::vector<std::string> RegistryBase::aliases(const std::string& type) const {
  const Info* i = info(type);
  return i ? i->aliases : std::vector<std::string>{};
}
std::unique_ptr<AnyConfig> RegistryBase::makeConfig(const std::string& type) const {
  const Info* i = info(type);
  return i ? i->make() : nullptr;
}
SchemaRows RegistryBase::schema(const std::string& type, const RegistrySet* reg, int depth) const {
  SchemaRows rows;
  auto c = makeConfig(type);
  if (c) c->describe(rows, depth, reg);
  return rows;
}

const RegistryBase* RegistrySet::find(std::type_index id) const {
  for (const auto& [k, r] : regs_)
    if (k == id) return r.get();
  return nullptr;
}
const RegistryBase* RegistrySet::findKind(const std::string& kind) const {
  for (const auto& [k, r] : regs_)
    if (r->kind() == kind) return r.get();
  return nullptr;
}
std::vector<const RegistryBase*> RegistrySet::all() const {
  std::vector<const RegistryBase*> out;
  for (const auto& [k, r] : regs_) out.push_back(r.get());
  return out;
}

}  // namespace dynopt
