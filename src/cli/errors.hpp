// Usage errors (exit status 2). Input errors (3) and I/O errors (4) live in io/errors.hpp.
#pragma once

#include <stdexcept>
#include <string>

namespace orient::cli {

/// A command line that cannot be run: an unknown option, a wrong number of values.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The documented exit statuses (SPEC.md, "Bad input").
enum ExitStatus : int {
  kSuccess = 0,
  kMismatch = 1,  // check: the answer is not the expected rotation
  kUsage = 2,
  kInvalidInput = 3,
  kIoFailure = 4,
};

}  // namespace orient::cli
