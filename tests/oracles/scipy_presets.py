"""SciPy's conventions (--preset scipy) against scipy.spatial.transform.Rotation itself, in
all 24 sequences: scipy's sequence letters mean what orient's mean (lower case extrinsic,
upper case intrinsic), as_quat is x y z w, as_matrix row by row for column vectors;
and --pose against RigidTransform (KITTI 3x4 to TUM lines and back).
    python scipy_presets.py ORIENT"""
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from oracle import (SKIP, check, check_angles, check_rotation, done, euler_cases, orient,
                    quat_cases)

try:
    from scipy.spatial.transform import Rotation
except ImportError:
    print("skipped: scipy is not installed; bash scripts/oracles.sh installs it in build/oracles")
    sys.exit(SKIP)

ORIENT = sys.argv[1]
TOL = 1e-12  # two computations in double precision, a few roundings each
rng = random.Random(2026)
SEQUENCES = [a + b + c for a in "xyz" for b in "xyz" for c in "xyz" if a != b and b != c]

for seq in SEQUENCES + [s.upper() for s in SEQUENCES]:
    args = ["--preset", "scipy", "--order", seq, "--radians"]
    proper = seq[0] == seq[2]
    cases = euler_cases(rng)
    if proper:  # the middle angle of a proper sequence runs over [0, pi]
        cases = [[a, b + 1.5707963267948966, c] for a, b, c in cases]
    quats = orient(ORIENT, ["euler2quat", *args], cases)
    mats = orient(ORIENT, ["euler2mat", *args], cases)
    for e, q, m in zip(cases, quats, mats):
        r = Rotation.from_euler(seq, e)
        check_rotation(f"euler2quat {seq} {e}", q, list(r.as_quat()), TOL)
        check(f"euler2mat {seq} {e}", m, list(r.as_matrix().ravel()), TOL)

    # The other way; scipy's as_euler keeps the middle angle in the range orient does, so
    # away from gimbal lock the angles are the same.
    quats = [[x, y, z, w] for w, x, y, z in quat_cases(rng)]
    angles = orient(ORIENT, ["quat2euler", *args], quats)
    from_mats = orient(ORIENT, ["mat2quat", *args], [list(Rotation.from_quat(q).as_matrix().ravel()) for q in quats])
    for q, e, m in zip(quats, angles, from_mats):
        check_rotation(f"quat2euler {seq} {q}", list(Rotation.from_euler(seq, e).as_quat()), q, TOL)
        theirs = Rotation.from_quat(q).as_euler(seq)
        singular = [0.0, 3.141592653589793] if proper else [1.5707963267948966, -1.5707963267948966]
        if min(abs(theirs[1] - s) for s in singular) > 1e-3:
            check_angles(f"quat2euler {seq} {q} angles", e, list(theirs), 1e-12)
        check_rotation(f"mat2quat {seq} {q}", m, q, TOL)

# Poses: orient's TUM lines from KITTI's 3x4 [R|t] (mat2quat --pose --scalar-last) are
# the poses scipy's RigidTransform reads from the same 4x4 matrices.
try:
    from scipy.spatial.transform import RigidTransform
except ImportError:  # scipy before 1.16
    RigidTransform = None
if RigidTransform is not None:
    import numpy as np
    quats = [[x, y, z, w] for w, x, y, z in quat_cases(rng)]
    poses = []
    for q in quats:
        h = np.eye(4)
        h[:3, :3] = Rotation.from_quat(q).as_matrix()
        h[:3, 3] = [rng.uniform(-100, 100) for _ in range(3)]
        poses.append(h)
    tum = orient(ORIENT, ["mat2quat", "--pose", "--scalar-last"], [list(h[:3, :].ravel()) for h in poses])
    for h, row in zip(poses, tum):
        rt = RigidTransform.from_matrix(h)
        check(f"mat2quat --pose {h.tolist()} translation", row[:3], list(rt.translation), 0)
        check_rotation(f"mat2quat --pose {h.tolist()} rotation", row[3:], list(rt.rotation.as_quat()), TOL)
    back = orient(ORIENT, ["quat2mat", "--pose", "--scalar-last", "--4x4"], tum)
    for row, m in zip(tum, back):
        want = RigidTransform.from_components(row[:3], Rotation.from_quat(row[3:])).as_matrix()
        check(f"quat2mat --pose {row}", m, list(want.ravel()), TOL)

done("scipy")
