#pragma once
/// \file config_node.hpp
/// `ConfigNode`: dynopt's own YAML tree, converted once from yaml-cpp so that every node keeps the
/// file it came from. Includes merge nodes of several files and `--set` overrides add nodes from
/// the command line, so a single yaml-cpp document cannot name the right file in messages.
///
/// Marks are 1-based (yaml-cpp's `Mark()` is 0-based). Maps keep their key order; duplicate keys
/// are rejected when a file is read.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/error.hpp"

namespace YAML {
class Node;
}

namespace dynopt {

/// Where a node was written: file (or "--set[k]" for the k-th command-line override), 1-based
/// line and column. `line == 0` means "unknown" (a default that was never written).
struct SourceMark {
  std::string file;
  int line = 0;
  int column = 0;
  bool known() const { return line > 0; }
  /// "file:line:col" (or just "file" when the line is unknown).
  std::string str() const;
};

/// A located config error. Its message is already "FILE:LINE:COL: KEY.PATH: what is wrong".
class ConfigError : public InputError {
 public:
  using InputError::InputError;
};

/// Builds the one-line message `FILE:LINE:COL: KEY.PATH: what` (path omitted when empty).
std::string locatedMessage(const SourceMark& mark, const std::string& path,
                           const std::string& what);
/// Throws a ConfigError with `locatedMessage`.
[[noreturn]] void failAt(const SourceMark& mark, const std::string& path, const std::string& what);

class ConfigNode {
 public:
  enum class Kind { Null, Scalar, Map, Sequence };
  /// How a scalar was written: plain (`1.5`, `yes`) or quoted / explicitly tagged as a string.
  enum class Style { Plain, Quoted };

  struct Entry;

  // Declared here, defaulted below where Entry is complete (std::vector<Entry> needs a complete
  // Entry in its special members; clang instantiates them at the first use).
  ConfigNode();
  ConfigNode(const ConfigNode&);
  ConfigNode(ConfigNode&&) noexcept;
  ConfigNode& operator=(const ConfigNode&);
  ConfigNode& operator=(ConfigNode&&) noexcept;
  ~ConfigNode();
  static ConfigNode makeNull(SourceMark m = {});
  static ConfigNode makeScalar(std::string text, Style style = Style::Plain, SourceMark m = {});
  static ConfigNode makeMap(SourceMark m = {});
  static ConfigNode makeSequence(SourceMark m = {});

  Kind kind() const { return kind_; }
  bool isNull() const { return kind_ == Kind::Null; }
  bool isScalar() const { return kind_ == Kind::Scalar; }
  bool isMap() const { return kind_ == Kind::Map; }
  bool isSequence() const { return kind_ == Kind::Sequence; }
  /// "null", "value", "map", "list" (for messages).
  const char* kindName() const;

  const std::string& scalar() const { return scalar_; }
  Style style() const { return style_; }
  const SourceMark& mark() const { return mark_; }
  void setMark(const SourceMark& m) { mark_ = m; }

  // --- maps (ordered) ---
  const std::vector<Entry>& entries() const { return entries_; }
  std::vector<Entry>& entries() { return entries_; }
  const ConfigNode* find(const std::string& key) const;
  ConfigNode* find(const std::string& key);
  const Entry* findEntry(const std::string& key) const;
  /// Sets (replacing in place, or appending) `key`.
  void set(const std::string& key, ConfigNode value, SourceMark key_mark = {});
  bool erase(const std::string& key);
  std::vector<std::string> keys() const;

  // --- sequences ---
  const std::vector<ConfigNode>& items() const { return items_; }
  std::vector<ConfigNode>& items() { return items_; }
  void push(ConfigNode n);

  /// Structural equality (kinds, texts, keys, order); marks are ignored.
  bool sameAs(const ConfigNode& o) const;

 private:
  Kind kind_ = Kind::Null;
  std::string scalar_;
  Style style_ = Style::Plain;
  SourceMark mark_;
  std::vector<Entry> entries_;
  std::vector<ConfigNode> items_;
};

struct ConfigNode::Entry {
  std::string key;
  SourceMark key_mark;
  ConfigNode value;
};

inline ConfigNode::ConfigNode() = default;
inline ConfigNode::ConfigNode(const ConfigNode&) = default;
inline ConfigNode::ConfigNode(ConfigNode&&) noexcept = default;
inline ConfigNode& ConfigNode::operator=(const ConfigNode&) = default;
inline ConfigNode& ConfigNode::operator=(ConfigNode&&) noexcept = default;
inline ConfigNode::~ConfigNode() = default;
inline void ConfigNode::push(ConfigNode n) { items_.push_back(std::move(n)); }

/// Converts a yaml-cpp node, labelling every mark with `file` and adding `line_offset` /
/// `column_offset` to the (1-based) marks. Duplicate map keys, non-scalar keys and aliases of
/// maps are handled here (duplicates are errors).
ConfigNode fromYaml(const YAML::Node& n, const std::string& file, int line_offset = 0,
                    int column_offset = 0);

/// Parses YAML text (errors become ConfigError at the syntax error's mark).
ConfigNode parseYaml(const std::string& text, const std::string& file, int line_offset = 0,
                     int column_offset = 0);

/// Block-style YAML text of a tree. Scalars are written as stored: plain ones as is, quoted ones
/// double-quoted with escapes. Sequences of scalars and empty maps / lists use flow style.
std::string emitYaml(const ConfigNode& n);

/// Deep merge: maps merge key by key (recursively), anything else is replaced by `over`.
void mergeInto(ConfigNode& base, const ConfigNode& over);

/// Path element for messages: "a.b[2].c"; keys that are not plain identifiers are written
/// `["v/*"]`.
std::string joinPath(const std::string& prefix, const std::string& key);
std::string indexPath(const std::string& prefix, size_t i);

}  // namespace dynopt
