#include "engine/config/config_node.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cstdio>
#include <sstream>

namespace dynopt {

std::string SourceMark::str() const {
  if (!known()) return file.empty() ? std::string("<unknown>") : file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string locatedMessage(const SourceMark& mark, const std::string& path,
                           const std::string& what) {
  std::string s = mark.str() + ": ";
  if (!path.empty()) s += path + ": ";
  return s + what;
}

void failAt(const SourceMark& mark, const std::string& path, const std::string& what) {
  throw ConfigError(locatedMessage(mark, path, what));
}

ConfigNode ConfigNode::makeNull(SourceMark m) {
  ConfigNode n;
  n.mark_ = std::move(m);
  return n;
}
ConfigNode ConfigNode::makeScalar(std::string text, Style style, SourceMark m) {
  ConfigNode n;
  n.kind_ = Kind::Scalar;
  n.scalar_ = std::move(text);
  n.style_ = style;
  n.mark_ = std::move(m);
  return n;
}
ConfigNode ConfigNode::makeMap(SourceMark m) {
  ConfigNode n;
  n.kind_ = Kind::Map;
  n.mark_ = std::move(m);
  return n;
}
ConfigNode ConfigNode::makeSequence(SourceMark m) {
  ConfigNode n;
  n.kind_ = Kind::Sequence;
  n.mark_ = std::move(m);
  return n;
}

const char* ConfigNode::kindName() const {
  switch (kind_) {
    case Kind::Null:
      return "nothing (null)";
    case Kind::Scalar:
      return "a value";
    case Kind::Map:
      return "a map";
    case Kind::Sequence:
      return "a list";
  }
  return "?";
}

const ConfigNode::Entry* ConfigNode::findEntry(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}
const ConfigNode* ConfigNode::find(const std::string& key) const {
  const Entry* e = findEntry(key);
  return e ? &e->value : nullptr;
}
ConfigNode* ConfigNode::find(const std::string& key) {
  for (auto& e : entries_)
    if (e.key == key) return &e.value;
  return nullptr;
}
void ConfigNode::set(const std::string& key, ConfigNode value, SourceMark key_mark) {
  for (auto& e : entries_)
    if (e.key == key) {
      e.value = std::move(value);
      if (key_mark.known()) e.key_mark = std::move(key_mark);
      return;
    }
  entries_.push_back({key, std::move(key_mark), std::move(value)});
}
bool ConfigNode::erase(const std::string& key) {
  for (auto it = entries_.begin(); it != entries_.end(); ++it)
    if (it->key == key) {
      entries_.erase(it);
      return true;
    }
  return false;
}
std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> k;
  for (const auto& e : entries_) k.push_back(e.key);
  return k;
}

bool ConfigNode::sameAs(const ConfigNode& o) const {
  if (kind_ != o.kind_) return false;
  switch (kind_) {
    case Kind::Null:
      return true;
    case Kind::Scalar:
      return scalar_ == o.scalar_ && style_ == o.style_;
    case Kind::Map:
      if (entries_.size() != o.entries_.size()) return false;
      for (size_t i = 0; i < entries_.size(); ++i)
        if (entries_[i].key != o.entries_[i].key || !entries_[i].value.sameAs(o.entries_[i].value))
          return false;
      return true;
    case Kind::Sequence:
      if (items_.size() != o.items_.size()) return false;
      for (size_t i = 0; i < items_.size(); ++i)
        if (!items_[i].sameAs(o.items_[i])) return false;
      return true;
  }
  return false;
}

namespace {

SourceMark markOf(const YAML::Mark& m, const std::string& file, int lo, int co) {
  if (m.line < 0) return {file, 0, 0};
  // column offsets apply to the first line only (a --set value is one line)
  return {file, m.line + 1 + lo, m.column + 1 + (m.line == 0 ? co : 0)};
}

ConfigNode convert(const YAML::Node& n, const std::string& file, int lo, int co, int depth,
                   const SourceMark& fallback) {
  if (depth > 100) failAt(fallback, "", "nesting too deep (recursive alias?)");
  SourceMark m = markOf(n.Mark(), file, lo, co);
  if (!m.known()) m = fallback;
  switch (n.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return ConfigNode::makeNull(m);
    case YAML::NodeType::Scalar: {
      const std::string& tag = n.Tag();
      const bool quoted = !(tag == "?" || tag.empty() || tag == "tag:yaml.org,2002:int" ||
                            tag == "tag:yaml.org,2002:float" || tag == "tag:yaml.org,2002:bool");
      return ConfigNode::makeScalar(
          n.Scalar(), quoted ? ConfigNode::Style::Quoted : ConfigNode::Style::Plain, m);
    }
    case YAML::NodeType::Sequence: {
      ConfigNode s = ConfigNode::makeSequence(m);
      for (const auto& item : n) s.push(convert(item, file, lo, co, depth + 1, m));
      return s;
    }
    case YAML::NodeType::Map: {
      ConfigNode map = ConfigNode::makeMap(m);
      for (auto it = n.begin(); it != n.end(); ++it) {
        SourceMark km = markOf(it->first.Mark(), file, lo, co);
        if (!km.known()) km = m;
        if (!it->first.IsScalar()) failAt(km, "", "map keys must be plain names");
        const std::string key = it->first.Scalar();
        if (map.findEntry(key)) {
          const auto* prev = map.findEntry(key);
          failAt(km, key,
                 "duplicate key (first given at line " + std::to_string(prev->key_mark.line) + ")");
        }
        SourceMark vfallback = km;
        ConfigNode v = convert(it->second, file, lo, co, depth + 1, vfallback);
        if (v.isNull()) v.setMark(km);  // yaml-cpp marks an empty value at the next line
        map.entries().push_back({key, km, std::move(v)});
      }
      return map;
    }
  }
  return ConfigNode::makeNull(m);
}

bool plainKey(const std::string& k) {
  if (k.empty()) return false;
  for (char c : k)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\x%02x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

std::string keyText(const std::string& k) {
  // keys are emitted plain when they are simple words, quoted otherwise ("v/*", "*", ...)
  bool simple = !k.empty() && (std::isalpha(static_cast<unsigned char>(k[0])) || k[0] == '_');
  for (char c : k)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) simple = false;
  return simple ? k : quote(k);
}

std::string scalarText(const ConfigNode& n) {
  if (n.isNull()) return "null";
  return n.style() == ConfigNode::Style::Quoted ? quote(n.scalar()) : n.scalar();
}

bool flowable(const ConfigNode& n) {
  if (n.isScalar() || n.isNull()) return true;
  if (n.isMap()) return n.entries().empty();
  if (n.items().empty()) return true;
  for (const auto& i : n.items())
    if (!(i.isScalar() || i.isNull())) return false;
  return true;
}

std::string flowText(const ConfigNode& n) {
  if (n.isMap()) return "{}";
  if (n.isSequence()) {
    std::string s = "[";
    for (size_t i = 0; i < n.items().size(); ++i) {
      if (i) s += ", ";
      s += scalarText(n.items()[i]);
    }
    return s + "]";
  }
  return scalarText(n);
}

void emitBlock(std::ostringstream& os, const ConfigNode& n, int indent, bool first_inline);

/// Emits a map entry or list item value following "key:" or "-".
void emitValue(std::ostringstream& os, const ConfigNode& v, int indent) {
  if (flowable(v)) {
    os << ' ' << flowText(v) << '\n';
  } else {
    os << '\n';
    emitBlock(os, v, indent, false);
  }
}

void emitBlock(std::ostringstream& os, const ConfigNode& n, int indent, bool first_inline) {
  const std::string pad(indent, ' ');
  bool first = true;
  if (n.isMap()) {
    for (const auto& e : n.entries()) {
      if (!(first && first_inline)) os << pad;
      first = false;
      os << keyText(e.key) << ':';
      emitValue(os, e.value, indent + 2);
    }
  } else if (n.isSequence()) {
    for (const auto& item : n.items()) {
      if (!(first && first_inline)) os << pad;
      first = false;
      os << '-';
      if (item.isMap() && !item.entries().empty()) {
        os << ' ';
        emitBlock(os, item, indent + 2, true);
      } else {
        emitValue(os, item, indent + 2);
      }
    }
  } else {
    os << pad << scalarText(n) << '\n';
  }
}

}  // namespace

ConfigNode fromYaml(const YAML::Node& n, const std::string& file, int line_offset,
                    int column_offset) {
  return convert(n, file, line_offset, column_offset, 0, SourceMark{file, 1 + line_offset, 1});
}

ConfigNode parseYaml(const std::string& text, const std::string& file, int line_offset,
                     int column_offset) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    SourceMark m = markOf(e.mark, file, line_offset, column_offset);
    if (!m.known()) m = {file, 1 + line_offset, 1};
    failAt(m, "", "YAML syntax error: " + e.msg);
  }
  try {
    return fromYaml(doc, file, line_offset, column_offset);
  } catch (const YAML::Exception& e) {
    SourceMark m = markOf(e.mark, file, line_offset, column_offset);
    if (!m.known()) m = {file, 1 + line_offset, 1};
    failAt(m, "", std::string("YAML error: ") + e.msg);
  }
}

std::string emitYaml(const ConfigNode& n) {
  std::ostringstream os;
  if (n.isMap() && n.entries().empty()) return "{}\n";
  if (n.isMap() || n.isSequence())
    emitBlock(os, n, 0, false);
  else
    os << scalarText(n) << '\n';
  return os.str();
}

void mergeInto(ConfigNode& base, const ConfigNode& over) {
  if (base.isMap() && over.isMap()) {
    for (const auto& e : over.entries()) {
      ConfigNode::Entry* b = nullptr;
      for (auto& be : base.entries())
        if (be.key == e.key) b = &be;
      if (b) {
        mergeInto(b->value, e.value);
        b->key_mark = e.key_mark;
      } else {
        base.entries().push_back(e);
      }
    }
    return;
  }
  base = over;
}

std::string joinPath(const std::string& prefix, const std::string& key) {
  if (plainKey(key)) return prefix.empty() ? key : prefix + "." + key;
  return prefix + "[" + quote(key) + "]";
}

std::string indexPath(const std::string& prefix, size_t i) {
  return prefix + "[" + std::to_string(i) + "]";
}

}  // namespace dynopt
