#!/bin/sh
# The lecture's numerical examples, replayed with orient. Run: ORIENT=path/to/orient sh lecture.sh
set -e
orient=${ORIENT:-orient}
run() { echo "\$ orient $*"; $orient "$@"; }

# Quaternions: ij = k, ii = -1
run compose 0 1 0 0  0 0 1 0
run compose 0 1 0 0  0 1 0 0

# Euler angles: R(45, 45, 45) = Rz Ry Rx, as a quaternion and as the slide's printed
# 4x4 matrix, which acts on row vectors (P' = P R)
run euler2quat 45 45 45
run euler2mat --row-vectors --4x4 --precision 6 45 45 45

# The airplane: glRotatef(45,1,0,0); glRotatef(45,0,1,0); glRotatef(45,0,0,1)
run euler2quat --order XYZ 45 45 45

# Pitch, yaw and roll by pi/4, printed as on the slides (x y z w)
run axis2quat --scalar-last --precision 6 1 0 0 45
run axis2quat --scalar-last --precision 6 0 1 0 -45
run axis2quat --scalar-last --precision 6 --radians 0 0 1 0.7853981633974483

# Smooth interpolation: the keyframes (0,0,0) and (90,90,0), and the angles halfway
run euler2quat 90 90 0
run euler2quat 45 45 0
