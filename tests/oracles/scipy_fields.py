"""Trajectory files as ROS, TUM-style CSV exports, EuRoC and nested JSON write them, read
with no --columns: the position and the quaternion found by their names (never a mix of
the two), the other fields copied byte for byte; the angles against scipy's as_euler,
and the header cases of interp and quat2euler.
    python scipy_fields.py ORIENT"""
import json
import math
import os
import random
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from oracle import SKIP, check, check_angles, done

try:
    from scipy.spatial.transform import Rotation, Slerp
except ImportError:
    print("skipped: scipy is not installed; bash scripts/oracles.sh installs it in build/oracles")
    sys.exit(SKIP)

ORIENT = sys.argv[1]
TOL = 1e-12
rng = random.Random(20)
N = 200


def run(args, text):
    p = subprocess.run([ORIENT, *args], input=text, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"orient {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p.stdout


def random_rows():
    rows = []
    for k in range(N):
        q = Rotation.random(random_state=rng.randrange(1 << 30)).as_quat()  # x y z w
        t = [rng.uniform(-10, 10) for _ in range(3)]
        rows.append((1403636579758555392 + 5000000 * k, t, list(q)))
    return rows


def fmt(v):
    return repr(float(v))


rows = random_rows()


def want_angles(q):  # radians, as check_angles compares them
    return list(Rotation.from_quat(q).as_euler("xyz"))


def rad(values):
    return [math.radians(float(v)) for v in values]


def csv_check(name, header, line_of, pick):
    """A CSV file: each row's pass-through fields as written, its position as written,
    its angles as scipy's."""
    text = header + "\n" + "".join(line_of(s, t, q) + "\n" for s, t, q in rows)
    out = run(["quat2euler", "--pose"], text).splitlines()
    head = out[0].split(",")
    for (s, t, q), line in zip(rows, out[1:], strict=True):
        fields = line.split(",")
        position, angles, rest = pick(head, fields)
        check(f"{name} position", [float(v) for v in position], t, 0)
        check_angles(f"{name} angles {q}", rad(angles), want_angles(q), TOL)
        if rest is not None:
            check(f"{name} stamp", [float(rest)], [float(s)], 0)
    return head


# TUM-style: t,x,y,z,qx,qy,qz,qw (position then quaternion, scalar last by name).
head = csv_check("tum", "t,x,y,z,qx,qy,qz,qw",
                 lambda s, t, q: ",".join([str(s)] + [fmt(v) for v in t] + [fmt(v) for v in q]),
                 lambda h, f: (f[1:4], f[4:7], f[0]))
assert head == ["t", "x", "y", "z", "alpha", "beta", "gamma"], head

# ROS (rostopic echo -p of a PoseStamped).
ros = ("%time,field.header.seq,field.header.stamp,field.header.frame_id,field.pose.position.x,"
       "field.pose.position.y,field.pose.position.z,field.pose.orientation.x,field.pose.orientation.y,"
       "field.pose.orientation.z,field.pose.orientation.w")
head = csv_check("ros", ros,
                 lambda s, t, q: ",".join([str(s), "7", str(s), "map"] + [fmt(v) for v in t] + [fmt(v) for v in q]),
                 lambda h, f: (f[4:7], f[7:10], f[0]))
assert head[4:] == ["field.pose.position.x", "field.pose.position.y", "field.pose.position.z",
                    "field.pose.orientation.alpha", "field.pose.orientation.beta",
                    "field.pose.orientation.gamma"], head

# EuRoC ground truth: the header a comment, units in brackets, scalar first, velocities after.
euroc = ("#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z [],"
         "v_RS_R_x [m s^-1],v_RS_R_y [m s^-1],v_RS_R_z [m s^-1]")
head = csv_check("euroc", euroc,
                 lambda s, t, q: ",".join([str(s)] + [fmt(v) for v in t] + [fmt(q[3]), fmt(q[0]), fmt(q[1]), fmt(q[2])] +
                                          ["-0.027876", "0.033207", "0.800006"]),
                 lambda h, f: (f[1:4], f[4:7], f[0]))
assert head[4:7] == ["q_RS_alpha []", "q_RS_beta []", "q_RS_gamma []"] and head[7] == "v_RS_R_x [m s^-1]", head

# Nested JSON: {"stamp": ..., "pose": {"position": {...}, "orientation": {...}}}, written back in place.
text = "".join(json.dumps({"stamp": s, "pose": {"position": dict(zip("xyz", t)),
                                                 "orientation": dict(zip("xyzw", q))}}) + "\n" for s, t, q in rows)
for (s, t, q), line in zip(rows, run(["quat2euler", "--pose"], text).splitlines(), strict=True):
    r = json.loads(line)
    check("json stamp", [r["stamp"]], [s], 0)
    check("json position", [r["pose"]["position"][a] for a in "xyz"], t, 0)
    check_angles(f"json angles {q}", rad(r["pose"]["orientation"][a] for a in ("alpha", "beta", "gamma")),
                 want_angles(q), TOL)

# quat2euler on t,x,y,z,qx,qy,qz,qw without --pose: the position passes through.
out = run(["quat2euler"], "t,x,y,z,qx,qy,qz,qw\n" + "".join(
    ",".join([str(s)] + [fmt(v) for v in t] + [fmt(v) for v in q]) + "\n" for s, t, q in rows)).splitlines()
for (s, t, q), line in zip(rows, out[1:], strict=True):
    f = line.split(",")
    check("tum pass-through", [float(v) for v in f[1:4]], t, 0)
    check_angles("tum rotation alone", rad(f[4:7]), want_angles(q), TOL)

# interp under a header as euler2quat reads it: Blender's frame,rot_x,rot_y,rot_z.
keys = [[rng.uniform(-170, 170), rng.uniform(-80, 80), rng.uniform(-170, 170)] for _ in range(5)]
text = "frame,rot_x,rot_y,rot_z\n" + "".join(f"{2 * k + 1},{a},{b},{c}\n" for k, (a, b, c) in enumerate(keys))
out = run(["interp", "--from", "euler", "--to", "quat", "--preset", "blender", "--time-column", "frame",
           "--to-scalar-first", "--at", "2,4.5,8"], text).splitlines()
rots = Rotation.from_euler("xyz", keys, degrees=True)  # Blender XYZ Euler: extrinsic xyz
slerp = Slerp([1, 3, 5, 7, 9], rots)
for line, t in zip(out[1:], [2, 4.5, 8], strict=True):
    f = [float(v) for v in line.split(",")]
    x, y, z, w = slerp([t]).as_quat()[0]
    got = f[1:5]
    if sum(a * b for a, b in zip(got, [w, x, y, z])) < 0:
        got = [-v for v in got]
    check(f"interp blender at {t}", [f[0]] + got, [t, w, x, y, z], TOL)

done("scipy_fields")
