"""mrp against scipy: as_mrp of random rotations (quat2mrp, euler2mrp) and from_mrp of
random parameters, |p| up to 3 so that shadows are read (mrp2quat, mrp2mat), at 1e-12.
    python scipy_mrp.py ORIENT"""
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from oracle import SKIP, check, check_rotation, done, orient, quat_cases

try:
    from scipy.spatial.transform import Rotation
except ImportError:
    print("skipped: scipy is not installed; bash scripts/oracles.sh installs it in build/oracles")
    sys.exit(SKIP)

ORIENT = sys.argv[1]
TOL = 1e-12
rng = random.Random(3)

quats = [q for q in quat_cases(rng, 300) if abs(q[0]) > 1e-9]  # (a half turn: either of two)
got = orient(ORIENT, ["quat2mrp"], quats)
for q, p in zip(quats, got):
    want = Rotation.from_quat([q[1], q[2], q[3], q[0]]).as_mrp()
    check(f"quat2mrp {q}", p, list(want), TOL)
    check(f"|p| <= 1 for {q}", [min(1.0, math.sqrt(sum(v * v for v in p)))], [math.sqrt(sum(v * v for v in p))], 0)

angles = [[rng.uniform(-180, 180), rng.uniform(-90, 90), rng.uniform(-180, 180)] for _ in range(200)]
got = orient(ORIENT, ["euler2mrp"], angles)
for a, p in zip(angles, got):
    check(f"euler2mrp {a}", p, list(Rotation.from_euler("xyz", a, degrees=True).as_mrp()), TOL)

params = []
for _ in range(300):
    d = [rng.gauss(0, 1) for _ in range(3)]
    n = math.sqrt(sum(v * v for v in d))
    params.append([v / n * rng.uniform(0, 3) for v in d])
quats = orient(ORIENT, ["mrp2quat"], params)
mats = orient(ORIENT, ["mrp2mat"], params)
for p, q, m in zip(params, quats, mats):
    r = Rotation.from_mrp(p)
    x, y, z, w = r.as_quat()
    check_rotation(f"mrp2quat {p}", q, [w, x, y, z], TOL)
    check(f"mrp2mat {p}", m, [float(v) for v in r.as_matrix().ravel()], TOL)

done("scipy mrp")
