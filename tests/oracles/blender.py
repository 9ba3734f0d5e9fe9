"""Blender's conventions (--preset blender) against Blender itself, run as the bpy module:
mathutils.Euler in its six orders (Blender's 'ZXY' is orient's zxy, listed x y z),
Quaternion (w x y z) and Matrix (row by row, column vectors), and the frame through
Blender's own glTF exporter and importer (--preset blender --to-preset gltf and back).
    python blender.py ORIENT"""
import json
import math
import os
import random
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from oracle import (SKIP, by_axis, check, check_angles, check_rotation, done, euler_cases,
                    near_gimbal_lock, orient, quat_cases)

try:
    import bpy  # noqa: F401 (mathutils is found only after bpy)
    import mathutils
except ImportError:
    print("skipped: bpy is not installed; bash scripts/oracles.sh installs it in build/oracles")
    sys.exit(SKIP)

ORIENT = sys.argv[1]
# mathutils computes in single precision: float32 rounds at 6e-8 relative, and the sines,
# cosines and products before a result add a few roundings more.
TOL = 2e-6
rng = random.Random(2026)

for order in ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]:
    seq = order.lower()  # Blender's orders are extrinsic sequences
    args = ["--preset", "blender", "--radians"] + ([] if seq == "xyz" else ["--order", seq])
    in_order = euler_cases(rng)
    cases = [by_axis(seq, a) for a in in_order]

    quats = orient(ORIENT, ["euler2quat", *args], cases)
    mats = orient(ORIENT, ["euler2mat", *args], cases)
    for e, q, m in zip(cases, quats, mats):
        b = mathutils.Euler(e, order)
        check_rotation(f"euler2quat {order} {e}", q, list(b.to_quaternion()), TOL)
        bm = b.to_matrix()
        check(f"euler2mat {order} {e}", m, [bm[r][c] for r in range(3) for c in range(3)], TOL)

    # The other way: orient's angles, turned back by Blender, are the same rotation. Of the
    # two triples of a rotation, Blender's to_euler picks the one of smaller magnitudes and
    # orient the one whose middle angle is within 90 degrees: where Blender's is that one
    # too, away from gimbal lock, the angles are the same.
    quats = quat_cases(rng) + [list(mathutils.Euler(e, order).to_quaternion()) for e in cases[-10:]]
    angles = orient(ORIENT, ["quat2euler", *args], quats)
    for q, e in zip(quats, angles):
        check_rotation(f"quat2euler {order} {q}", list(mathutils.Euler(e, order).to_quaternion()), q, TOL)
        theirs = list(mathutils.Quaternion(q).to_euler(order))
        middle = theirs["xyz".index(seq[1])]
        if abs(middle) < math.pi / 2 and not near_gimbal_lock(seq, [theirs["xyz".index(a)] for a in seq]):
            # float32 rounding, amplified up to 1e3 times within 1e-3 rad of gimbal lock
            check_angles(f"quat2euler {order} {q} angles", e, theirs, 1e-4)

    rows = [[v for r in mathutils.Quaternion(q).to_matrix() for v in r] for q in quats]
    for q, got in zip(quats, orient(ORIENT, ["mat2quat", *args], rows)):
        check_rotation(f"mat2quat {order} {q}", got, q, TOL)

# The frame: Blender's glTF exporter turns Blender's Z-up axes into glTF's Y-up ones; orient
# does so with --preset blender --to-preset gltf. And the importer turns them back.
bpy.ops.wm.read_factory_settings(use_empty=True)
cases = euler_cases(rng)
for i, e in enumerate(cases):
    ob = bpy.data.objects.new(f"n{i}", None)
    bpy.context.scene.collection.objects.link(ob)
    ob.rotation_mode = "XYZ"
    ob.rotation_euler = e
path = os.path.join(tempfile.mkdtemp(), "frames.gltf")
bpy.ops.export_scene.gltf(filepath=path, export_format="GLTF_SEPARATE")
nodes = {n["name"]: n.get("rotation", [0, 0, 0, 1]) for n in json.load(open(path))["nodes"]}
exported = [nodes[f"n{i}"] for i in range(len(cases))]
got = orient(ORIENT, ["convert", "--from", "euler", "--to", "quat", "--preset", "blender",
                      "--to-preset", "gltf", "--radians"], cases)
for e, g, want in zip(cases, got, exported):
    check_rotation(f"blender {e} to gltf", g, want, TOL)

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
imported = []
for i in range(len(cases)):
    ob = bpy.data.objects[f"n{i}"]
    imported.append(list(ob.rotation_quaternion) if ob.rotation_mode == "QUATERNION"
                    else list(ob.rotation_euler.to_quaternion()))
got = orient(ORIENT, ["convert", "--from", "quat", "--to", "quat", "--preset", "gltf",
                      "--to-preset", "blender"], exported)
for x, g, want in zip(exported, got, imported):
    check_rotation(f"gltf {x} to blender", g, want, TOL)

# --continuous against Blender's Quaternion.to_euler(order, compatible): long random walks
# from near the identity (where both start on the same branch), and walks through gimbal
# lock, whose middle angle passes 90 degrees between two samples.
for order in ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]:
    seq = order.lower()
    args = ["--preset", "blender", "--radians", "--continuous"] + ([] if seq == "xyz" else ["--order", seq])
    walks = []
    q = mathutils.Quaternion((1, 0, 0, 0))
    walk = []
    for _ in range(2000):
        step = mathutils.Quaternion((1, rng.gauss(0, 0.08), rng.gauss(0, 0.08), rng.gauss(0, 0.08))).normalized()
        q = q @ step
        walk.append(list(q))
    walks.append(walk)
    through = []
    for k in range(300):  # the middle angle from 60 to about 118 degrees, the others turning
        angles_in_order = [0.02 * k - 1, math.radians(60) + 0.0033 * k, 1.5 - 0.015 * k]
        through.append(list(mathutils.Euler(by_axis(seq, angles_in_order), order).to_quaternion()))
    walks.append(through)
    for w, walk in enumerate(walks):
        got = orient(ORIENT, ["quat2euler", *args], walk)
        previous = None
        for k, (q, e) in enumerate(zip(walk, got)):
            quat = mathutils.Quaternion(q)
            theirs = quat.to_euler(order) if previous is None else quat.to_euler(order, previous)
            previous = theirs
            # float32 angles that may have wandered several turns: 1e-6 relative, and near
            # gimbal lock amplified by up to 1 / cos(middle)
            check(f"--continuous {order} walk {w} record {k + 1}", e, list(theirs), 2e-4)

done("blender")
