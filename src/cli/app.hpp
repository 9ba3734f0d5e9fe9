#pragma once

namespace orient::cli {

/// Parses the command line, runs the command, maps every error to its exit status.
int run(int argc, char** argv);

}  // namespace orient::cli
