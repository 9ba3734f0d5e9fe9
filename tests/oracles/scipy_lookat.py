"""lookat against scipy's Rotation.align_vectors([dir, up], [forward, up_axis],
weights=[inf, 1]) (the direction aligned exactly, up as near as it can be), for every
forward/up pair of signed axes, random directions and up vectors, at 1e-12; then the
defaults of the ROS and OpenGL frames, and directions parallel to up (both take the
shortest turn from forward to the direction).
    python scipy_lookat.py ORIENT"""
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from oracle import SKIP, check_rotation, done, orient

try:
    import numpy as np
    from scipy.spatial.transform import Rotation
except ImportError:
    print("skipped: scipy is not installed; bash scripts/oracles.sh installs it in build/oracles")
    sys.exit(SKIP)

ORIENT = sys.argv[1]
TOL = 1e-12
rng = random.Random(23)
AXES = {"+x": [1, 0, 0], "-x": [-1, 0, 0], "+y": [0, 1, 0], "-y": [0, -1, 0], "+z": [0, 0, 1], "-z": [0, 0, -1]}


def gauss3():
    return [rng.gauss(0, 1) for _ in range(3)]


def want(d, up, f, u):
    r, _ = Rotation.align_vectors([d, up], [f, u], weights=[np.inf, 1])
    x, y, z, w = r.as_quat()
    return [w, x, y, z]


rows = [gauss3() + gauss3() for _ in range(100)]
for fname, f in AXES.items():
    for uname, u in AXES.items():
        if sum(a * b for a, b in zip(f, u)) != 0:
            continue
        got = orient(ORIENT, ["lookat", "--forward-axis", fname, "--up-axis", uname], rows)
        for r, q in zip(rows, got):
            check_rotation(f"lookat --forward-axis {fname} --up-axis {uname} {r}", q, want(r[:3], r[3:], f, u), TOL)

# The frames' own axes: ROS's FLU looks along +x with +z up (quaternions x y z w), an
# asset of three.js or glTF (LUF) along +z with +y up, and the OpenGL camera (RUB, by name)
# along -z with +y up; UP defaults to the frame's up.
dirs = [gauss3() for _ in range(100)]
for args, f, u in ((["--preset", "ros"], [1, 0, 0], [0, 0, 1]), (["--preset", "three"], [0, 0, 1], [0, 1, 0]),
                   (["--preset", "opengl", "--frame", "RUB"], [0, 0, -1], [0, 1, 0])):
    got = orient(ORIENT, ["lookat", *args, "--to-scalar-first"], dirs)
    for d, q in zip(dirs, got):
        check_rotation(f"lookat {' '.join(args)} {d}", q, want(d, u, f, u), TOL)

# Parallel to up: the shortest turn from forward (+y) to the direction. scipy turns about
# the direction by the angle of up's part perpendicular to it, which is exactly zero only
# for these; for other parallel pairs it is rounding noise and scipy's turn is arbitrary
# (orient's shortest turn there is checked by its properties in tests/core).
parallel = [[0, 0, 2, 0, 0, 1], [0, 0, -3, 0, 0, 1], [2, 0, 0, -1, 0, 0], [0, -1, 0, 0, 5, 0]]
got = orient(ORIENT, ["lookat"], parallel)
for r, q in zip(parallel, got):
    check_rotation(f"lookat {r} (parallel)", q, want(r[:3], r[3:], [0, 1, 0], [0, 0, 1]), TOL)

done("scipy lookat")
