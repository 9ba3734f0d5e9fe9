"""delta against scipy: the relative rotation r[i].inv() * r[i+1] (local) and
r[i+1] * r[i].inv() (--global), its magnitude (--to angle), and the angular velocity
as_rotvec() / dt (--to angular-velocity, --radians), for a random walk and a sequence
of independent random rotations; the times nanosecond stamps.
    python scipy_delta.py ORIENT"""
import math
import os
import random
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from oracle import SKIP, check, check_rotation, done

try:
    from scipy.spatial.transform import Rotation
except ImportError:
    print("skipped: scipy is not installed; bash scripts/oracles.sh installs it in build/oracles")
    sys.exit(SKIP)

ORIENT = sys.argv[1]
TOL = 1e-12
rng = random.Random(7)


def run(args, text):
    p = subprocess.run([ORIENT, *args], input=text, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"orient {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return [[float(v) for v in line.split(",")] for line in p.stdout.splitlines()[1:]]


for walk in (True, False):
    n = 300
    if walk:  # small steps: the velocities of a moving body
        quats = [Rotation.identity()]
        for _ in range(n - 1):
            step = Rotation.from_rotvec([rng.gauss(0, 0.05) for _ in range(3)])
            quats.append(quats[-1] * step)
    else:
        quats = [Rotation.random(random_state=rng.randrange(1 << 30)) for _ in range(n)]
    stamps = [1403636579758555392 + k * 5000000 + rng.randrange(1000) for k in range(n)]
    rows = "".join(",".join(repr(float(v)) for v in q.as_quat()) + "\n" for q in quats)
    timed = "t,x,y,z,w\n" + "".join(f"{s},{line}\n" for s, line in zip(stamps, rows.splitlines()))
    plain = "x,y,z,w\n" + rows
    local = run(["delta", "--scalar-last"], plain)
    glob = run(["delta", "--scalar-last", "--global"], plain)
    angles = run(["delta", "--scalar-last", "--to", "angle"], plain)
    velocity = run(["delta", "--scalar-last", "--to", "angular-velocity", "--time-unit", "ns", "--radians"], timed)
    velocity_global = run(["delta", "--scalar-last", "--to", "angular-velocity", "--time-unit", "ns", "--radians",
                           "--global"], timed)
    written = subprocess.run([ORIENT, "delta", "--scalar-last", "--to", "angular-velocity"], input=timed,
                             capture_output=True, text=True).stdout.splitlines()[1:]
    for i in range(n - 1):
        a, b = quats[i], quats[i + 1]
        rel, rel_g = a.inv() * b, b * a.inv()
        check_rotation(f"local step {i}", local[i], list(rel.as_quat()), TOL)
        check_rotation(f"global step {i}", glob[i], list(rel_g.as_quat()), TOL)
        check(f"angle {i}", [angles[i][0]], [math.degrees(rel.magnitude())], 1e-10)
        dt = (stamps[i + 1] - stamps[i]) / 1e9
        check(f"velocity {i} time, digit for digit", [float(written[i].split(",")[0] == str(stamps[i + 1]))], [1.0], 0)
        check(f"velocity {i}", velocity[i][1:], list(rel.as_rotvec() / dt), 1e-9)
        check(f"global velocity {i}", velocity_global[i][1:], list(rel_g.as_rotvec() / dt), 1e-9)

done("scipy_delta")
