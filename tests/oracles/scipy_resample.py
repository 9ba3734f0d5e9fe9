"""A 100,000-row EuRoC-style trajectory (nanosecond stamps, 200 Hz with jitter, a random
walk of rotations) resampled at 100 Hz: every written time an integer on the exact grid
t0 + k 10^7 ns, and every rotation scipy's Slerp at the same time relative to t0.
    python scipy_resample.py ORIENT"""
import os
import random
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from oracle import SKIP, check, done

try:
    import numpy as np
    from scipy.spatial.transform import Rotation, Slerp
except ImportError:
    print("skipped: scipy is not installed; bash scripts/oracles.sh installs it in build/oracles")
    sys.exit(SKIP)

ORIENT = sys.argv[1]
rng = random.Random(11)
N = 100000
t0 = 1403636579758555392
stamps = [t0]
for _ in range(N - 1):
    stamps.append(stamps[-1] + 5000000 + rng.randrange(-200000, 200000))
steps = Rotation.from_rotvec(np.array([[rng.gauss(0, 0.02) for _ in range(3)] for _ in range(N - 1)]))
quats = [Rotation.identity()]
for s in steps:
    quats.append(quats[-1] * s)
q = Rotation.concatenate(quats)
wxyz = np.roll(q.as_quat(), 1, axis=1)
lines = ["#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z []"]
lines += [f"{s},0,0,0," + ",".join(repr(float(v)) for v in row) for s, row in zip(stamps, wxyz)]
p = subprocess.run([ORIENT, "interp", "--time-unit", "ns", "--fps", "100", "--scalar-last"], input="\n".join(lines) + "\n",
                   capture_output=True, text=True)
if p.returncode != 0:
    sys.exit(f"orient interp exited {p.returncode}: {p.stderr}")
out = p.stdout.splitlines()
header, rows = out[0], out[1:]
check("header, a # comment as EuRoC writes it", [float(header.startswith("#timestamp [ns],"))], [1.0], 0)
expected_count = (stamps[-1] - t0) // 10000000 + 1
check("sample count", [len(rows)], [expected_count], 0)
times = [int(r.split(",", 1)[0]) for r in rows]
bad = sum(1 for k, t in enumerate(times) if t != t0 + k * 10000000)
check("times on the exact grid, as integers", [bad], [0], 0)
relative = np.array([(t - t0) / 1e9 for t in times])
slerp = Slerp(np.array([(s - t0) / 1e9 for s in stamps]), q)
want = slerp(relative).as_quat()
got = np.array([[float(v) for v in r.split(",")[1:5]] for r in rows])  # x y z w (no pass-through in samples)
signs = np.sign(np.sum(want * got, axis=1))[:, None]
err = np.max(np.abs(got - signs * want))
check("slerp against scipy's (max over all samples)", [err], [0.0], 1e-12)
done("scipy_resample")
