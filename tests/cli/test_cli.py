#!/usr/bin/env python3
"""End-to-end tests of the `rotkit` command-line tool, driven as a user would.

Usage: python3 tests/cli/test_cli.py path/to/rotkit

Standard library only. Every expected value is computed here, independently of rotkit, from
the closed forms of docs/CONVENTIONS.md (§1 axis rotations, §2 Euler sequences and the
intrinsic/extrinsic identity, §4 quaternions, §5 rotation vectors). Prints every failed check
and exits non-zero if there was any.
"""

import json
import math
import random
import re

from closed_forms import Rx, Ry, Rz, euler_matrix, flat, matmul, max_diff, transpose

from harness import check, finish, run


def convert_json(*args):
    """Runs `rotkit convert ... --json`, checks exit 0, returns the object (keys in order)."""
    rc, out, err = run("convert", "--json", *args)
    if not check(rc == 0, f"convert {args}: exit {rc}, stderr: {err.strip()}"):
        return None
    pairs_seen = []

    def hook(pairs):
        keys = [k for k, _ in pairs]
        check(len(keys) == len(set(keys)), f"convert {args}: duplicate JSON keys {keys}")
        pairs_seen.append(keys)
        return dict(pairs)

    def no_constant(name):
        raise ValueError("non-standard JSON constant " + name)

    try:
        obj = json.loads(out, object_pairs_hook=hook, parse_constant=no_constant)
    except ValueError as e:
        check(False, f"convert {args}: output is not valid JSON ({e}): {out!r}")
        return None
    obj["__keys__"] = pairs_seen[-1]
    return obj


# ---- independent math (CONVENTIONS.md) ------------------------------------------------------

def quat_matrix(w, x, y, z):
    """Rotation matrix of a unit Hamilton quaternion (CONVENTIONS §4)."""
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def quat_mul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)


def axis_quat(axis, t):
    q = [math.cos(t / 2), 0.0, 0.0, 0.0]
    q["xyz".index(axis)+1] = math.sin(t / 2)
    return tuple(q)


def euler_quat(seq, angles):
    """Product of the three axis quaternions, in the order of the matrices (CONVENTIONS §2, §4)."""
    qs = [axis_quat(ch.lower(), a) for ch, a in zip(seq, angles)]
    if seq.isupper():
        return quat_mul(quat_mul(qs[0], qs[1]), qs[2])
    return quat_mul(quat_mul(qs[2], qs[1]), qs[0])


def canonical(q):
    """CONVENTIONS §4: w >= 0, and at w = 0 the first non-zero of x, y, z positive."""
    for c in q:
        if c != 0:
            return tuple(q) if c > 0 else tuple(-v for v in q)
    return tuple(q)


def quat_rotvec(q):
    """log map (CONVENTIONS §5): r = θ n with θ = 2 atan2(|v|, w) for the canonical q."""
    w, x, y, z = canonical(q)
    n = math.sqrt(x * x + y * y + z * z)
    if n == 0:
        return [0.0, 0.0, 0.0]
    theta = 2 * math.atan2(n, w)
    return [theta * x / n, theta * y / n, theta * z / n]


def rotvec_matrix(r):
    """Rodrigues (CONVENTIONS §5): R = I + sin θ S(n) + (1 − cos θ) S(n)²."""
    t = math.sqrt(sum(v * v for v in r))
    if t == 0:
        return [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    n = [v / t for v in r]
    S = [[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]]
    S2 = matmul(S, S)
    return [[(1 if i == j else 0) + math.sin(t) * S[i][j] + (1 - math.cos(t)) * S2[i][j] for j in range(3)]
            for i in range(3)]


def mat_from_flat(v):
    return [v[0:3], v[3:6], v[6:9]]


def rot_angle_between(A, B):
    """Angle (rad) of AᵀB, computed stably from its skew part and trace."""
    M = matmul(transpose(A), B)
    s = math.sqrt((M[2][1] - M[1][2]) ** 2 + (M[0][2] - M[2][0]) ** 2 + (M[1][0] - M[0][1]) ** 2) / 2
    c = (M[0][0] + M[1][1] + M[2][2] - 1) / 2
    return math.atan2(s, c)


def is_tait_bryan(seq):
    return len(set(seq.lower())) == 3


ALL_SEQS = ["XYZ", "YZX", "ZXY", "XZY", "ZYX", "YXZ", "ZXZ", "XYX", "YZY", "ZYZ", "XZX", "YXY",
            "xyz", "yzx", "zxy", "xzy", "zyx", "yxz", "zxz", "xyx", "yzy", "zyz", "xzx", "yxy"]
ALL_KEYS = ["matrix", "quat-wxyz", "quat-xyzw", "rotvec", "axis-angle", "mrp", "gibbs", "rpy"] + ["euler-" + s for s in ALL_SEQS]
DEG = math.pi / 180


def canonical_ranges_ok(seq, a):
    if not all(-math.pi < v <= math.pi for v in (a[0], a[2])):
        return False
    if is_tait_bryan(seq):
        return -math.pi / 2 <= a[1] <= math.pi / 2
    return 0 <= a[1] <= math.pi


def significant_digits(tok):
    """The significand digits of a decimal literal, without sign, point, exponent, or leading and
    trailing zeros: '0.0012300e5' -> '123'."""
    m = re.fullmatch(r"-?(\d*)\.?(\d*)(?:[eE][-+]?\d+)?", tok)
    assert m, tok
    return (m.group(1) + m.group(2)).strip("0") or "0"


def check_shortest(text, what):
    """Every number in `text` reads back exactly and has no more digits than Python's repr
    (the shortest round-trip form)."""
    toks = re.findall(r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?", text)
    bad = [t for t in toks if significant_digits(t) != significant_digits(repr(float(t)))]
    check(not bad, f"{what}: numbers not in shortest round-trip form: {bad[:5]}")
    return toks


# A fixed test rotation: intrinsic ZYX (ψ, θ, φ), away from gimbal lock.
PSI, THETA, PHI = 0.7, -0.4, 2.1
R0 = euler_matrix("ZYX", [PSI, THETA, PHI])
Q0 = canonical(euler_quat("ZYX", [PSI, THETA, PHI]))
ROTVEC0 = quat_rotvec(Q0)
ANGLE0 = math.sqrt(sum(v * v for v in ROTVEC0))
AXIS0 = [v / ANGLE0 for v in ROTVEC0]


def check_all_outputs(obj, R, what, deg=False, tol=1e-13):
    """Checks every output of `--to all` against the rotation R (independently computed)."""
    unit = DEG if deg else 1.0
    check(obj["__keys__"] == ALL_KEYS, f"{what}: --to all keys {obj['__keys__']} != {ALL_KEYS}")
    M = mat_from_flat(obj["matrix"])
    check(len(obj["matrix"]) == 9 and max_diff(flat(M), flat(R)) < tol, f"{what}: matrix {obj['matrix']} != {flat(R)}")
    q_exp = canonical(Q_of(R))
    wxyz, xyzw = obj["quat-wxyz"], obj["quat-xyzw"]
    check(len(wxyz) == 4 and max_diff(wxyz, q_exp) < tol, f"{what}: quat-wxyz {wxyz} != {q_exp}")
    check(wxyz[0] >= 0, f"{what}: quat-wxyz not canonical (w < 0): {wxyz}")
    check(xyzw == wxyz[1:] + wxyz[:1], f"{what}: quat-xyzw {xyzw} is not quat-wxyz {wxyz} reordered")
    rv = [v * unit for v in obj["rotvec"]]
    check(max_diff(flat(rotvec_matrix(rv)), flat(R)) < tol, f"{what}: rotvec {obj['rotvec']} is not the rotation")
    check(math.sqrt(sum(v * v for v in rv)) <= math.pi + 1e-15, f"{what}: |rotvec| > pi")
    aa = obj["axis-angle"]
    check(abs(math.sqrt(sum(v * v for v in aa[:3])) - 1) < 1e-15, f"{what}: axis-angle axis not unit: {aa}")
    check(0 <= aa[3] * unit <= math.pi + 1e-15, f"{what}: axis-angle angle outside [0, pi]: {aa}")
    check(max_diff(flat(rotvec_matrix([v * aa[3] * unit for v in aa[:3]])), flat(R)) < tol,
          f"{what}: axis-angle {aa} is not the rotation")
    p = obj["mrp"]  # not angles: the same with --deg
    check(len(p) == 3 and math.sqrt(sum(v * v for v in p)) <= 1 + 1e-15, f"{what}: |mrp| > 1: {p}")
    check(max_diff(flat(mrp_matrix(p)), flat(R)) < tol, f"{what}: mrp {p} is not the rotation")
    g = obj["gibbs"]
    check(len(g) == 3 and max_diff(flat(gibbs_matrix(g)), flat(R)) < tol, f"{what}: gibbs {g} is not the rotation")
    roll, pitch, yaw = [v * unit for v in obj["rpy"]]
    check(max_diff(flat(matmul(matmul(Rz(yaw), Ry(pitch)), Rx(roll))), flat(R)) < tol,
          f"{what}: rpy {obj['rpy']} is not Rz(yaw) Ry(pitch) Rx(roll) = R")
    for s in ALL_SEQS:
        e = obj["euler-" + s]
        if not check(isinstance(e, dict) and list(e.keys()) == ["angles", "gimbal_lock", "alternate"],
                     f"{what}: euler-{s} object keys {e}"):
            continue
        a = [v * unit for v in e["angles"]]
        alt = [v * unit for v in e["alternate"]]
        check(e["gimbal_lock"] is False, f"{what}: euler-{s} reports gimbal lock")
        check(canonical_ranges_ok(s, a), f"{what}: euler-{s} angles {e['angles']} outside the canonical ranges")
        check(max_diff(flat(euler_matrix(s, a)), flat(R)) < tol, f"{what}: euler-{s} angles {a} are not the rotation")
        check(max_diff(flat(euler_matrix(s, alt)), flat(R)) < tol, f"{what}: euler-{s} alternate {alt} is not the rotation")
        check(max_diff(a, alt) > 0.1, f"{what}: euler-{s} alternate equals the solution")


def mrp_matrix(p):
    """CONVENTIONS §5: the rotation of MRP p, q = ((1 - |p|²), 2p) / (1 + |p|²)."""
    s = sum(v * v for v in p)
    return quat_matrix((1 - s) / (1 + s), *[2 * v / (1 + s) for v in p])


def gibbs_matrix(g):
    """CONVENTIONS §5: the rotation of Gibbs vector g, q = (1, g) / sqrt(1 + |g|²)."""
    n = math.sqrt(1 + sum(v * v for v in g))
    return quat_matrix(1 / n, *[v / n for v in g])


def Q_of(R):
    """Quaternion of a rotation matrix (for expectations only): largest-pivot method."""
    t = R[0][0] + R[1][1] + R[2][2]
    if t > 0:
        w = math.sqrt(1 + t) / 2
        return (w, (R[2][1] - R[1][2]) / (4 * w), (R[0][2] - R[2][0]) / (4 * w), (R[1][0] - R[0][1]) / (4 * w))
    i = max(range(3), key=lambda k: R[k][k])
    j, k = (i + 1) % 3, (i + 2) % 3
    v = [0.0, 0.0, 0.0]
    v[i] = math.sqrt(1 + R[i][i] - R[j][j] - R[k][k]) / 2
    w = (R[k][j] - R[j][k]) / (4 * v[i])
    v[j] = (R[j][i] + R[i][j]) / (4 * v[i])
    v[k] = (R[k][i] + R[i][k]) / (4 * v[i])
    return (w, v[0], v[1], v[2])


# ---- 1. closed-form values, each format as output ------------------------------------------

# Rz(30°) from Euler, rpy, axis-angle, rotvec and quaternion input (CONVENTIONS §1).
c30, s30 = math.cos(30 * DEG), math.sin(30 * DEG)
RZ30 = [c30, -s30, 0, s30, c30, 0, 0, 0, 1]
for args in (["--from", "euler-ZYX", "--deg", 30, 0, 0], ["--from", "euler-xyz", "--deg", 0, 0, 30], ["--from", "euler-zyx", "--deg", 30, 0, 0],
             ["--from", "rpy", "--deg", 0, 0, 30], ["--from", "axis-angle", "--deg", 0, 0, 1, 30],
             ["--from", "rotvec", 0, 0, math.pi / 6], ["--from", "rotvec", "--deg", 0, 0, 30],
             ["--from", "quat-wxyz", math.cos(math.pi / 12), 0, 0, math.sin(math.pi / 12)],
             ["--from", "quat-xyzw", 0, 0, math.sin(math.pi / 12), math.cos(math.pi / 12)],
             ["--from", "euler-ZXZ", "--deg", 10, 0, 20], ["--from", "euler-zxz", "--deg", -15, 0, 45]):
    o = convert_json("--to", "matrix", *args)
    if o:
        check(max_diff(o["matrix"], RZ30) < 4e-16, f"Rz(30°) from {args}: {o['matrix']} != {RZ30}")

# 90° about x (CONVENTIONS §4: q = (cos θ/2, sin θ/2 n)).
h = math.sqrt(0.5)
o = convert_json("--from", "axis-angle", "--to", "quat-wxyz,quat-xyzw,rotvec,matrix,axis-angle", "--deg", 1, 0, 0, 90)
if o:
    check(max_diff(o["quat-wxyz"], [h, h, 0, 0]) < 2e-16, f"quat-wxyz of 90° about x: {o['quat-wxyz']}")
    check(max_diff(o["quat-xyzw"], [h, 0, 0, h]) < 2e-16, f"quat-xyzw of 90° about x: {o['quat-xyzw']}")
    check(max_diff(o["rotvec"], [90, 0, 0]) < 1e-13, f"rotvec --deg of 90° about x: {o['rotvec']} (length in degrees)")
    check(max_diff(o["matrix"], [1, 0, 0, 0, 0, -1, 0, 1, 0]) < 3e-16, f"matrix of 90° about x: {o['matrix']}")
    check(max_diff(o["axis-angle"], [1, 0, 0, 90]) < 1e-13, f"axis-angle --deg of 90° about x: {o['axis-angle']}")
o = convert_json("--from", "quat-wxyz", "--to", "rotvec,axis-angle", h, h, 0, 0)
if o:
    check(max_diff(o["rotvec"], [math.pi / 2, 0, 0]) < 3e-16, f"rotvec (rad) of 90° about x: {o['rotvec']}")
    check(max_diff(o["axis-angle"], [1, 0, 0, math.pi / 2]) < 3e-16, f"axis-angle (rad) of 90° about x: {o['axis-angle']}")

# ZYX angles of a known matrix: CONVENTIONS §2 reference formula, computed here.
r = R0
th = math.atan2(-r[2][0], math.hypot(r[0][0], r[1][0]))
ps = math.atan2(r[1][0] / math.cos(th), r[0][0] / math.cos(th))
ph = math.atan2(r[2][1] / math.cos(th), r[2][2] / math.cos(th))
o = convert_json("--from", "matrix", "--to", "euler-ZYX,euler-xyz,rpy", *flat(R0))
if o:
    check(max_diff(o["euler-ZYX"]["angles"], [ps, th, ph]) < 1e-14 and max_diff([ps, th, ph], [PSI, THETA, PHI]) < 1e-14,
          f"euler-ZYX of Rz(ψ)Ry(θ)Rx(φ): {o['euler-ZYX']['angles']} != {[ps, th, ph]}")
    # Intrinsic ZYX (ψ, θ, φ) == extrinsic xyz (φ, θ, ψ) (CONVENTIONS §2).
    check(max_diff(o["euler-xyz"]["angles"], o["euler-ZYX"]["angles"][::-1]) < 1e-15,
          f"euler-xyz {o['euler-xyz']['angles']} is not euler-ZYX {o['euler-ZYX']['angles']} reversed")
    check(max_diff(o["euler-xyz"]["alternate"], o["euler-ZYX"]["alternate"][::-1]) < 1e-15, "euler-xyz alternate vs ZYX")
    # rpy = ZYX with (yaw, pitch, roll).
    check(max_diff(o["rpy"], [PHI, THETA, PSI]) < 1e-14, f"rpy of the matrix: {o['rpy']} != {[PHI, THETA, PSI]}")
    # Alternate solution for Tait–Bryan: (α + π, π − β, γ + π), wrapped.
    wrap = lambda a: math.atan2(math.sin(a), math.cos(a))
    check(max_diff(o["euler-ZYX"]["alternate"], [wrap(PSI + math.pi), wrap(math.pi - THETA), wrap(PHI + math.pi)]) < 1e-14,
          f"euler-ZYX alternate: {o['euler-ZYX']['alternate']}")

# The identity from the other side: extrinsic xyz input gives the same matrix as intrinsic ZYX reversed.
o1 = convert_json("--from", "euler-xyz", "--to", "matrix", PHI, THETA, PSI)
o2 = convert_json("--from", "euler-ZYX", "--to", "matrix", PSI, THETA, PHI)
if o1 and o2:
    check(max_diff(o1["matrix"], o2["matrix"]) < 1e-15 and max_diff(o1["matrix"], flat(R0)) < 1e-15,
          "euler-xyz (φ, θ, ψ) and euler-ZYX (ψ, θ, φ) inputs give different matrices")

# rpy input (CONVENTIONS §2: rpy(roll, pitch, yaw) = Rz(yaw) Ry(pitch) Rx(roll)).
o = convert_json("--from", "rpy", "--to", "matrix,euler-ZYX", PHI, THETA, PSI)
if o:
    check(max_diff(o["matrix"], flat(R0)) < 1e-15, f"rpy input matrix {o['matrix']}")
    check(max_diff(o["euler-ZYX"]["angles"], [PSI, THETA, PHI]) < 1e-14, f"rpy input → euler-ZYX {o['euler-ZYX']}")

# ---- 2. every format as input, every format as output (--to all) ---------------------------

inputs = {
    "matrix": flat(R0),
    "quat-wxyz": list(Q0),
    "quat-xyzw": list(Q0[1:]) + [Q0[0]],
    "rotvec": ROTVEC0,
    "axis-angle": AXIS0 + [ANGLE0],
    "rpy": [PHI, THETA, PSI],
    "mrp": [v / (1 + canonical(Q0)[0]) for v in canonical(Q0)[1:]],
    "gibbs": [v / canonical(Q0)[0] for v in canonical(Q0)[1:]],
    "euler-ZYX": [PSI, THETA, PHI],
    "euler-xyz": [PHI, THETA, PSI],
}
for fmt, vals in inputs.items():
    o = convert_json("--from", fmt, "--to", "all", "--", *[repr(v) for v in vals])
    if o:
        check_all_outputs(o, R0, f"--from {fmt} --to all")
    # the same in degrees (angles scaled in and out; matrix and quaternions unchanged)
    dvals = vals if fmt in ("matrix", "quat-wxyz", "quat-xyzw", "mrp", "gibbs") else (
        vals[:3] + [vals[3] / DEG] if fmt == "axis-angle" else [v / DEG for v in vals])
    o = convert_json("--from", fmt, "--to", "all", "--deg", "--", *[repr(v) for v in dvals])
    if o:
        check_all_outputs(o, R0, f"--from {fmt} --to all --deg", deg=True)

# ---- 3. round trips through all 24 Euler formats ------------------------------------------

rng = random.Random(20261212)
for s in ALL_SEQS:
    for trial in range(3):
        a = [rng.uniform(-3.1, 3.1), rng.uniform(-1.5, 1.5) if is_tait_bryan(s) else rng.uniform(0.05, 3.09),
             rng.uniform(-3.1, 3.1)]
        o = convert_json("--from", "euler-" + s, "--to", "euler-" + s + ",matrix,quat-wxyz", "--", *[repr(v) for v in a])
        if not o:
            continue
        e = o["euler-" + s]
        check(max_diff(e["angles"], a) < 1e-13, f"euler-{s} round trip: {a} -> {e['angles']}")
        check(e["gimbal_lock"] is False, f"euler-{s} round trip: spurious gimbal lock for {a}")
        check(max_diff(o["matrix"], flat(euler_matrix(s, a))) < 1e-15, f"euler-{s} {a}: matrix {o['matrix']}")
        check(max_diff(o["quat-wxyz"], canonical(euler_quat(s, a))) < 1e-15, f"euler-{s} {a}: quaternion {o['quat-wxyz']}")
        # back from the matrix and from the quaternion, through every other sequence too
        t = ALL_SEQS[(ALL_SEQS.index(s) + 7 * trial + 1) % 24]
        o2 = convert_json("--from", "matrix", "--to", "euler-" + t, "--", *[repr(v) for v in o["matrix"]])
        o3 = convert_json("--from", "quat-wxyz", "--to", "euler-" + t, "--", *[repr(v) for v in o["quat-wxyz"]])
        if o2 and o3:
            for src, ob in (("matrix", o2), ("quat-wxyz", o3)):
                b = ob["euler-" + t]["angles"]
                check(max_diff(flat(euler_matrix(t, b)), flat(euler_matrix(s, a))) < 1e-14,
                      f"euler-{s} {a} -> {src} -> euler-{t} {b}: not the same rotation")
                check(canonical_ranges_ok(t, b), f"euler-{t} from {src}: {b} outside the canonical ranges")
            check(max_diff(o2["euler-" + t]["angles"], o3["euler-" + t]["angles"]) < 1e-13,
                  f"euler-{t} from the matrix and from the quaternion differ")
    # degrees
    o = convert_json("--from", "euler-" + s, "--to", "euler-" + s, "--deg", 30, 50, -70)
    if o:
        check(max_diff(o["euler-" + s]["angles"], [30, 50, -70]) < 1e-12, f"euler-{s} --deg round trip: {o['euler-' + s]}")

# ---- 4. JSON shape and shortest round-trip numbers ------------------------------------------

rc, out, err = run("convert", "--from", "euler-ZYX", "--to", "matrix,euler-zxz,quat-xyzw,rpy,euler-ZYX", "--json", "--deg",
                   30, 45, 60)
check(rc == 0 and err == "", f"json run: rc {rc}, stderr {err!r}")
try:
    o = json.loads(out, object_pairs_hook=lambda p: {"__keys__": [k for k, _ in p], **dict(p)})
    check(o["__keys__"] == ["matrix", "euler-zxz", "quat-xyzw", "rpy", "euler-ZYX"], f"JSON keys/order: {o['__keys__']}")
    for k in ("matrix", "quat-xyzw", "rpy"):
        check(isinstance(o[k], list) and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in o[k]),
              f"JSON {k} is not a flat array of numbers: {o[k]}")
    check(len(o["matrix"]) == 9 and len(o["quat-xyzw"]) == 4 and len(o["rpy"]) == 3, "JSON array lengths")
    for k in ("euler-zxz", "euler-ZYX"):
        e = o[k]
        check(e["__keys__"] == ["angles", "gimbal_lock", "alternate"], f"JSON {k} keys: {e['__keys__']}")
        check(isinstance(e["gimbal_lock"], bool) and len(e["angles"]) == 3 and len(e["alternate"]) == 3, f"JSON {k}: {e}")
except (ValueError, KeyError, TypeError) as ex:
    check(False, f"JSON shape: {ex}: {out!r}")
check_shortest(out, "--json output")

# Exact pass-through where no arithmetic is involved: quat-wxyz in, quat-xyzw out.
w = repr(math.sqrt(1 - 0.1 ** 2 - 0.3 ** 2 - 0.5 ** 2))
rc, out, err = run("convert", "--from", "quat-wxyz", "--to", "quat-xyzw", "--json", w, "0.1", "0.3", "0.5")
check(rc == 0 and json.loads(out)["quat-xyzw"] == [0.1, 0.3, 0.5, float(w)], f"quat pass-through: {out}")
check(re.search(r"\[0\.1, 0\.3, 0\.5, " + re.escape(w) + r"\]", out) is not None,
      f"quat pass-through not printed in shortest form ('0.1', not '0.10000000000000001'): {out}")
rc, out, err = run("convert", "--from", "quat-wxyz", "--to", "quat-xyzw", w, "0.1", "0.3", "0.5")
check(rc == 0 and "0.1  0.3  0.5  " + w in out, f"human quat pass-through: {out!r}")
check_shortest(out, "human output")
# the library value, printed with all its digits: repr(float(text)) == text
o = convert_json("--from", "rotvec", "--to", "matrix", 0.1, 0, 0)
if o:
    check(max_diff(o["matrix"], flat(Rx(0.1))) < 2e-16, f"Rx(0.1) matrix: {o['matrix']}")
# −0 is printed as 0
rc, out, err = run("convert", "--from", "rotvec", "--to", "matrix", "--json", 0, 0, 0)
check(rc == 0 and "-0" not in out and json.loads(out)["matrix"] == [1, 0, 0, 0, 1, 0, 0, 0, 1], f"identity: {out}")
rc, out, err = run("convert", "--from", "quat-wxyz", "--to", "quat-wxyz,euler-ZYX", "--json", 1, "-0", "-0", "-0.0")
check(rc == 0 and re.search(r"-0(?![.\d])", out) is None and json.loads(out)["quat-wxyz"] == [1, 0, 0, 0], f"-0 printed: {out}")

# ---- 5. negative values, with and without "--" --------------------------------------------

outs = []
for args in (["-30", "-45", "-60"], ["--", "-30", "-45", "-60"], ["-30", "-45", "-60", "--"]):
    rc, out, err = run("convert", "--from", "euler-ZYX", "--to", "matrix,euler-ZYX", "--deg", "--json", *args)
    check(rc == 0, f"negative values {args}: rc {rc} {err.strip()}")
    outs.append(out)
check(outs[0] == outs[1] == outs[2], "negative values give different results with and without --")
if outs[0]:
    o = json.loads(outs[0])
    check(max_diff(o["matrix"], flat(euler_matrix("ZYX", [-30 * DEG, -45 * DEG, -60 * DEG]))) < 1e-15, "negative ZYX matrix")
    check(max_diff(o["euler-ZYX"]["angles"], [-30, -45, -60]) < 1e-12, f"negative ZYX angles {o['euler-ZYX']}")
# forms CLI11 would take for options: "-.5", exponents, and flags after the values
rc1, out1, _ = run("convert", "--from", "rotvec", "--to", "rotvec", "--json", "-.5", "-0.25", "-1e-1")
rc2, out2, _ = run("convert", "--json", "--from", "rotvec", "--to", "rotvec", "--", "-0.5", "-.25", "-1e-1")
rc3, out3, _ = run("convert", "--from", "rotvec", "-0.5", "-0.25", "-0.1", "--to", "rotvec", "--json")
check(rc1 == rc2 == rc3 == 0 and out1 == out2 == out3, f"'-.5' forms: {rc1} {rc2} {rc3} {out1} {out2} {out3}")
if rc1 == 0:
    check(max_diff(json.loads(out1)["rotvec"], [-0.5, -0.25, -0.1]) < 1e-15, f"rotvec round trip: {out1}")

# ---- 6. gimbal lock ------------------------------------------------------------------------

for src in (["--from", "euler-ZYX", "--deg", 10, 90, 20], ["--from", "quat-wxyz", *euler_quat("ZYX", [10 * DEG, 90 * DEG, 20 * DEG])],
            ["--from", "matrix", *flat(euler_matrix("ZYX", [10 * DEG, math.pi / 2, 20 * DEG]))]):
    deg = "--deg" in src
    o = convert_json("--to", "euler-ZYX,rpy", "--deg", *[a for a in src if a != "--deg"]) if not deg else \
        convert_json("--to", "euler-ZYX,rpy", *src)
    if not o:
        continue
    e = o["euler-ZYX"]
    check(e["gimbal_lock"] is True, f"gimbal lock not reported for ZYX (10, 90, 20) deg from {src[1]}: {e}")
    check(e["angles"][0] == 0 and abs(e["angles"][1] - 90) < 1e-12, f"lock policy (first angle 0): {e}")
    # CONVENTIONS §2: at θ = +90°, ψ = 0 and φ = φ − ψ of the input = 10°
    check(abs(e["angles"][2] - 10) < 1e-9, f"ZYX at lock: third angle {e['angles'][2]} != 10")
    check(e["alternate"][2] == 0 and abs(e["alternate"][0] + 10) < 1e-9, f"ZYX at lock: alternate {e['alternate']}")
    check(max_diff(flat(euler_matrix("ZYX", [v * DEG for v in e["angles"]])),
                   flat(euler_matrix("ZYX", [10 * DEG, 90 * DEG, 20 * DEG]))) < 1e-15, "lock angles are not the rotation")
    check(o["rpy"][2] == 0 and abs(o["rpy"][0] - 10) < 1e-9, f"rpy at lock (yaw 0): {o['rpy']}")
o = convert_json("--from", "euler-ZYX", "--to", "euler-ZYX", "--deg", "--gimbal-policy", "zero-third", 10, -90, 20)
if o:
    e = o["euler-ZYX"]
    # at θ = −90° only φ + ψ = 30° is defined; zero-third puts it all in ψ
    check(e["gimbal_lock"] and e["angles"][2] == 0 and abs(e["angles"][0] - 30) < 1e-9, f"zero-third at −90°: {e}")
o = convert_json("--from", "euler-zxz", "--to", "euler-zxz,euler-ZXZ", "--deg", 10, 0, 20)
if o:
    for k in ("euler-zxz", "euler-ZXZ"):
        e = o[k]
        check(e["gimbal_lock"] and e["angles"][0] == 0 and abs(e["angles"][2] - 30) < 1e-9, f"{k} at β = 0: {e}")
rc, out, err = run("convert", "--from", "euler-ZYX", "--to", "euler-ZYX", "--deg", 10, 90, 20)
check(rc == 0 and re.search(r"gimbal lock\s+yes", out) and "deg" in out, f"human gimbal lock output: {out!r}")
rc, out, err = run("convert", "--from", "euler-ZYX", "--to", "euler-ZYX", "--deg", 10, 80, 20)
check(rc == 0 and re.search(r"gimbal lock\s+no", out), f"human no-lock output: {out!r}")

# ---- 7. --project and --normalize ----------------------------------------------------------

a_, b_ = 0.866, 0.5
Mp = [a_, -b_, 0, b_, a_, 0, 0, 0, 1]
sc = math.hypot(a_, b_)  # M = s·Rz(φ) in the xy block: nearest rotation Rz(φ), distance √2·|s − 1|
phi_p = math.atan2(b_, a_)
rc, out, err = run("convert", "--from", "matrix", "--to", "quat-wxyz", *Mp)
check(rc == 3 and err.startswith("rotkit: error:") and out == "", f"non-orthonormal matrix: rc {rc}, {err!r}")
defect = max(abs(v) for v in [sc * sc - 1])  # max|MᵀM − I| = s² − 1 (diagonal of the xy block)
m = re.search(r"max\|MᵀM − I\| = ([0-9.e+-]+)", err)
check(m is not None and abs(float(m.group(1)) - defect) < 1e-15, f"measured defect in message (expected {defect}): {err!r}")
check("--project" in err, f"non-orthonormal matrix message lacks the --project hint: {err!r}")
o = convert_json("--from", "matrix", "--to", "quat-wxyz,matrix", "--project", *Mp)
if o:
    check(max_diff(o["quat-wxyz"], [math.cos(phi_p / 2), 0, 0, math.sin(phi_p / 2)]) < 1e-15, f"--project quaternion {o['quat-wxyz']}")
    check(max_diff(o["matrix"], flat(Rz(phi_p))) < 1e-15, f"--project matrix {o['matrix']}")
    p = o.get("projection", {})
    check(set(p) == {"frobenius_distance", "max_entry_change"}, f"projection key: {p}")
    check(abs(p.get("frobenius_distance", -1) - math.sqrt(2) * abs(sc - 1)) < 1e-15, f"frobenius distance {p}")
    check(abs(p.get("max_entry_change", -1) - abs(sc - 1) * max(a_, b_) / sc) < 1e-15, f"max entry change {p}")
rc, out, err = run("convert", "--from", "matrix", "--to", "quat-wxyz", "--project", *Mp)
m = re.search(r"‖M − R‖_F = ([0-9.e+-]+)", err)
check(rc == 0 and m and abs(float(m.group(1)) - math.sqrt(2) * abs(sc - 1)) < 1e-15 and "quat-wxyz" in out,
      f"--project human mode: note on stderr: {err!r}")
# a valid rotation moves by (almost) nothing
o = convert_json("--from", "matrix", "--to", "matrix", "--project", *flat(R0))
if o:
    check(o["projection"]["frobenius_distance"] < 1e-15, f"--project of a rotation moved it: {o['projection']}")

o = convert_json("--from", "quat-wxyz", "--to", "quat-wxyz", "--normalize", 2, 0, 0, 2)
if o:
    check(max_diff(o["quat-wxyz"], [h, 0, 0, h]) < 2e-16, f"--normalize: {o['quat-wxyz']}")
    check(abs(o.get("normalization", {}).get("quaternion_norm", 0) - 2 * math.sqrt(2)) < 1e-15, f"normalization: {o}")
rc, out, err = run("convert", "--from", "quat-xyzw", "--to", "quat-wxyz", "--normalize", 0, 0, 2, 2)
check(rc == 0 and "normalize" in err and "2.8284271247461903" in err, f"--normalize note: {err!r}")
o = convert_json("--from", "axis-angle", "--to", "matrix", "--normalize", "--deg", 0, 0, 5, 30)
if o:
    check(max_diff(o["matrix"], RZ30) < 4e-16, f"--normalize axis: {o['matrix']}")

# ---- 8. errors: exit codes and messages ----------------------------------------------------

def expect_error(code, args, *needles):
    rc, out, err = run(*args)
    ok = check(rc == code, f"{args}: exit {rc}, expected {code}; stderr {err.strip()!r}")
    ok = check(err.startswith("rotkit: error:"), f"{args}: stderr does not start with 'rotkit: error:': {err!r}") and ok
    ok = check(out == "", f"{args}: printed to stdout on error: {out!r}") and ok
    for n in needles:
        check(n in err, f"{args}: message lacks {n!r}: {err.strip()!r}")
    return err

I9 = [1, 0, 0, 0, 1, 0, 0, 0, 1]
# usage errors (2)
expect_error(2, ["convert", "--from", "matrix", "--to", "rpy", *I9[:8]], "--from matrix needs 9 values, got 8")
expect_error(2, ["convert", "--from", "quat-wxyz", "--to", "rpy", 1, 0, 0, 0, 0], "needs 4 values, got 5")
expect_error(2, ["convert", "--from", "euler-ZYX", "--to", "rpy"], "needs 3 values, got 0")
expect_error(2, ["convert", "--from", "rpy", "--to", "matrix", 1, "1.5x", 0], "'1.5x' is not a number")
expect_error(2, ["convert", "--from", "rpy", "--to", "matrix", 1, "", 0], "value 2 is empty")
expect_error(2, ["convert", "--from", "rpy", "--to", "matrix", 1, "0x1p3", 0], "'0x1p3' is not a number")
expect_error(2, ["convert", "--from", "rpy", "--to", "matrix", 1, "1,5", 0], "not a number")
expect_error(2, ["convert", "--from", "bogus", "--to", "matrix", 1, 2, 3], "unknown format 'bogus'", "euler-SEQ")
expect_error(2, ["convert", "--from", "rpy", "--to", "matrix,quaternion", 1, 2, 3], "--to: unknown format 'quaternion'")
expect_error(2, ["convert", "--from", "rpy", "--to", "matrix,,rpy", 1, 2, 3], "empty format name")
expect_error(2, ["convert", "--from", "all", "--to", "matrix", 1, 2, 3], "output format only")
expect_error(2, ["convert", "--from", "euler-ZYZX", "--to", "matrix", 1, 2, 3], "'euler-ZYZX'", "4 characters instead of 3")
expect_error(2, ["convert", "--from", "rpy", "--to", "euler-ZyX", 1, 2, 3], "'euler-ZyX'", "mixes upper case")
expect_error(2, ["convert", "--from", "euler-zzx", "--to", "matrix", 1, 2, 3], "consecutive")
expect_error(2, ["convert", "--from", "euler-abc", "--to", "matrix", 1, 2, 3], "is not one of x, y, z")
expect_error(2, ["convert", "--from", "rpy", "--to", "matrix", "--bogus", 1, 2, 3], "--bogus")
expect_error(2, ["convert", "--to", "matrix", 1, 2, 3], "--from is required")
expect_error(2, ["convert", "--from", "rpy", 1, 2, 3], "--to is required")
expect_error(2, ["convert", "--from", "rpy", "--to", "rpy", "--gimbal-policy", "zero-second", 1, 2, 3], "zero-second")
expect_error(2, ["convert", "--from", "rpy", "--to", "matrix", "--project", 1, 2, 3], "--project applies to matrix input only")
expect_error(2, ["convert", "--from", "matrix", "--to", "rpy", "--normalize", *I9], "--normalize applies to", "--project")
expect_error(2, [], "subcommand")
expect_error(2, ["frobnicate"])
# invalid input (3)
expect_error(3, ["convert", "--from", "matrix", "--to", "rpy", 1, 0, 0, 0, 1, 0, 0, 0, 1.01], "not a rotation",
             "max|MᵀM − I| = 0.020100000000000007", "det M = 1.01", "--project")
expect_error(3, ["convert", "--from", "matrix", "--to", "rpy", 1, 0, 0, 0, 1, 0, 0, 0, -1], "det M = -1", "reflection")
expect_error(3, ["convert", "--from", "matrix", "--to", "rpy", "--project", 1, 0, 0, 0, 1, 0, 0, 0, -1], "reflection")
expect_error(3, ["convert", "--from", "matrix", "--to", "rpy", "--project", 1, 0, 0, 0, 1, 0, 0, 0, 0], "rank-deficient")
expect_error(3, ["convert", "--from", "matrix", "--to", "rpy", "--project", *([0] * 9)], "zero")
expect_error(3, ["convert", "--from", "quat-wxyz", "--to", "rpy", 1, 1, 0, 0], "not of unit norm",
             "‖q‖ = 1.4142135623730951", "--normalize")
expect_error(3, ["convert", "--from", "quat-xyzw", "--to", "rpy", 0, 0, 0, 0.9999], "‖q‖ = 0.9999", "--normalize")
expect_error(3, ["convert", "--from", "quat-wxyz", "--to", "rpy", 0, 0, 0, 0], "quaternion is zero")
expect_error(3, ["convert", "--from", "quat-wxyz", "--to", "rpy", "--normalize", 0, 0, 0, 0], "quaternion is zero")
expect_error(3, ["convert", "--from", "axis-angle", "--to", "rpy", 1, 1, 0, 0.5], "not a unit vector",
             "‖axis‖ = 1.4142135623730951", "--normalize")
expect_error(3, ["convert", "--from", "axis-angle", "--to", "rpy", 0, 0, 0, 0.5], "axis is zero")
expect_error(3, ["convert", "--from", "rpy", "--to", "matrix", 1, "nan", 0], "'nan' is not finite")
expect_error(3, ["convert", "--from", "rpy", "--to", "matrix", 1, "inf", 0], "'inf' is not finite")
expect_error(3, ["convert", "--from", "rpy", "--to", "matrix", "--", 1, "-inf", 0], "'-inf' is not finite")
expect_error(3, ["convert", "--from", "rpy", "--to", "matrix", 1, "-inf", 0], "'-inf' is not finite")
expect_error(3, ["convert", "--from", "rpy", "--to", "matrix", 1, "1e999", 0], "too large")
expect_error(3, ["convert", "--from", "quat-wxyz", "--to", "rpy", "--normalize", 1e308, 1e308, 1e308, 1e308],
             "exceeds the largest double")
expect_error(3, ["convert", "--from", "axis-angle", "--to", "rpy", "--normalize", 1.5e308, 1.5e308, 0, 1],
             "exceeds the largest double")
expect_error(3, ["convert", "--from", "matrix", "--to", "rpy", "--project", "--json", 1.7e308, 0, 0, 0, 1.7e308, 0, 0, 0, 1.7e308],
             "exceeds the largest double")
# extreme but representable inputs work (the library's scaling keeps them exact)
o = convert_json("--from", "matrix", "--to", "quat-wxyz", "--project", 1e300, 0, 0, 0, 0, -1e300, 0, 1e300, 0)
if o:
    check(max_diff(o["quat-wxyz"], [h, h, 0, 0]) < 2e-16 and abs(o["projection"]["frobenius_distance"] / (math.sqrt(3) * 1e300) - 1) < 1e-15,
          f"--project of 1e300·Rx(90°): {o}")
o = convert_json("--from", "quat-wxyz", "--to", "quat-wxyz", "--normalize", 3e-320, 0, 0, 3e-320)
if o:
    check(max_diff(o["quat-wxyz"], [h, 0, 0, h]) < 2e-16, f"--normalize of a subnormal quaternion: {o}")

# ---- 9. help, version and the human table --------------------------------------------------

rc, out, err = run("--help")
check(rc == 0 and "Examples:" in out and "rotkit convert --from" in out and "convert" in out, f"rotkit --help: {out!r}")
rc, out, err = run("convert", "--help")
check(rc == 0 and "Examples:" in out and out.count("rotkit convert --from") >= 5, "rotkit convert --help lacks examples")
for needle in ("--from", "--to", "--deg", "--json", "--project", "--normalize", "--gimbal-policy", "quat-wxyz", "quat-xyzw",
               "rotvec", "axis-angle", "mrp", "gibbs", "euler-SEQ", "rpy", "all", "Exit codes"):
    check(needle in out, f"rotkit convert --help does not mention {needle}")
rc, out, err = run("--version")
check(rc == 0 and re.fullmatch(r"rotkit \d+\.\d+\.\d+\n", out) is not None, f"--version: {out!r}")

rc, out, err = run("convert", "--from", "euler-ZYX", "--to", "matrix,quat-wxyz,rotvec,axis-angle,euler-ZYX,rpy", "--deg",
                   30, 45, 60)
check(rc == 0 and err == "", f"human table: rc {rc} {err!r}")
o = convert_json("--from", "euler-ZYX", "--to", "matrix,quat-wxyz,rotvec,axis-angle", "--deg", 30, 45, 60)
if rc == 0 and o:
    lines = out.splitlines()
    i = lines.index("matrix (R_AB, row-major)")
    rows = [[float(t) for t in lines[i + k].split()] for k in (1, 2, 3)]
    check(sum(rows, []) == o["matrix"], f"human matrix rows {rows} differ from JSON {o['matrix']}")
    # columns aligned on the decimal point
    dots = {tuple(m.start() for m in re.finditer(r"\.", l)) for l in lines[i + 1:i + 4] if "e" not in l}
    check(len(dots) == 1, f"matrix columns not aligned on the decimal point: {lines[i + 1:i + 4]}")
    for title in ("quat-wxyz (w, x, y, z", "rotvec (x, y, z; length = angle in deg)", "axis-angle",
                  "euler-ZYX (intrinsic Z-Y-X, deg)", "rpy (roll, pitch, yaw in deg"):
        check(any(l.startswith(title) for l in lines), f"human table lacks the block {title!r}")
    check(re.search(r"angle \(deg\)\s+69\.3558", out) is not None, "human axis-angle angle in degrees")
    check(re.search(r"angles\s+30\.000000000000004\s+45\s+60\.00000000000001", out) is not None, f"human Euler angles: {out}")
    check("alternate" in out and re.search(r"gimbal lock\s+no", out), "human Euler block lacks alternate / lock flag")
rc, out, err = run("convert", "--from", "euler-ZYX", "--to", "rotvec,euler-ZYX", 0.1, 0.2, 0.3)
check(rc == 0 and "rad" in out and "deg" not in out, f"radians labelled: {out!r}")

# ---- 10. mrp and gibbs (CONVENTIONS §5) ----------------------------------------------------

# A quarter turn about z: p = tan(22.5°) z, g = tan(45°) z = z (closed forms).
o = convert_json("--from", "rotvec", "--to", "mrp,gibbs", 0, 0, math.pi / 2)
if o:
    check(max_diff(o["mrp"], [0, 0, math.tan(math.pi / 8)]) < 1e-16, f"mrp of 90° about z: {o['mrp']}")
    check(max_diff(o["gibbs"], [0, 0, 1]) < 3e-16, f"gibbs of 90° about z: {o['gibbs']}")
    check(o["__keys__"] == ["mrp", "gibbs"], f"keys {o['__keys__']}")
# Input: any mrp (|p| = 3 is the shadow of -p/9: output |p| <= 1), any gibbs; --deg changes nothing.
o = convert_json("--from", "mrp", "--to", "mrp,matrix", 0, 3, 0)
if o:
    check(max_diff(o["mrp"], [0, -1 / 3, 0]) < 1e-16, f"mrp shadow switch: {o['mrp']}")
    check(max_diff(o["matrix"], flat(mrp_matrix([0, 3, 0]))) < 1e-15, f"mrp [0, 3, 0] matrix {o['matrix']}")
o1 = convert_json("--from", "gibbs", "--to", "gibbs,mrp", 0.1, -0.2, 0.3)
o2 = convert_json("--from", "gibbs", "--to", "gibbs,mrp", "--deg", 0.1, -0.2, 0.3)
if o1 and o2:
    check(o1["gibbs"] == o2["gibbs"] and o1["mrp"] == o2["mrp"], f"--deg changed mrp/gibbs: {o1} {o2}")
    check(max_diff(o1["gibbs"], [0.1, -0.2, 0.3]) < 1e-16, f"gibbs round trip {o1['gibbs']}")
# 180°: the mrp has |p| = 1; gibbs is refused when named, undefined (null) within 'all'.
o = convert_json("--from", "quat-wxyz", "--to", "mrp", 0, 0, 0.6, 0.8)
if o:
    check(o["mrp"] == [0, 0.6, 0.8], f"mrp of a half turn: {o['mrp']}")
rc, out, err = run("convert", "--from", "quat-wxyz", "--to", "gibbs", 0, 0, 0.6, 0.8)
check(rc == 3 and "rotkit: error:" in err and "infinite at θ = π" in err and "π − 0 rad" in err,
      f"gibbs of a half turn: rc {rc}, {err!r}")
o = convert_json("--from", "quat-wxyz", "--to", "all", 0, 0, 0.6, 0.8)
if o:
    check(o["gibbs"] is None and o["__keys__"] == ALL_KEYS, f"--to all of a half turn: gibbs {o.get('gibbs')!r}")
    check(max_diff(flat(mrp_matrix(o["mrp"])), o["matrix"]) < 1e-15, "--to all of a half turn: mrp")
rc, out, err = run("convert", "--from", "quat-wxyz", "--to", "all", 0, 0, 0.6, 0.8)
check(rc == 0 and re.search(r"gibbs .*\n\s+undefined: the rotation angle is π − 0 rad", out) is not None,
      f"human table of a half turn: {out[:2000]!r}")
rc, out, err = run("convert", "--from", "mrp", "--to", "gibbs", 0, "nan", 0)
check(rc == 3 and "value 2 'nan' is not finite" in err, f"mrp NaN: rc {rc}, {err!r}")
rc, out, err = run("convert", "--from", "gibbs", "--to", "mrp", 1, 2)
check(rc == 2 and "--from gibbs needs 3 values, got 2 (expected x y z)" in err, f"gibbs count: rc {rc}, {err!r}")
rc, out, err = run("convert", "--from", "mrp", "--to", "mrp", "--normalize", 1, 2, 3)
check(rc == 2 and "--normalize applies to quaternion and axis-angle input only" in err, f"mrp --normalize: {err!r}")

finish()
