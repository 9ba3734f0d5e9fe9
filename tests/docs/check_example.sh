#!/bin/sh
# Runs an example script with ORIENT set to the built binary and compares its output
# with the .expected file beside it.
set -eu
script=$1
ORIENT=$2
export ORIENT
expected="${script%.sh}.expected"
actual=$(sh "$script")
if [ "$actual" != "$(cat "$expected")" ]; then
  echo "$script: output differs from $expected:"
  printf '%s\n' "$actual" | diff "$expected" - || true
  exit 1
fi
