#!/bin/sh
# A glTF rotation channel (time, then x y z w) resampled at 10 frames a second on a
# global grid from 0 to 0.5 s. Frame times are exact (0.3 at frame 3, never
# 0.30000000000000004), so every channel of a file can be resampled on one grid.
set -e
orient=${ORIENT:-orient}
here=$(dirname "$0")
$orient interp --scalar-last --fps 10 --start 0 --end 0.5 < "$here/data/gltf-channel.jsonl"
