#pragma once
/// \file source_map.hpp
/// `SourceMap`: where each key path of a typed config was written, so that errors found after
/// reading (an unknown variable name in `problem.bounds`, a builder refusing a value) still
/// point at the right file, line and column.
#include <map>
#include <string>

#include "engine/config/config_node.hpp"

namespace dynopt {

class SourceMap {
 public:
  /// Records the marks of `path` (a child of `parent`).
  void record(const std::string& path, const std::string& parent, const SourceMark& key,
              const SourceMark& value);
  /// Mark of the key at `path`, falling back to its value, then to the nearest written parent,
  /// then to `fallback()`.
  SourceMark key(const std::string& path) const;
  /// Mark of the value at `path` (falls back like `key`).
  SourceMark value(const std::string& path) const;
  bool has(const std::string& path) const { return marks_.count(path) > 0; }
  /// Mark used when nothing better is known (the task file).
  void setFallback(SourceMark m) { fallback_ = std::move(m); }
  const SourceMark& fallback() const { return fallback_; }

  /// Throws ConfigError "MARK: path: what" at the key mark of `path`.
  [[noreturn]] void fail(const std::string& path, const std::string& what) const;

 private:
  struct Marks {
    std::string parent;
    SourceMark key, value;
  };
  SourceMark find(const std::string& path, bool want_key) const;
  std::map<std::string, Marks> marks_;
  SourceMark fallback_;
};

}  // namespace dynopt
