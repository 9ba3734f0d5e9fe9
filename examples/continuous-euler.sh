#!/bin/sh
# A quaternion stream turning about z in steps of -90 degrees, as a tracker writes it
# (w >= 0, so the sign flips after the half turn). With --continuous each quaternion is
# the sign nearest the one before, and the Euler angles count on past -180 (-270, -360,
# -450) instead of jumping back, as Blender's compatible Euler angles do.
set -e
orient=${ORIENT:-orient}
here=$(dirname "$0")
echo "quaternions with --continuous:"
$orient convert --continuous < "$here/data/turning.csv"
echo "Euler angles, without and with --continuous:"
$orient quat2euler < "$here/data/turning.csv" | tr '\n' ' '
echo
$orient quat2euler --continuous < "$here/data/turning.csv" | tr '\n' ' '
echo
