#!/bin/sh
# A TUM trajectory (timestamp tx ty tz qx qy qz qw, '#' comments) to Euler angles, in one
# command: the quaternion is fields 5-8, scalar last; the rest passes through as it was.
set -e
orient=${ORIENT:-orient}
here=$(dirname "$0")
$orient quat2euler --scalar-last --columns 5-8 < "$here/data/trajectory.tum"
