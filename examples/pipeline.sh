#!/bin/sh
# A text stream of Euler angles through two commands: each record a 4x4 matrix.
set -e
orient=${ORIENT:-orient}
printf '0 0 0\n0 0 90\n90 0 0\n# a comment line is skipped\n0 -90 0\n' |
  $orient euler2quat | $orient quat2mat --4x4
