#!/usr/bin/env python3
"""Bad input that used to get through the CLI, tried over more than the one example:
other sequences, formats, magnitudes and spellings.

Usage: python3 tests/cli/test_bad_input_cli.py path/to/rotkit

Standard library only. Expected values are computed here, independently of rotkit: residues of
degrees modulo 360 with math.fmod (exact), rotations from the closed forms of
docs/CONVENTIONS.md §1–§5, and norms exactly with fractions. Prints every failed check and exits
non-zero if there was any.
"""

import json
import math
from fractions import Fraction

from closed_forms import Rx, Ry, Rz, euler_matrix, flat, matmul, max_diff

from harness import check, finish, no_constant, run


def ok_json(*args):
    rc, out, err = run(*args)
    if not check(rc == 0, f"{args}: exit {rc}, stderr {err.strip()!r}"):
        return None
    try:
        return json.loads(out, parse_constant=no_constant)
    except ValueError as e:
        check(False, f"{args}: not valid JSON ({e}): {out!r}")
        return None


def refused(code, args, *needles):
    """Exit `code`, a 'rotkit: error:' message without a library prefix, nothing on stdout."""
    rc, out, err = run(*args)
    check(rc == code, f"{args}: exit {rc}, expected {code}; stderr {err.strip()!r}")
    check(err.startswith("rotkit: error: "), f"{args}: stderr {err!r}")
    check("rotkit::" not in err, f"{args}: library prefix in the message: {err.strip()!r}")
    check("internal error" not in err, f"{args}: internal error: {err.strip()!r}")
    check(out == "", f"{args}: printed on stdout: {out!r}")
    for n in needles:
        check(n in err, f"{args}: message lacks {n!r}: {err.strip()!r}")
    return err


# ---- closed forms (CONVENTIONS §1, §2, §4, §5) ------------------------------------------------

def axis_angle_matrix(n, t):
    """Rodrigues for a unit axis n (CONVENTIONS §5)."""
    S = [[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]]
    S2 = matmul(S, S)
    return [[(1 if i == j else 0) + math.sin(t) * S[i][j] + (1 - math.cos(t)) * S2[i][j] for j in range(3)]
            for i in range(3)]


def deg_residue(x):
    """x degrees modulo 360, exactly (fmod is exact), in radians."""
    return math.radians(math.fmod(x, 360.0))


DEG = math.pi / 180
SEQS = ["XYZ", "ZYX", "zxz", "YXY", "xzy", "ZXZ"]

# ---- 1. rates whose results overflow: exit 3, never inf, never exit 1 -----------------------

for seq in ("ZYX", "xyz", "zxz", "YZY"):
    mid = 0.3 if seq.lower()[0] == seq.lower()[2] else -1.5
    for json_flag in ([], ["--json"]):
        refused(3, ["rates", "--seq", seq, "--angles", 0, mid, 0, "--rates", 1.7e308, 0, 1.7e308, *json_flag])
        refused(3, ["rates", "--seq", seq, "--angles", 0, mid, 0, "--rates", 1e308, -1e308, 1e308, *json_flag])
        # only in deg/s does it overflow (the inverse map checks in rad/s)
        for frame in ("--omega-body", "--omega-fixed"):
            refused(3, ["rates", "--seq", seq, "--angles", 0, 60 if mid == -1.5 else 20, 0, frame, 1e308, 1e308, 1e308,
                        "--deg", *json_flag], "overflow")
    refused(3, ["rates", "--seq", seq, "--angles", 0, 60 if mid == -1.5 else 20, 0, "--omega-body", 0, 0, 1e308, "--deg"]
            if seq == "ZYX" else ["rates", "--seq", seq, "--angles", 0, mid, 0, "--rates", 1.7e308, 0, 1.7e308])
# large but representable results still work
o = ok_json("rates", "--seq", "ZYX", "--angles", 0, 0, 0, "--rates", 1e300, 0, 0, "--json")
if o:
    check(o["omega_body"][2] == 1e300 or abs(o["omega_body"][2] / 1e300 - 1) < 1e-15, f"rates 1e300: {o}")

# ---- 2. --deg with huge angles: reduced modulo 360° exactly ----------------------------------

for seq in SEQS:
    for big in (1e10, 1e15, 1e20, -1e20, 3.6e300, 1.2345e200):
        for pos in range(3):
            a = [10.0, 20.0, 30.0]
            a[pos] = big
            o = ok_json("convert", "--from", "euler-" + seq, "--to", "matrix", "--json", "--deg", "--", *a)
            if o:
                exp = flat(euler_matrix(seq, [deg_residue(v) for v in a]))
                check(max_diff(o["matrix"], exp) < 1e-15, f"euler-{seq} --deg {a}: {o['matrix']} != {exp}")
for big in (1e20, -7e18, 1e300):
    o = ok_json("convert", "--from", "rpy", "--to", "matrix", "--json", "--deg", "--", big, 5, 7)
    if o:
        exp = flat(matmul(matmul(Rz(7 * DEG), Ry(5 * DEG)), Rx(deg_residue(big))))
        check(max_diff(o["matrix"], exp) < 1e-15, f"rpy --deg roll {big}: {o['matrix']}")
    o = ok_json("convert", "--from", "axis-angle", "--to", "matrix", "--json", "--deg", "--", 0, 0, 1, big)
    if o:
        exp = flat(Rz(deg_residue(big)))
        check(max_diff(o["matrix"], exp) < 1e-15, f"axis-angle --deg angle {big}: {o['matrix']}")
    for axis in ((0, 0, 1), (1, 0, 0), (0, -1, 0)):
        # a rotation vector's length is reduced, not its components
        r = [big * c for c in axis]
        o = ok_json("convert", "--from", "rotvec", "--to", "matrix", "--json", "--deg", "--", *r)
        if o:
            t = deg_residue(abs(big)) * (1 if big > 0 else -1)
            exp = flat(axis_angle_matrix(axis, t))
            check(max_diff(o["matrix"], exp) < 1e-15, f"rotvec --deg {r}: {o['matrix']} != {exp}")
# the same values in degrees and reduced by hand give the same rates
for seq in ("ZYX", "zxz", "XZY"):
    o1 = ok_json("rates", "--seq", seq, "--angles", 1e20, 0.5 if seq[0] == seq[2] or seq[0].lower() == seq[2].lower() else 20, 1e15,
                 "--rates", 1, 2, 3, "--deg", "--json")
    o2 = ok_json("rates", "--seq", seq, "--angles", math.fmod(1e20, 360), 0.5 if seq[0].lower() == seq[2].lower() else 20,
                 math.fmod(1e15, 360), "--rates", 1, 2, 3, "--deg", "--json")
    if o1 and o2:
        check(max_diff(o1["omega_body"] + o1["omega_fixed"], o2["omega_body"] + o2["omega_fixed"]) < 1e-12,
              f"rates --deg with huge angles ({seq}): {o1} vs {o2}")
# rates in deg/s are not reduced: 720 deg/s is twice 360 deg/s
o1 = ok_json("rates", "--seq", "ZYX", "--angles", 0, 0, 0, "--rates", 0, 0, 720, "--deg", "--json")
if o1:
    check(abs(o1["omega_body"][0] - 720) < 1e-12, f"rates 720 deg/s reduced? {o1}")

# a printed rotation vector in degrees is never longer than 180°
def rotvec_len2_ok(v):
    return sum(Fraction(x) ** 2 for x in v) <= 180 ** 2


rng_vals = [(0, -0.9607861486650641, -0.19955102249387718, -0.1925340644016056)]
import random
rng = random.Random(7)
for _ in range(60):
    x, y, z = (rng.gauss(0, 1) for _ in range(3))
    n = math.sqrt(x * x + y * y + z * z)
    rng_vals.append((0, x / n, y / n, z / n))
for q in rng_vals:
    for fmt, vals in (("quat-wxyz", q), ("quat-xyzw", q[1:] + q[:1])):
        o = ok_json("convert", "--from", fmt, "--to", "rotvec,axis-angle", "--deg", "--json", "--", *vals)
        if o:
            check(rotvec_len2_ok(o["rotvec"]), f"|rotvec| > 180° for {fmt} {vals}: {o['rotvec']}")
            check(o["axis-angle"][3] <= 180, f"axis-angle angle > 180° for {vals}: {o['axis-angle']}")

# ---- 3. an axis accepted within tolerance: the rotation about that direction by the angle ----

for scale in (1.000000000000028, 0.99999999999998, 1 + 1e-14):
    for angle in (math.pi, 3.0, 1e6, -2.5):
        for axis in ((1, 0, 0), (0, 0, 1)):
            a = [scale * c for c in axis]
            o = ok_json("convert", "--from", "axis-angle", "--to", "quat-wxyz,matrix", "--json", "--", *a, angle)
            if o:
                exp = flat(axis_angle_matrix(axis, angle))
                check(max_diff(o["matrix"], exp) < 4e-16 * max(1, abs(angle)),
                      f"axis {a} angle {angle}: matrix off by {max_diff(o['matrix'], exp)}")

# ---- 4. --normalize with a subnormal (or huge) axis normalizes exactly -------------------------

for axis, unit in (((1e-312, 1e-312, 1e-312), (3 ** -0.5,) * 3), ((1e-310, 1e-310, 1e-310), (3 ** -0.5,) * 3),
                   ((5e-324, 0, 0), (1, 0, 0)), ((0, 5e-324, 5e-324), (0, 2 ** -0.5, 2 ** -0.5)),
                   ((1e300, 1e300, 0), (2 ** -0.5, 2 ** -0.5, 0)), ((0, -3e-320, 4e-320), (0, -0.6, 0.8))):
    for angle in (3, 0.5, -1):
        o = ok_json("convert", "--from", "axis-angle", "--to", "matrix", "--normalize", "--json", "--", *axis, angle)
        if o:
            exp = flat(axis_angle_matrix(unit, angle))
            check(max_diff(o["matrix"], exp) < 5e-16, f"--normalize axis {axis} angle {angle}: off by "
                  f"{max_diff(o['matrix'], exp)}")

# ---- 5. an overflowing or underflowing determinant is not reported as a reflection ------------

R0 = euler_matrix("ZYX", [0.7, -0.4, 2.1])
for k in (1e200, 1e150, 1e-200, 1e-120, 1e300):
    M = [k * v for v in flat(R0)]
    err = refused(3, ["convert", "--from", "matrix", "--to", "quat-wxyz", "--", *M], "--project")
    check("reflection" not in err and "cannot" not in err, f"{k}·R reported as a reflection / unrepairable: {err.strip()!r}")
    o = ok_json("convert", "--from", "matrix", "--to", "matrix", "--project", "--json", "--", *M)
    if o:
        check(max_diff(o["matrix"], flat(R0)) < 1e-15, f"--project of {k}·R: {o['matrix']}")
# a true reflection, large or not, is one
for k in (1, 1e200, 1e-200):
    M = [k * v for v in flat(R0)]
    M = M[:6] + [-v for v in M[6:]]
    refused(3, ["convert", "--from", "matrix", "--to", "quat-wxyz", "--project", "--", *M], "reflection")

# ---- 6. -inf / -nan inside options are values: invalid input naming the option -----------------

SPELLINGS = ["-inf", "-INF", "-Infinity", "-nan", "-NaN", "-nan(123)"]
base = {"--angles": [1, 0.5, 2], "--omega-body": [1, 2, 3], "--omega-fixed": [1, 2, 3], "--rates": [1, 2, 3]}
for opt in ("--omega-body", "--omega-fixed", "--rates"):
    for bad_opt in ("--angles", opt):
        for pos in range(3):
            for sp in SPELLINGS[:3] if pos else SPELLINGS:
                vals = {"--angles": list(base["--angles"]), opt: list(base[opt])}
                vals[bad_opt][pos] = sp
                args = ["rates", "--seq", "ZYX", "--angles", *vals["--angles"], opt, *vals[opt]]
                refused(3, args, f"{bad_opt} value {pos + 1} '{sp}' is not finite")
refused(3, ["rates", "--seq", "zxz", "--angles", 1, 0.5, 2, "--rates", 1, 2, 3, "--tolerance", "-inf"], "--tolerance '-inf'")
refused(3, ["rates", "--seq", "zxz", "--tolerance", "-nan", "--angles", 1, 0.5, 2, "--rates", 1, 2, 3], "--tolerance '-nan'")
# convert: the same message with and without "--"
for fmt, vals in (("rpy", [1, "-inf", 0]), ("quat-wxyz", [1, 0, "-nan", 0]), ("matrix", [1, 0, 0, 0, 1, 0, 0, 0, "-Infinity"])):
    e1 = refused(3, ["convert", "--from", fmt, "--to", "matrix", *vals])
    e2 = refused(3, ["convert", "--from", fmt, "--to", "matrix", "--", *vals])
    check(e1 == e2, f"convert {fmt} {vals}: different messages with and without '--': {e1!r} vs {e2!r}")
    check("value" in e1 and "is not finite" in e1, f"convert {fmt} {vals}: value not named: {e1!r}")
# a fourth value for --angles is the same usage error whether it is -inf or a number
rc1, _, e1 = run("rates", "--seq", "ZYX", "--angles", 1, 2, 3, "-inf", "--rates", 1, 2, 3)
rc2, _, e2 = run("rates", "--seq", "ZYX", "--angles", 1, 2, 3, 4, "--rates", 1, 2, 3)
check(rc1 == rc2 == 2 and e1 == e2, f"--angles with a fourth value: {rc1} {e1!r} vs {rc2} {e2!r}")
# a non-finite token where no value is expected at all is refused as invalid input
refused(3, ["rates", "-inf", "--seq", "ZYX", "--angles", 1, 2, 3, "--rates", 1, 2, 3], "'-inf' is not finite")
# -inf and -nan as option names stay what they are elsewhere: the usage of other options is unchanged
refused(2, ["rates", "--seq", "ZYX", "--angles", 1, 2, "--rates", 1, 2, 3], "--angles")

# ---- smaller: accepted quaternions are written normalized; library messages unprefixed ---------

for fmt in ("quat-wxyz", "quat-xyzw"):
    for vals in ([1.0000000000000284, 0, 0, 0], [0, 0, 0.9999999999999858, 0], [0.5 + 1e-14, 0.5, -0.5, 0.5],
                 [0.6, 0.8000000000000227, 0, 0]):
        o = ok_json("convert", "--from", fmt, "--to", "quat-wxyz,quat-xyzw", "--json", "--", *vals)
        if o:
            for k in ("quat-wxyz", "quat-xyzw"):
                n2 = sum(Fraction(x) ** 2 for x in o[k])
                check(abs(float(n2) - 1) <= 8 * 2 ** -52, f"{fmt} {vals} -> {k} {o[k]}: ‖q‖² − 1 = {float(n2) - 1}")
o = ok_json("convert", "--from", "quat-wxyz", "--to", "quat-wxyz", "--json", "--", 1.0000000000000284, 0, 0, 0)
if o:
    check(o["quat-wxyz"] == [1, 0, 0, 0], f"1.0000000000000284 0 0 0 written as {o['quat-wxyz']}")
# finite input whose conversion the library refuses: its message, without a prefix
for args in (["rotvec", 1.7e308, 1.7e308, 0], ["rotvec", -1.5e308, 1.5e308, 0], ["rotvec", 1e300, -1e300, 1e300, "--deg"]):
    for to in ("matrix", "quat-wxyz,rpy"):
        refused(3, ["convert", "--from", args[0], "--to", to, *args[4:], "--", *args[1:4]])
# an axis within tolerance with the largest finite angle: the rotation about its direction by that angle
for axis, unit in (((1.00000000000002, 0, 0), (1, 0, 0)), ((0, 0, 1.00000000000001), (0, 0, 1))):
    for angle in (1.7976931348623157e308, -1.7976931348623157e308):
        o1 = ok_json("convert", "--from", "axis-angle", "--to", "matrix,quat-wxyz", "--json", "--", *axis, angle)
        o2 = ok_json("convert", "--from", "axis-angle", "--to", "matrix,quat-wxyz", "--json", "--", *unit, angle)
        if o1 and o2:
            check(max_diff(o1["matrix"], o2["matrix"]) < 4e-16, f"axis {axis} angle {angle}: {o1} vs {o2}")
# --project's refusal of a reflection names no library function
for k in (1, 1e200, 1e-200):
    refused(3, ["convert", "--from", "matrix", "--to", "rpy", "--project", "--", k, 0, 0, 0, k, 0, 0, 0, -k], "reflection")

# --normalize of a quaternion whose norm is no double: refused as `convert` refuses it, whatever
# the outputs (batch and plot; every --to, not only one with a quaternion output)
big = "1.2e308"
for order, cols in (("quat-wxyz", "w,x,y,z"), ("quat-xyzw", "x,y,z,w")):
    refused(3, ["convert", "--from", order, "--to", "matrix", "--normalize", "--", big, big, big, big], "norm")
    for to in ("matrix", "euler-ZYX", "rotvec", "rpy", "quat-wxyz", "matrix,euler-XYX,rotvec", "all"):
        rc, out, err = run("batch", "--from", order, "--to", to, "--normalize", "--on-error", "nan",
                           stdin=f"{cols}\n{big},{big},{big},{big}\n0.5,0.5,0.5,0.5\n")
        lines = out.strip().split("\n")
        check(rc == 0 and len(lines) == 3, f"batch --to {to} --normalize: exit {rc}, {out!r} {err!r}")
        if len(lines) == 3:
            check(lines[1].endswith(",norm_overflow") and "nan" in lines[1], f"--to {to}: huge row {lines[1]!r}")
            check(lines[2].endswith(",ok"), f"--to {to}: the unit row {lines[2]!r}")
            check("the norm of the quaternion exceeds the largest double" in err, f"--to {to}: note {err!r}")

finish()
