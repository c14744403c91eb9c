#pragma once
/// \file error.hpp
/// Error types. `InputError` means the user's input (config, model, data file) is wrong and maps
/// to exit code 2; anything else is an internal error (exit code 1).
#include <stdexcept>
#include <string>

namespace dynopt {

/// Bad user input. The message already names the file, line, column and key path when known.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Internal inconsistency (a bug in dynopt, not in the input).
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

#define DYNOPT_ASSERT(cond, msg)                                                          \
  do {                                                                                    \
    if (!(cond))                                                                          \
      throw ::dynopt::InternalError(std::string(__FILE__) + ":" + std::to_string(__LINE__) + \
                                    ": " + (msg));                                        \
  } while (0)

}  // namespace dynopt
