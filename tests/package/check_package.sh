#!/bin/sh
# Installs a build tree into a temporary prefix, then configures, builds and runs a small
# project that uses orient::core through find_package(orient) against it.
#   check_package.sh BUILD_DIR [SANITIZED]
# Skipped (77) for a sanitized build: its library needs the sanitizer runtime, which the
# package rightly does not pass on to consumers (the release and ci builds test it).
set -eu
build=$1
[ "${2:-0}" = 1 ] && { echo "skipped: a sanitized build's library is no package to consume (tested in the release build)"; exit 77; }
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" > /dev/null
cmake -S "$here/consumer" -B "$tmp/build" -G Ninja -DCMAKE_PREFIX_PATH="$tmp/prefix" > "$tmp/configure.log" 2>&1 ||
  { cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/build" > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; exit 1; }
out=$("$tmp/build/consumer")
expected="0.844623 0.191342 0.461940 0.191342"
[ "$out" = "$expected" ] || { echo "consumer printed '$out', expected '$expected'"; exit 1; }
echo "find_package(orient) and orient::core work from an installed tree"
