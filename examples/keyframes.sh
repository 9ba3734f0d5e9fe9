#!/bin/sh
# Keyframes in CSV (Euler angles in degrees, default xyz) with a frame column, a time and
# a note, turned into 4x4 homogeneous matrices for a renderer: the other columns pass
# through in place, and the header follows.
set -e
orient=${ORIENT:-orient}
here=$(dirname "$0")
$orient euler2mat --4x4 --input "$here/keyframes.csv"
