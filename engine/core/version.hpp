#pragma once
/// \file version.hpp
/// dynopt's version string (the project version of CMakeLists.txt). A build may define
/// DYNOPT_VERSION="x.y.z"; otherwise the value below is used.

namespace dynopt {

inline const char* dynoptVersion() {
#ifdef DYNOPT_VERSION
  return DYNOPT_VERSION;
#else
  return "0.1.0";
#endif
}

}  // namespace dynopt
