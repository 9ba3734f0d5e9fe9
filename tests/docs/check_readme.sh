#!/bin/sh
# Runs every command of the README's ```console blocks ("$ ..." lines followed by the
# output they show) from the repository root with the built orient first on PATH, and
# compares the output; a "..." line ends the comparison for that command. Commands shown
# without output (reading files that are not in the repository) are not run.
set -eu
readme=$1 orient=$2
root=$(dirname "$readme")
PATH=$(cd "$(dirname "$orient")" && pwd):$PATH
export PATH
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
awk -v dir="$tmp" '
  /^```console/ { inblock = 1; next }
  /^```/ { inblock = 0; next }
  inblock && /^\$ / { n++; cmd = substr($0, 3); sub(/ +#.*$/, "", cmd); print cmd > (dir "/" n ".cmd"); printf "" > (dir "/" n ".out"); next }
  inblock && n { print > (dir "/" n ".out") }
' "$readme"
status=0 count=0
for c in "$tmp"/*.cmd; do
  expected=${c%.cmd}.out
  [ -s "$expected" ] || continue
  count=$((count + 1))
  if grep -q '^\.\.\.$' "$expected"; then
    lines=$(($(grep -n '^\.\.\.$' "$expected" | head -1 | cut -d: -f1) - 1))
  else
    lines=$(wc -l < "$expected")
  fi
  actual=$(cd "$root" && sh -c "$(cat "$c")" 2>&1 | head -n "$lines")
  if [ "$actual" != "$(head -n "$lines" "$expected")" ]; then
    printf 'README: $ %s\n' "$(cat "$c")"
    echo "expected:"; head -n "$lines" "$expected"
    echo "got:"; echo "$actual"
    status=1
  fi
done
[ "$count" -gt 0 ] || { echo "no README examples found"; exit 1; }
exit $status
