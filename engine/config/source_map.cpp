#include "engine/config/source_map.hpp"

namespace dynopt {

void SourceMap::record(const std::string& path, const std::string& parent, const SourceMark& key,
                       const SourceMark& value) {
  marks_[path] = Marks{parent, key, value};
}

namespace {
/// "a.b[2]" -> "a.b", "a.b" -> "a", "a[\"v/*\"]" -> "a", "a" -> "".
std::string parentPath(const std::string& p) {
  if (p.empty()) return p;
  if (p.back() == ']') {
    const size_t open = p.size() >= 2 && p[p.size() - 2] == '"' ? p.rfind("[\"") : p.rfind('[');
    return open == std::string::npos ? std::string() : p.substr(0, open);
  }
  const size_t dot = p.rfind('.');
  const size_t br = p.rfind(']');
  if (dot == std::string::npos) return std::string();
  if (br != std::string::npos && br > dot) return p.substr(0, br + 1);
  return p.substr(0, dot);
}
}  // namespace

SourceMark SourceMap::find(const std::string& path, bool want_key) const {
  std::string p = path;
  for (int guard = 0; guard < 1000; ++guard) {
    const auto it = marks_.find(p);
    if (it == marks_.end()) {
      if (p.empty()) break;
      p = parentPath(p);
      continue;
    }
    const Marks& m = it->second;
    if (want_key && m.key.known()) return m.key;
    if (m.value.known()) return m.value;
    if (m.key.known()) return m.key;
    if (m.parent == p) break;
    p = m.parent;
  }
  return fallback_;
}

SourceMark SourceMap::key(const std::string& path) const { return find(path, true); }
SourceMark SourceMap::value(const std::string& path) const { return find(path, false); }

void SourceMap::fail(const std::string& path, const std::string& what) const {
  failAt(key(path), path, what);
}

}  // namespace dynopt
