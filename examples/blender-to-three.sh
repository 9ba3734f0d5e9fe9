#!/bin/sh
# Blender keyframes (rotation_euler in the XYZ mode, degrees, Z up) to three.js Euler
# angles (order 'XYZ', Y up), in one command: the sequence, the listing and the axes all
# change; the frame column passes through.
set -e
orient=${ORIENT:-orient}
here=$(dirname "$0")
$orient convert --from euler --to euler --preset blender --to-preset three --precision 4 \
  < "$here/data/blender-keys.csv"
