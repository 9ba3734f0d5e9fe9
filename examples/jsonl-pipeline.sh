#!/bin/sh
# JSON Lines through two commands in a pipe: intrinsic ZYX angles (yaw, pitch, roll) to
# quaternions, then each composed with a fixed 90-degree turn about z applied first
# (--right), written as axis-angle. The "id" field passes through both commands.
set -e
orient=${ORIENT:-orient}
printf '%s\n' \
  '{"id":"a","alpha":90,"beta":0,"gamma":0}' \
  '{"id":"b","alpha":0,"beta":0,"gamma":45}' |
  $orient euler2quat --order ZYX |
  $orient compose --right 0.7071067811865476,0,0,0.7071067811865476 --to axis --precision 6
