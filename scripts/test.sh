#!/usr/bin/env bash
# Builds (if needed) and runs the whole test suite: core, lecture, CLI, docs, examples.
# ORIENT_PRESET picks the CMake preset: release (default), ci (warnings as errors), dev (ASan+UBSan).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${ORIENT_PRESET:-release}
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
ctest --preset "$preset"
