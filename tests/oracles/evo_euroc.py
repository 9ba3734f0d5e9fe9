"""EuRoC files through orient and back into evo: a ground-truth file as EuRoC writes it
(#timestamp [ns] header, a comment line; nanosecond stamps) resampled by interp --pose and
its angular velocity by delta, each output read by evo's own
file_interface.read_euroc_csv_trajectory, which skips the # header line and reads every
other line as numbers. The poses evo reads at the keyframes' stamps are the input's; the
stamps are the input's digit for digit; the angular velocity is that of the stamps in ns.
    python evo_euroc.py ORIENT"""
import math
import os
import random
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from oracle import SKIP, check, done, quat_cases

try:
    import numpy as np
    from evo.core import lie_algebra as lie
    from evo.tools import file_interface
except ImportError:
    print("skipped: evo is not installed; bash scripts/oracles.sh installs it in build/oracles")
    sys.exit(SKIP)

ORIENT = sys.argv[1]
rng = random.Random(37)
tmp = tempfile.mkdtemp()
t0 = 1403636579758555392
step = 5_000_000  # 200 Hz, EuRoC's ground-truth rate
header = "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], q_RS_z []\n"
quats = quat_cases(rng, 40)
rows = []
for k, q in enumerate(quats):
    if k and sum(a * b for a, b in zip(q, quats[k - 1])) < 0:
        q = [-c for c in q]  # (the shorter arc, as a recorded trajectory is)
    rows.append([t0 + k * step] + [rng.uniform(-5, 5) for _ in range(3)] + list(q))
source = os.path.join(tmp, "data.csv")
with open(source, "w") as f:
    f.write(header + "".join(f"{r[0]}," + ",".join(repr(float(v)) for v in r[1:]) + "\n" for r in rows))
theirs = file_interface.read_euroc_csv_trajectory(source)


def run(args, path):
    with open(path) as f:
        p = subprocess.run([ORIENT, *args], stdin=f, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"orient {' '.join(args)} exited {p.returncode}: {p.stderr}")
    out = os.path.join(tmp, "out.csv")
    with open(out, "w") as f:
        f.write(p.stdout)
    return out, p.stdout


# interp at 400 Hz: the keyframes and the midpoints between them, the header a comment.
out, text = run(["interp", "--pose", "--fps", "400"], source)
check("the header is a # comment line", [1.0 if text.startswith("#timestamp") else 0.0], [1.0], 0)
mine = file_interface.read_euroc_csv_trajectory(out)
check("samples", [len(mine.timestamps)], [2 * len(rows) - 1], 0)
stamps = [line.split(",")[0] for line in text.splitlines()[1:]]
for k, r in enumerate(rows):
    check(f"keyframe {k} stamp, exact", [float(int(stamps[2 * k]) - r[0])], [0.0], 0)
    got, want = mine.poses_se3[2 * k], theirs.poses_se3[k]
    check(f"keyframe {k} rotation", list(got[:3, :3].ravel()), list(want[:3, :3].ravel()), 1e-14)
    check(f"keyframe {k} position", list(got[:3, 3]), list(want[:3, 3]), 1e-12)

# delta's angular velocity over the ns stamps: the rotation vector of each step per second.
out, text = run(["delta", "--to", "angular-velocity", "--radians"], source)
lines = text.splitlines()
check("delta's header is a # comment with the unit", [1.0 if lines[0].startswith("#timestamp,wx [rad/s],wy [rad/s],wz [rad/s]") else 0.0], [1.0], 0)
for k in range(1, len(rows)):
    a, b = theirs.poses_se3[k - 1][:3, :3], theirs.poses_se3[k][:3, :3]
    want = lie.so3_log(a.T @ b) / (step * 1e-9)  # evo's own log map: the step's rotation vector
    if abs(np.linalg.norm(want) * step * 1e-9 - math.pi) < 1e-9:
        continue  # a half turn: its axis's sign is either
    got = [float(v) for v in lines[k].split(",")[1:4]]
    check(f"step {k} angular velocity (rad/s)", got, list(want), 1e-6 * max(1.0, float(np.linalg.norm(want))))
done("evo_euroc")
