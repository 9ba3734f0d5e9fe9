// Runs the orient binary as a user would, capturing its exit status and output.
#pragma once

#include <string>
#include <vector>

namespace orient::test {

struct Result {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs `orient ARGS...` with `input` on standard input.
Result run_orient(const std::vector<std::string>& args, const std::string& input = "");

/// Runs `sh -c SCRIPT` with ORIENT set to the binary's path (for pipelines).
Result run_shell(const std::string& script, const std::string& input = "");

/// The numbers of a line of output, split on spaces and commas.
std::vector<double> numbers(const std::string& text);

/// Whether `text` contains `part` (a message, a line of output).
inline bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// Splits whitespace-separated arguments: "euler2quat 45 45 45".
std::vector<std::string> words(const std::string& text);

}  // namespace orient::test
