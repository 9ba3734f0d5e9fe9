#!/usr/bin/env bash
# Installs whatever orient needs that is missing (Debian 12, as root), builds the release
# preset's binary (only it: scripts/test.sh builds the tests), and prints a lecture
# example. Safe to run again: it installs nothing twice.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/apt-install.sh cmake ninja-build g++ libglm-dev libcli11-dev nlohmann-json3-dev \
  catch2 groff-base dpkg-dev parallel  # (dpkg-dev and parallel: the .deb and parallel tests)

preset=${ORIENT_PRESET:-release}
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" --target orient  # (the tests: scripts/test.sh builds them)
echo "setup: built build/$preset/orient. The lecture's R(45, 45, 45) as a quaternion (w x y z):"
echo "\$ orient euler2quat 45 45 45"
"build/$preset/orient" euler2quat 45 45 45
