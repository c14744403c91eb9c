#include "engine/config/config_loader.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "engine/io/read_root.hpp"

namespace dynopt {

namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& file, const SourceMark& where, const std::string& path,
                     const std::string& what) {
  std::error_code ec;
  if (fs::is_directory(file, ec))
    failAt(where, path, what + "'" + file.string() + "' is a directory, not a file");
  // a device or pipe (/dev/zero, /dev/stdin, a FIFO) would block or never end
  if (fs::exists(file, ec) && !fs::is_regular_file(file, ec))
    failAt(where, path, what + "'" + file.string() + "' is not a regular file");
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    const std::string why = std::strerror(errno);
    failAt(where, path, what + "cannot open '" + file.string() + "' (" + why + ")");
  }
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

fs::path canonicalOf(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  return ec ? fs::absolute(p).lexically_normal() : c;
}

struct Loader {
  std::vector<fs::path> stack;  // canonical paths of files being loaded

  ConfigNode load(const fs::path& file, const SourceMark& where, const std::string& path) {
    const fs::path canon = canonicalOf(file);
    for (size_t i = 0; i < stack.size(); ++i)
      if (stack[i] == canon) {
        std::string chain;
        for (size_t j = i; j < stack.size(); ++j) chain += stack[j].filename().string() + " -> ";
        chain += canon.filename().string();
        failAt(where, path, "include cycle: " + chain);
      }
    const std::string label = file.lexically_normal().string();
    const SourceMark at = where.known() ? where : SourceMark{label, 0, 0};
    if (!readAllowed(file))
      failAt(at, path,
             "'" + file.string() + "' lies outside the folder reads are confined to ('" +
                 readRoot()->string() + "')");
    const std::string text = readText(file, at, path, "");
    ConfigNode root = parseYaml(text, label);
    if (root.isNull()) root = ConfigNode::makeMap({label, 1, 1});
    stack.push_back(canon);
    resolve(root, "");
    stack.pop_back();
    return root;
  }

  void resolve(ConfigNode& n, const std::string& path) {
    if (n.isSequence()) {
      for (size_t i = 0; i < n.items().size(); ++i) resolve(n.items()[i], indexPath(path, i));
      return;
    }
    if (!n.isMap()) return;
    for (auto& e : n.entries())
      if (e.key != "include") resolve(e.value, joinPath(path, e.key));
    const ConfigNode::Entry* inc = n.findEntry("include");
    if (!inc) return;
    const std::string ipath = joinPath(path, "include");
    std::vector<std::pair<std::string, SourceMark>> files;
    if (inc->value.isScalar()) {
      files.emplace_back(inc->value.scalar(), inc->value.mark());
    } else if (inc->value.isSequence()) {
      for (const auto& item : inc->value.items()) {
        if (!item.isScalar())
          failAt(item.mark(), ipath, "expected a file name, got " + std::string(item.kindName()));
        files.emplace_back(item.scalar(), item.mark());
      }
    } else {
      failAt(inc->value.mark(), ipath,
             "expected a file name or a list of file names, got " +
                 std::string(inc->value.kindName()));
    }
    ConfigNode merged = ConfigNode::makeMap(n.mark());
    for (const auto& [name, mark] : files) {
      if (name.empty()) failAt(mark, ipath, "empty file name");
      const fs::path base = fs::path(mark.file).parent_path();
      const fs::path target = fs::path(name).is_absolute() ? fs::path(name) : base / name;
      ConfigNode frag = load(target, mark, ipath);
      if (!frag.isMap())
        failAt(frag.mark(), "",
               "an included fragment must be a map of keys, got " + std::string(frag.kindName()));
      mergeInto(merged, frag);
    }
    ConfigNode own = n;
    own.erase("include");
    mergeInto(merged, own);
    merged.setMark(n.mark());
    n = std::move(merged);
  }
};

}  // namespace

ConfigNode loadConfigFile(const fs::path& file) {
  Loader l;
  ConfigNode root = l.load(file, SourceMark{}, "");
  if (!root.isMap())
    failAt(root.mark(), "",
           "a task file must be a map of keys (name, plant, problem, ...), got " +
               std::string(root.kindName()));
  return root;
}

std::vector<std::string> splitKeyPath(const std::string& p, const SourceMark& mark) {
  std::vector<std::string> segs;
  size_t i = 0;
  auto bad = [&](const std::string& why) {
    SourceMark m = mark;
    m.column += static_cast<int>(i);
    failAt(m, p, "malformed key path: " + why);
  };
  if (p.empty()) bad("empty");
  bool need_key = true;
  while (i < p.size()) {
    if (p[i] == '[') {
      const size_t close = p.find(']', i);
      if (close == std::string::npos) bad("missing ']'");
      std::string inner = p.substr(i + 1, close - i - 1);
      if (inner.size() >= 2 && inner.front() == '"' && inner.back() == '"') {
        segs.push_back(inner.substr(1, inner.size() - 2));
      } else {
        if (inner.empty() || inner.find_first_not_of("0123456789") != std::string::npos)
          bad("'[" + inner + "]' is neither a list index nor a quoted key");
        segs.push_back("[" + inner + "]");
      }
      i = close + 1;
      need_key = false;
      continue;
    }
    if (p[i] == '.') {
      if (need_key) bad("empty key");
      ++i;
      need_key = true;
      if (i == p.size()) bad("ends with '.'");
      continue;
    }
    if (!need_key) bad("expected '.' or '[' after ']'");
    size_t j = i;
    while (j < p.size() && p[j] != '.' && p[j] != '[') ++j;
    segs.push_back(p.substr(i, j - i));
    i = j;
    need_key = false;
  }
  return segs;
}

void applyOverride(ConfigNode& root, const std::string& a, int index) {
  const std::string file = "--set[" + std::to_string(index) + "]";
  const size_t eq = a.find('=');
  if (eq == std::string::npos || eq == 0)
    failAt({file, 1, 1}, "", "expected KEY.PATH=VALUE, got '" + a + "'");
  const std::string path = a.substr(0, eq);
  const std::string text = a.substr(eq + 1);
  const SourceMark pmark{file, 1, 1};
  const auto segs = splitKeyPath(path, pmark);
  ConfigNode value = parseYaml(text, file, 0, static_cast<int>(eq) + 1);
  if (value.isNull()) value.setMark({file, 1, static_cast<int>(eq) + 2});

  ConfigNode* cur = &root;
  std::string shown;
  for (size_t s = 0; s < segs.size(); ++s) {
    const std::string& seg = segs[s];
    const bool last = s + 1 == segs.size();
    const bool is_index = seg.size() > 2 && seg.front() == '[' && seg.back() == ']' &&
                          seg.find_first_not_of("0123456789", 1) == seg.size() - 1;
    if (is_index) {
      const size_t k = std::stoul(seg.substr(1, seg.size() - 2));
      const std::string here = indexPath(shown, k);
      if (!cur->isSequence())
        failAt(pmark, here,
               "'" + (shown.empty() ? std::string("(top level)") : shown) + "' is " +
                   cur->kindName() + ", not a list");
      if (k > cur->items().size() || (k == cur->items().size() && !last))
        failAt(
            pmark, here,
            "index out of range (the list has " + std::to_string(cur->items().size()) + " items)");
      shown = here;
      if (last) {
        if (k == cur->items().size())
          cur->push(value);
        else
          cur->items()[k] = value;
        return;
      }
      cur = &cur->items()[k];
      continue;
    }
    const std::string here = joinPath(shown, seg);
    if (!cur->isMap()) {
      if (cur->isNull() && !shown.empty()) {
        *cur = ConfigNode::makeMap(pmark);
      } else {
        failAt(pmark, here,
               "'" + (shown.empty() ? std::string("(top level)") : shown) + "' is " +
                   cur->kindName() + ", not a map with keys");
      }
    }
    shown = here;
    if (last) {
      cur->set(seg, value, pmark);
      return;
    }
    ConfigNode* child = cur->find(seg);
    if (!child) {
      cur->set(seg, ConfigNode::makeMap(pmark), pmark);
      child = cur->find(seg);
    }
    cur = child;
  }
}

ConfigNode loadConfig(const fs::path& file, const std::vector<std::string>& overrides) {
  ConfigNode root = loadConfigFile(file);
  for (size_t i = 0; i < overrides.size(); ++i)
    applyOverride(root, overrides[i], static_cast<int>(i) + 1);
  return root;
}

}  // namespace dynopt
