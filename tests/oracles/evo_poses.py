"""Poses (--pose) against evo, the trajectory tool, reading the files orient writes:
KITTI 3x4 [R|t] lines to TUM lines (mat2quat --pose --scalar-last, times pasted in front)
and back, each read by evo's own file_interface and compared with the poses written.
    python evo_poses.py ORIENT"""
import os
import random
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from oracle import SKIP, check, done, orient, quat_cases

try:
    import numpy as np
    from evo.tools import file_interface
except ImportError:
    print("skipped: evo is not installed; bash scripts/oracles.sh installs it in build/oracles")
    sys.exit(SKIP)

ORIENT = sys.argv[1]
TOL = 1e-12  # a matrix through a quaternion and back, in double precision
rng = random.Random(2026)
tmp = tempfile.mkdtemp()


def matrix(q):
    """The rotation matrix of unit quaternion w x y z (the lecture's formula)."""
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


poses = []
for q in quat_cases(rng):
    h = np.eye(4)
    h[:3, :3] = matrix(q)
    h[:3, 3] = [rng.uniform(-500, 500) for _ in range(3)]
    poses.append(h)
kitti_rows = [list(h[:3, :].ravel()) for h in poses]
kitti = os.path.join(tmp, "poses.kitti")
with open(kitti, "w") as f:
    f.writelines(" ".join(repr(float(v)) for v in r) + "\n" for r in kitti_rows)
theirs = file_interface.read_kitti_poses_file(kitti).poses_se3

# KITTI to TUM: orient's lines, times in front, read by evo as the same poses.
tum_rows = orient(ORIENT, ["mat2quat", "--pose", "--scalar-last"], kitti_rows)
tum = os.path.join(tmp, "poses.tum")
with open(tum, "w") as f:
    f.writelines(f"{0.1 * k!r} " + " ".join(repr(v) for v in r) + "\n" for k, r in enumerate(tum_rows))
read = file_interface.read_tum_trajectory_file(tum)
for k, (want, got) in enumerate(zip(theirs, read.poses_se3, strict=True)):
    check(f"KITTI line {k + 1} as TUM, rotation", list(got[:3, :3].ravel()), list(want[:3, :3].ravel()), TOL)
    check(f"KITTI line {k + 1} as TUM, translation", list(got[:3, 3]), list(want[:3, 3]), 0)

# And back: TUM to KITTI, read by evo.
back_rows = orient(ORIENT, ["quat2mat", "--pose", "--scalar-last"], tum_rows)
back = os.path.join(tmp, "back.kitti")
with open(back, "w") as f:
    f.writelines(" ".join(repr(v) for v in r) + "\n" for r in back_rows)
for k, (want, got) in enumerate(zip(theirs, file_interface.read_kitti_poses_file(back).poses_se3, strict=True)):
    check(f"TUM line {k + 1} as KITTI", list(got.ravel()), list(want.ravel()), TOL)

done("evo")
