// check's verdict on values given on the command line, for explain check to show.
#pragma once

#include <string>
#include <vector>

#include "cli/options.hpp"

namespace orient::cli {

/// The text check writes for `args` (the expected rotation as `from`, then the answer as
/// `given`), with the default tolerances; `status` gets check's exit status.
std::string check_verdict(Rep from, Rep given, const CommonOptions& common, const std::vector<std::string>& args,
                          int& status);

}  // namespace orient::cli
