#!/usr/bin/env bash
# Installs Debian's clang-14 and its sanitizer and libFuzzer runtimes (as root), if missing.
set -euo pipefail
bash "$(dirname "$0")/../../scripts/apt-install.sh" clang-14 libclang-rt-14-dev
