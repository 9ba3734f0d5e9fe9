#include "cli/errors.hpp"

#include <algorithm>
#include <cctype>

#include <new>

namespace orient::cli {

int unexpected_failure(std::exception_ptr error, std::string& message) {
  try {
    std::rethrow_exception(error);
  } catch (const std::bad_alloc&) {
    message = "out of memory";
  } catch (const std::exception& e) {
    message = std::string("internal error: ") + e.what() + " (a bug: please report it)";
  } catch (...) {
    message = "internal error: an unknown exception (a bug: please report it)";
  }
  return kInternal;
}

std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  // Levenshtein distance, case-insensitive.
  auto lower = [](std::string t) {
    for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return t;
  };
  const std::string w = lower(word);
  std::string best;
  std::size_t best_distance = w.size() / 3 + 1;
  for (const std::string& candidate : candidates) {
    const std::string c = lower(candidate);
    if (c.size() >= 2 && w.size() > c.size() && w.compare(0, c.size(), c) == 0) return candidate;  // quaternion: quat
    std::vector<std::size_t> row(c.size() + 1);
    for (std::size_t j = 0; j <= c.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= w.size(); ++i) {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= c.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (w[i - 1] == c[j - 1] ? 0U : 1U)});
        diagonal = up;
      }
    }
    if (row[c.size()] < best_distance) {
      best_distance = row[c.size()];
      best = candidate;
    }
  }
  return best;
}

namespace {

// What users type from other tools, and orient's word for it (its first word must be one
// of the candidates: --rate is --fps only where --fps is taken).
struct OtherTool {
  std::string_view word;
  std::string_view orient;
};
constexpr OtherTool kOtherTools[] = {
    {"quat2rpy", "quat2euler --preset ros"},      {"rpy2quat", "euler2quat --preset ros"},
    {"quat2ypr", "quat2euler --preset aerospace"}, {"ypr2quat", "euler2quat --preset aerospace"},
    {"--rate", "--fps"},                          {"--hz", "--fps"},
    {"--frequency", "--fps"},                     {"--framerate", "--fps"},
    {"--file", "--input"},                        {"--in", "--input"},
    {"--out", "--output"},                        {"--rad", "--radians"},
    {"--xyzw", "--scalar-last"},
};

}  // namespace

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  for (const OtherTool& t : kOtherTools) {
    const std::string_view first = t.orient.substr(0, t.orient.find(' '));
    if (word == t.word && std::find(candidates.begin(), candidates.end(), first) != candidates.end()) {
      return "; orient's word for it is " + std::string(t.orient);
    }
  }
  const std::string n = nearest(word, candidates);
  return n.empty() ? std::string() : "; did you mean " + n + "?";
}

}  // namespace orient::cli
