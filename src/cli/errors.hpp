// Usage errors (exit status 2). Input errors (3) and I/O errors (4) live in io/errors.hpp.
#pragma once

#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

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
  kInternal = 5,  // an exception nothing else maps: a bug (or memory exhausted)
};

/// The candidate nearest `word` (a typo: quat2eulr for quat2euler, quaternion for quat),
/// or empty when none is near: within a third of the word's length in edits, or a
/// candidate the word starts with.
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);

/// "; did you mean X?" for nearest(word, candidates), or empty.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

/// The message and status of an exception that none of orient's error types describes
/// (out of memory, a library's own exception, a bug): never an abort without a word.
int unexpected_failure(std::exception_ptr error, std::string& message);

}  // namespace orient::cli
