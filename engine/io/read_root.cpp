#include "engine/io/read_root.hpp"

#include <algorithm>
#include <system_error>

namespace dynopt {

namespace fs = std::filesystem;

namespace {

std::optional<fs::path>& root() {
  static std::optional<fs::path> r;
  return r;
}

fs::path canonicalOf(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  if (ec) c = fs::absolute(p).lexically_normal();
  if (!c.has_filename() && c.has_relative_path()) c = c.parent_path();  // "/a/b/" -> "/a/b"
  return c;
}

}  // namespace

ScopedReadRoot::ScopedReadRoot(const fs::path& r) : previous_(root()) {
  root() = canonicalOf(r);
}

ScopedReadRoot::~ScopedReadRoot() { root() = previous_; }

const std::optional<fs::path>& readRoot() { return root(); }

bool readAllowed(const fs::path& file) {
  if (!root()) return true;
  const fs::path c = canonicalOf(file);
  // segment by segment: /tmp/in does not contain /tmp/in2/x
  auto f = c.begin();
  for (const fs::path& seg : *root()) {
    if (f == c.end() || *f != seg) return false;
    ++f;
  }
  return true;
}

}  // namespace dynopt
