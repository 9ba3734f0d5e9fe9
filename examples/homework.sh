#!/bin/sh
# Checking the lecture's numbers as a student would: is an answer right, and if not, why?
orient=${ORIENT:-orient}
run() { echo "\$ orient $*"; $orient "$@"; echo "[status $?]"; }

# R(45, 45, 45) as a quaternion, rounded to 3 decimals: right to them.
run check --from euler --given quat 45 45 45  0.845 0.191 0.462 0.191
# R(30, 45, 60) to 2 decimals: right to them; a matrix with one entry not to its 4 decimals.
run check --from euler --given quat 30 45 60  0.82 0.02 0.44 0.36
run check --from euler --given mat 0 0 45  0.7 -0.7071 0 0.7071 0.7071 0 0 0 1
# Values as students write them: sqrt(2)/2 is exact.
run check --from euler --given quat 0 0 90  "sqrt(2)/2" 0 0 "√2/2"
# The same answer for the airplane's glRotatef order (intrinsic XYZ): a convention mix-up.
run check --from euler --given quat --order XYZ 45 45 45  0.845 0.191 0.462 0.191
# The slide's matrix written as the row-vector form, checked as column vectors.
run check --from euler --given mat 45 45 45  0.5 0.5 -0.7071 -0.1464 0.8536 0.5 0.8536 -0.1464 0.5
# An answer that is no rotation is a wrong answer: a quaternion of norm 2, and a matrix
# with one sign slipped (a reflection), with the slip named.
run check --given quat 1 0 0 0  2 0 0 0
run check --from euler --given mat 0 0 90  0 -1 0 -1 0 0 0 0 1
# One angle wrong, named.
run check --from euler --given euler 10 20 30  10 25 30
# Which flags make the printed quaternion out of the printed matrix?
run identify --from mat --given quat 0.55 0.82 0.06 -0.43 0.22 0.87 0.71 -0.51 0.48  -0.46, -0.21, -0.41, 0.75
# Why matrix to quaternion by the trace fails at 180 degrees.
run explain mat2quat 1 0 0  0 -1 0  0 0 -1
