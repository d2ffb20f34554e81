#!/usr/bin/env python3
"""End-to-end tests of `rotkit rates` (Euler rates <-> angular velocity), driven as a user would.

Usage: python3 tests/cli/test_rates.py path/to/rotkit

Standard library only. Expected values are computed here, independently of rotkit: the
lecture's intrinsic ZYX closed forms (docs/CONVENTIONS.md §3) and, for all 24 sequences, the
angular velocity recovered from central finite differences of the rotation matrix R(Θ + Θ̇ t)
built from the axis rotations of CONVENTIONS §1-2. Prints every failed check and exits non-zero
if there was any.
"""

import json
import math
import random
import re

from closed_forms import euler_matrix as euler_R, matmul as mul, matvec as mv, transpose as tr

import harness
from harness import check, finish, no_constant


def run(*args):
    return harness.run("rates", *args)


def shortest_ok(text):
    """True if the decimal `text` reads back to a double that no shorter decimal represents."""
    v = float(text)
    mant = re.sub(r"[eE].*$", "", text).lstrip("-").replace(".", "").lstrip("0") or "0"
    n = len(mant.rstrip("0")) or 1
    return n == 1 or float("%.*e" % (n - 2, v)) != v


def rates_json(*args):
    """Runs with --json, checks exit 0 and JSON shape, returns the object."""
    rc, out, err = run("--json", *args)
    if not check(rc == 0, f"rates {args}: exit {rc}, stderr {err.strip()}"):
        return None
    try:
        obj = json.loads(out, parse_constant=no_constant)
    except ValueError as e:
        check(False, f"rates {args}: invalid JSON {out!r}: {e}")
        return None
    for tok in re.findall(r"-?\d[\d.eE+-]*", out):
        check(shortest_ok(tok), f"rates {args}: number {tok} is not in shortest round-trip form")
    return obj


# ---- independent math (CONVENTIONS §1-2) ------------------------------------------------------

def fd_omega(seq, a, rates, h=1e-5):
    """ω_B and ω_A from central differences of R(Θ + Θ̇ t) at t = 0."""
    Rp = euler_R(seq, [x + h * r for x, r in zip(a, rates)])
    Rm = euler_R(seq, [x - h * r for x, r in zip(a, rates)])
    Rd = [[(Rp[i][j] - Rm[i][j]) / (2 * h) for j in range(3)] for i in range(3)]
    R = euler_R(seq, a)
    SB, SA = mul(tr(R), Rd), mul(Rd, tr(R))
    vee = lambda S: [(S[2][1] - S[1][2]) / 2, (S[0][2] - S[2][0]) / 2, (S[1][0] - S[0][1]) / 2]
    return vee(SB), vee(SA), R


def close(a, b, tol):
    return all(abs(x - y) <= tol * max(1.0, abs(y)) for x, y in zip(a, b))


SEQS = [p + q + r for p in "xyz" for q in "xyz" for r in "xyz" if p != q and q != r]
SEQS = [s.upper() for s in SEQS] + SEQS
assert len(SEQS) == 24

rng = random.Random(20261212)


def random_angles(seq, margin=0.1):
    proper = seq[0].lower() == seq[2].lower()
    mid = rng.uniform(margin, math.pi - margin) if proper else rng.uniform(-math.pi / 2 + margin, math.pi / 2 - margin)
    return [rng.uniform(-math.pi, math.pi), mid, rng.uniform(-math.pi, math.pi)]


# ---- ZYX: the lecture's closed forms ------------------------------------------------------------

for _ in range(10):
    psi, th, phi = random_angles("ZYX")
    dpsi, dth, dphi = (rng.uniform(-2, 2) for _ in range(3))
    obj = rates_json("--seq", "ZYX", "--angles", psi, th, phi, "--rates", dpsi, dth, dphi)
    if obj is None:
        continue
    check(list(obj.keys()) == ["omega_body", "omega_fixed"], f"--rates JSON keys {list(obj.keys())}")
    wB = [dphi - dpsi * math.sin(th),
          dpsi * math.cos(th) * math.sin(phi) + dth * math.cos(phi),
          dpsi * math.cos(th) * math.cos(phi) - dth * math.sin(phi)]
    check(close(obj["omega_body"], wB, 1e-13), f"ZYX ω_B {obj['omega_body']} vs lecture {wB}")
    wA = mv(euler_R("ZYX", [psi, th, phi]), wB)
    check(close(obj["omega_fixed"], wA, 1e-13), f"ZYX ω_A {obj['omega_fixed']} vs R ω_B {wA}")
    # Inverse, lecture formulas.
    w = [rng.uniform(-2, 2) for _ in range(3)]
    obj = rates_json("--seq", "ZYX", "--angles", psi, th, phi, "--omega-body", *w)
    if obj is None:
        continue
    check(list(obj.keys()) == ["rates"], f"--omega-body JSON keys {list(obj.keys())}")
    expect = [(w[1] * math.sin(phi) + w[2] * math.cos(phi)) / math.cos(th),
              w[1] * math.cos(phi) - w[2] * math.sin(phi),
              w[0] + w[1] * math.sin(phi) * math.tan(th) + w[2] * math.cos(phi) * math.tan(th)]
    check(close(obj["rates"], expect, 1e-12), f"ZYX rates {obj['rates']} vs lecture {expect}")

# ---- all 24 sequences against finite differences, both directions --------------------------------

for seq in SEQS:
    a = random_angles(seq)
    r = [rng.uniform(-1.5, 1.5) for _ in range(3)]
    wB_fd, wA_fd, R = fd_omega(seq, a, r)
    obj = rates_json("--seq", seq, "--angles", *a, "--rates", *r)
    if obj is None:
        continue
    check(close(obj["omega_body"], wB_fd, 1e-8), f"{seq}: ω_B {obj['omega_body']} vs finite differences {wB_fd}")
    check(close(obj["omega_fixed"], wA_fd, 1e-8), f"{seq}: ω_A {obj['omega_fixed']} vs finite differences {wA_fd}")
    for flag, w in (("--omega-body", obj["omega_body"]), ("--omega-fixed", obj["omega_fixed"])):
        back = rates_json("--seq", seq, "--angles", *a, flag, *w)
        if back is not None:
            check(close(back["rates"], r, 1e-11), f"{seq} {flag}: rates {back['rates']} vs original {r}")

# ---- degrees --------------------------------------------------------------------------------------

obj_deg = rates_json("--seq", "zxz", "--angles", 30, 40, -50, "--deg", "--omega-fixed", 10, -20, 30)
obj_rad = rates_json("--seq", "zxz", "--angles", *[math.radians(x) for x in (30, 40, -50)],
                     "--omega-fixed", *[math.radians(x) for x in (10, -20, 30)])
if obj_deg and obj_rad:
    check(close(obj_deg["rates"], [math.degrees(x) for x in obj_rad["rates"]], 1e-13),
          f"--deg: rates in deg/s {obj_deg['rates']} vs rad/s {obj_rad['rates']}")

# ---- text output ----------------------------------------------------------------------------------

rc, out, err = run("--seq", "ZYX", "--angles", 0, 0, 0, "--omega-body", 1, 2, 3)
check(rc == 0 and re.search(r"rates \(ZYX, rad/s.*\): 3 2 1\s*$", out) is not None,
      f"text output at Θ = 0 (ψ̇, θ̇, φ̇) = (ωz, ωy, ωx): rc {rc}, out {out!r}")
rc, out, err = run("--seq", "ZYX", "--angles", 0, 0, 0, "--rates", 1, 2, 3)
check(rc == 0 and "omega_body" in out and "omega_fixed" in out, f"text output for --rates: {out!r}")

# ---- the singularity ------------------------------------------------------------------------------

for seq, mid in (("ZYX", 90), ("ZYX", -90), ("xyz", 90), ("ZXZ", 0), ("zyz", 180)):
    for flag in ("--omega-body", "--omega-fixed"):
        for extra in ((), ("--json",)):
            rc, out, err = run("--seq", seq, "--angles", 10, mid, 20, "--deg", flag, 1, 2, 3, *extra)
            check(rc == 3, f"{seq} middle {mid}° {flag} {extra}: exit {rc}, expected 3")
            check(out == "", f"{seq} middle {mid}°: nothing on stdout at the singularity, got {out!r}")
            check("gimbal lock" in err and "tolerance" in err and "rotkit: error:" in err,
                  f"{seq} middle {mid}°: clear message, got {err.strip()!r}")
    # The forward map is fine at the lock.
    obj = rates_json("--seq", seq, "--angles", 10, mid, 20, "--deg", "--rates", 1, 2, 3)
    check(obj is not None, f"{seq} middle {mid}°: --rates works at gimbal lock")

rc, out, err = run("--seq", "ZYX", "--angles", 0, 89.9, 0, "--deg", "--omega-body", 0, 0, 1)
check(rc == 0, f"89.9° is outside the default tolerance: exit {rc} {err}")
rc, out, err = run("--seq", "ZYX", "--angles", 0, 89.9, 0, "--deg", "--omega-body", 0, 0, 1, "--tolerance", 0.01)
check(rc == 3 and "0.01" in err, f"--tolerance 0.01 refuses 89.9° (0.0017 rad from the lock): exit {rc} {err.strip()}")

# ---- bad input ------------------------------------------------------------------------------------

cases = [
    (("--seq", "ZYZX", "--angles", 0, 0, 0, "--omega-body", 1, 2, 3), 2, "ZYZX"),
    (("--seq", "ZyX", "--angles", 0, 0, 0, "--omega-body", 1, 2, 3), 2, "mixes"),
    (("--seq", "ZYX", "--angles", 0, 0, 0), 2, "exactly one"),
    (("--seq", "ZYX", "--angles", 0, 0, 0, "--omega-body", 1, 2, 3, "--rates", 1, 2, 3), 2, "exactly one"),
    (("--seq", "ZYX", "--angles", 0, 0, "--omega-body", 1, 2, 3), 2, ""),
    (("--seq", "ZYX", "--angles", 0, "x", 0, "--omega-body", 1, 2, 3), 2, "not a number"),
    (("--seq", "ZYX", "--angles", 0, 0, 0, "--omega-body", 1, "nan", 3), 3, "not finite"),
    (("--seq", "ZYX", "--angles", 0, 0, 0, "--omega-fixed", 1, 2, "1e999"), 3, "too large"),
    (("--seq", "ZYX", "--angles", 0, 0, 0, "--omega-body", 1, 2, 3, "--tolerance", -1), 3, "negative"),
    (("--angles", 0, 0, 0, "--omega-body", 1, 2, 3), 2, "seq"),
]
for args, code, needle in cases:
    rc, out, err = run(*args)
    check(rc == code, f"{args}: exit {rc}, expected {code} ({err.strip()})")
    check(needle in err, f"{args}: message should mention {needle!r}: {err.strip()!r}")
    check(out == "", f"{args}: nothing on stdout on error, got {out!r}")

# Negative numbers with or without '--' style.
obj = rates_json("--seq", "ZYX", "--angles", "-0.5", "-.25", "0.1", "--omega-body", "-1", "-2", "-3")
check(obj is not None, "negative values are accepted")

finish()
