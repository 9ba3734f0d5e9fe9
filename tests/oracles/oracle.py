"""What the Python oracle tests share: running orient on CSV rows, the cases every preset
is tested on, and comparisons that report what differed. Each test exits 0 when every
comparison holds, 1 otherwise (printing each failure), 77 (CTest's skip) when its tool
is missing."""
import math
import random
import subprocess
import sys

SKIP = 77
failures = 0
checks = 0


def orient(binary, args, rows):
    """orient ARGS with rows as headerless CSV on standard input; the output rows."""
    text = "".join(",".join(repr(float(v)) for v in r) + "\n" for r in rows)
    p = subprocess.run([binary, *args, "--format", "csv"], input=text,
                       capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"orient {' '.join(args)} exited {p.returncode}: {p.stderr}")
    out = [[float(x) for x in line.split(",")] for line in p.stdout.splitlines()]
    if len(out) != len(rows):
        sys.exit(f"orient {' '.join(args)}: {len(out)} rows for {len(rows)}")
    return out


def check(what, got, want, tol):
    """Every value of got within tol of want."""
    global failures, checks
    checks += 1
    err = max(abs(g - w) for g, w in zip(got, want, strict=True))
    if not err <= tol:
        failures += 1
        if failures <= 20:
            print(f"FAIL {what}: got {got}, want {want} (max difference {err:.3g} > {tol})")


def check_rotation(what, got, want, tol):
    """Quaternions got and want the same rotation: equal or opposite."""
    if sum(g * w for g, w in zip(got, want)) < 0:
        got = [-g for g in got]
    check(what, got, want, tol)


def euler_cases(rng, n=200):
    """Angle triples in sequence order (radians): n random ones, then the gimbal-lock
    cases (middle angle +-90 degrees) and half turns."""
    h, p = math.pi / 2, math.pi
    cases = [[rng.uniform(-p, p), rng.uniform(-h, h), rng.uniform(-p, p)] for _ in range(n)]
    cases += [[0.3, h, 0.2], [0.3, -h, -0.7], [0, h, 0], [1.1, -h, 0],
              [p, 0, 0], [0, p, 0], [0, 0, p], [p, 0, p], [h, p, -h], [-p, h, p]]
    return cases


def quat_cases(rng, n=200):
    """Unit quaternions (w x y z): n random ones, then half turns (w = 0) about random
    and principal axes, and the identity."""
    def unit(v):
        s = math.sqrt(sum(c * c for c in v))
        return [c / s for c in v]
    cases = [unit([rng.gauss(0, 1) for _ in range(4)]) for _ in range(n)]
    cases += [unit([0] + [rng.gauss(0, 1) for _ in range(3)]) for _ in range(10)]
    cases += [[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [1, 0, 0, 0]]
    return cases


def check_angles(what, got, want, tol):
    """Angles equal up to whole turns."""
    check(what, [angle_difference(g, w) for g, w in zip(got, want, strict=True)], [0.0] * len(got), tol)


def done(name):
    if failures:
        print(f"{name}: {failures} of {checks} comparisons failed")
        sys.exit(1)
    print(f"{name}: all {checks} comparisons hold")
    sys.exit(0)


def by_axis(seq, angles):
    """Angles in sequence order (angles[k] about seq[k]) listed x y z instead."""
    out = [0.0, 0.0, 0.0]
    for k, axis in enumerate(seq.lower()):
        out["xyz".index(axis)] = angles[k]
    return out


def near_gimbal_lock(seq, angles_in_order):
    """The middle angle of a Tait-Bryan sequence within 1e-3 rad of +-90 degrees (where rounding in the quaternion moves the first and third angles by up to 1e-16 / 1e-3; closer, only the rotation is compared)."""
    return abs(abs(angles_in_order[1]) - math.pi / 2) < 1e-3


def angle_difference(a, b):
    """a - b wrapped into (-pi, pi]: angles a full turn apart are the same."""
    return math.remainder(a - b, 2 * math.pi)
