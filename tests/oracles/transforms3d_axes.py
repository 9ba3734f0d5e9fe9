"""transforms3d's (and ROS tf.transformations') axes names as --order, against transforms3d
itself: for all 24 names, euler2quat and euler2mat of random angles and quat2euler of
random rotations (away from gimbal lock, where the two choose different zero angles, and
for xzx, yxy, zyz as the other of the two solutions, as the man page says), radians, at
1e-12.
    python transforms3d_axes.py ORIENT"""
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from oracle import SKIP, check, check_rotation, done, orient

try:
    from transforms3d import euler as t3d
except ImportError:
    print("skipped: transforms3d is not installed; bash scripts/oracles.sh installs it in build/oracles")
    sys.exit(SKIP)

ORIENT = sys.argv[1]
TOL = 1e-12
rng = random.Random(24)
names = [f + a for f in "sr" for a in ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                                         "xyx", "xzx", "yxy", "yzy", "zxz", "zyz")]
assert len(names) == 24 and all(n in t3d._AXES2TUPLE for n in names)

for name in names:
    proper = name[1] == name[3]
    angles = []
    while len(angles) < 100:  # the middle angle away from its gimbal-lock values
        a = [rng.uniform(-math.pi, math.pi), rng.uniform(0.05, math.pi - 0.05) if proper
             else rng.uniform(-math.pi / 2 + 0.05, math.pi / 2 - 0.05), rng.uniform(-math.pi, math.pi)]
        angles.append(a)
    quats = orient(ORIENT, ["euler2quat", "--order", name, "--radians"], angles)
    mats = orient(ORIENT, ["euler2mat", "--order", name, "--radians"], angles)
    for a, q, m in zip(angles, quats, mats):
        check_rotation(f"euler2quat --order {name} {a}", q, list(t3d.euler2quat(*a, axes=name)), TOL)
        check(f"euler2mat --order {name} {a}", m, [float(v) for v in t3d.euler2mat(*a, axes=name).ravel()], TOL)
    back = orient(ORIENT, ["quat2euler", "--order", name, "--radians"], quats)
    # transforms3d negates the angles of an odd-parity sequence after solving, so for the
    # proper ones among them (xzx, yxy, zyz) its middle angle is in [-pi, 0] where orient's
    # is in [0, pi]: the other solution, (a + pi, -b, c + pi), compared as such.
    odd_proper = proper and t3d._AXES2TUPLE[name][1] == 1
    wrap = lambda v: math.remainder(v, 2 * math.pi)
    for q, e in zip(quats, back):
        want = list(t3d.quat2euler(q, axes=name))
        if odd_proper:
            want = [wrap(want[0] + math.pi), -want[1], wrap(want[2] + math.pi)]
        check(f"quat2euler --order {name} {q}", e, want, TOL)

done("transforms3d axes")
