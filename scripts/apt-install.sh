#!/usr/bin/env bash
# Installs the Debian packages named that are missing (as root), quietly; prints apt's log
# only when it fails. Used by setup.sh and tests/fuzz/install-clang.sh.
#   bash scripts/apt-install.sh PACKAGE...
set -euo pipefail
missing=()
for p in "$@"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
((${#missing[@]})) || exit 0
echo "installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
log=$(mktemp)
if ! { apt-get update -qq && apt-get install -y -qq --no-install-recommends "${missing[@]}"; } >"$log" 2>&1; then
  cat "$log"
  echo "apt-get failed" >&2
  exit 1
fi
rm -f "$log"
