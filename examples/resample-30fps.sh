#!/bin/sh
# The keyframes of keyframes.csv (a time column in seconds, Euler angles in degrees)
# resampled at 30 frames per second (--fps 30: exactly 1/30) with a squad spline, smooth in time, as quaternions.
# Each output record is a time and a rotation; the frame and note columns are not carried
# into samples between keyframes.
set -e
orient=${ORIENT:-orient}
here=$(dirname "$0")
$orient interp --from euler --to quat --method squad --fps 30 \
  --precision 6 --input "$here/keyframes.csv"
