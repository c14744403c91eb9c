#pragma once
/// \file named_list.hpp
/// `NamedList<T>`: an ordered map from names (or glob patterns) to values, kept in the order it
/// was written (later entries win where that matters), e.g. `{ "u": [-50, 50] }` or Ipopt's
/// pass-through options.
#include <string>
#include <utility>
#include <vector>

namespace dynopt {

template <class T>
struct NamedList {
  std::vector<std::pair<std::string, T>> items;
  bool empty() const { return items.empty(); }
  bool operator==(const NamedList&) const = default;
};

}  // namespace dynopt
