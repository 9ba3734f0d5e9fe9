#!/bin/sh
# The frame lines of a BVH take, every joint at once: each joint's Z X Y rotation
# channels (intrinsic, --order ZXY) become a quaternion in place; the root position
# passes through. (sed keeps the lines after "Frame Time:".)
set -e
orient=${ORIENT:-orient}
here=$(dirname "$0")
sed '1,/^Frame Time:/d' "$here/data/walk.bvh" |
  $orient euler2quat --order ZXY --columns 4-6 --columns 7-9
