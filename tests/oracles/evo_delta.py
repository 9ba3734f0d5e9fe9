"""delta --pose against evo: a TUM trajectory read by evo's file_interface, its relative
poses T_i^-1 T_i+1 by evo's lie_algebra.relative_se3 (what its relative pose error
compares), and orient's delta --pose of the same file, the TUM timestamps passed through.
    python evo_delta.py ORIENT"""
import os
import random
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from oracle import SKIP, check, done, quat_cases

try:
    import numpy as np
    from evo.core import lie_algebra
    from evo.tools import file_interface
except ImportError:
    print("skipped: evo is not installed; bash scripts/oracles.sh installs it in build/oracles")
    sys.exit(SKIP)

ORIENT = sys.argv[1]
rng = random.Random(5)
tmp = tempfile.mkdtemp()
lines = []
for k, (w, x, y, z) in enumerate(quat_cases(rng)):
    t = [rng.uniform(-50, 50) for _ in range(3)]
    lines.append(f"{1700000000 + 0.05 * k:.9f} " + " ".join(repr(v) for v in [*t, x, y, z, w]))
tum = os.path.join(tmp, "trajectory.tum")
with open(tum, "w") as f:
    f.write("# timestamp tx ty tz qx qy qz qw\n" + "\n".join(lines) + "\n")
poses = file_interface.read_tum_trajectory_file(tum).poses_se3
p = subprocess.run([ORIENT, "delta", "--pose", "--scalar-last", "--to", "mat", "--columns", "2-8", "--input", tum],
                   capture_output=True, text=True)
if p.returncode != 0:
    sys.exit(f"orient delta exited {p.returncode}: {p.stderr}")
out = p.stdout.splitlines()
for i in range(len(poses) - 1):
    want = lie_algebra.relative_se3(poses[i], poses[i + 1])
    fields = out[i].split(" ")
    check(f"step {i} timestamp", [float(fields[0] == lines[i + 1].split(" ")[0])], [1.0], 0)
    got = np.array([float(v) for v in fields[1:]]).reshape(3, 4)
    check(f"step {i} rotation", list(got[:, :3].ravel()), list(want[:3, :3].ravel()), 1e-12)
    check(f"step {i} translation", list(got[:, 3]), list(want[:3, 3]), 1e-10)

done("evo_delta")
