#!/bin/sh
# KITTI poses (12 numbers a line: the 3x4 [R|t] row by row) to TUM's tx ty tz qx qy qz qw;
# paste adds the timestamps of a TUM file. The second line is rounded to four decimals,
# as files often are: orient takes the nearest rotation (within rounding, so no warning).
# The translations come out as the same numbers.
set -e
orient=${ORIENT:-orient}
here=$(dirname "$0")
printf '0.0\n0.1\n0.2\n' > "${TMPDIR:-/tmp}/kitti-times.$$"
$orient mat2quat --pose --scalar-last < "$here/data/kitti-poses.txt" | paste -d' ' "${TMPDIR:-/tmp}/kitti-times.$$" -
rm -f "${TMPDIR:-/tmp}/kitti-times.$$"
