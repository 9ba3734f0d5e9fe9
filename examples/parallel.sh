#!/bin/sh
# orient is a filter that keeps no state between records, so it scales on existing
# engines: a CSV split over every core by GNU parallel, in order, its header kept, gives
# the same bytes as one orient. Each job writes the header again; all but the first go.
# Exits 77 (skipped) without GNU parallel; scripts/setup.sh installs it.
set -e
orient=${ORIENT:-orient}
command -v parallel > /dev/null 2>&1 || { echo "skipped: GNU parallel is not installed"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
awk 'BEGIN { print "alpha,beta,gamma"
             for (i = 0; i < 20000; i++) printf "%d,%d,%d\n", i % 360 - 180, i % 181 - 90, (7 * i) % 360 - 180 }' \
  > "$tmp/angles.csv"
"$orient" euler2quat < "$tmp/angles.csv" > "$tmp/one.csv"
parallel --pipe --keep-order --header 1 --block 64k "$orient" euler2quat < "$tmp/angles.csv" |
  awk 'NR == 1 { header = $0; print; next } $0 != header' > "$tmp/parallel.csv"
cmp "$tmp/one.csv" "$tmp/parallel.csv"
echo "parallel output identical to one process: $(wc -l < "$tmp/one.csv") lines"
