"""swing-twist against Blender's mathutils Quaternion.to_swing_twist(axis), run as the bpy
module: the swing quaternion (w x y z) and the twist angle about X, Y and Z, for random
rotations and half turns (where the swing is a half turn, both take the twist 0).
    python blender_swing_twist.py ORIENT"""
import math
import os
import random
import struct
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from oracle import SKIP, check, check_angles, done, orient, quat_cases

try:
    import bpy  # noqa: F401 (mathutils is found only after bpy)
    import mathutils
except ImportError:
    print("skipped: bpy is not installed; bash scripts/oracles.sh installs it in build/oracles")
    sys.exit(SKIP)

ORIENT = sys.argv[1]
# mathutils computes in single precision (6e-8 relative a rounding, a few of them); orient
# is given the float32 values Blender holds, so only Blender's arithmetic differs.
TOL = 2e-6
rng = random.Random(2027)


def f32(v):
    return struct.unpack("f", struct.pack("f", v))[0]


cases = [[f32(v) for v in q] for q in quat_cases(rng, 400)]
for letter, k in (("X", 1), ("Y", 2), ("Z", 3)):
    swings = orient(ORIENT, ["swing-twist", "--axis", letter.lower(), "--headerless-output"], cases)
    angles = orient(ORIENT, ["swing-twist", "--axis", letter.lower(), "--to-twist-angle", "--radians"], cases)
    for q, st, a in zip(cases, swings, angles):
        swing, twist = mathutils.Quaternion(q).to_swing_twist(letter)
        t = math.hypot(q[0], q[k])  # the cosine of half the swing's angle
        if 0 < t < 1e-2:
            continue  # near a half-turn swing the twist is ill-conditioned in float32
        check(f"swing of {q} about {letter}", st[:4], list(swing), TOL)
        check_angles(f"twist angle of {q} about {letter}", a, [twist], TOL)
        # and orient's twist quaternion is the turn by that angle about the axis
        want = [math.cos(twist / 2), 0.0, 0.0, 0.0]
        want[k] = math.sin(twist / 2)
        if abs(abs(twist) - math.pi) > 1e-6:
            check(f"twist of {q} about {letter}", st[4:], want, TOL)

done("blender swing-twist")
