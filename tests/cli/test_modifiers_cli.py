#!/usr/bin/env python3
"""End-to-end tests of the input modifiers of `rotkit convert` and `rotkit batch`
(docs/CONVENTIONS.md §5b): --inverse, --angles-by-axis and the formats quat-wxyz-jpl /
quat-xyzw-jpl.

Usage: python3 tests/cli/test_modifiers_cli.py path/to/rotkit

Standard library only. Expected values come from the closed forms (closed_forms.py: §1 axis
rotations, §2 Euler products; the JPL matrix C(q) = (2q4² − 1)I − 2q4[q×] + 2qqᵀ of §5b written
out here), and `rotkit batch` is compared with `rotkit convert` row by row (one engine).
"""

import json
import math
import os
import random
import tempfile

from closed_forms import euler_matrix, flat, max_diff, transpose

from harness import check, finish, run

TMP = tempfile.mkdtemp(prefix="rotkit-modifiers-test-")
TAIT_BRYAN = ["XYZ", "YZX", "ZXY", "XZY", "ZYX", "YXZ", "xyz", "yzx", "zxy", "xzy", "zyx", "yxz"]
PROPER = ["ZXZ", "XYX", "YZY", "ZYZ", "XZX", "YXY", "zxz", "xyx", "yzy", "zyz", "xzx", "yxy"]


def convert_json(*args):
    code, out, err = run("convert", "--json", *args)
    check(code == 0, f"convert {args}: exit {code}, {err}")
    return json.loads(out) if code == 0 else None


def hamilton_matrix(w, x, y, z):  # CONVENTIONS §4
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def jpl_matrix(q1, q2, q3, q4):  # CONVENTIONS §5b, written out
    v = [q1, q2, q3]
    cross = [[0, -q3, q2], [q3, 0, -q1], [-q2, q1, 0]]
    return [[(2 * q4 * q4 - 1) * (i == j) - 2 * q4 * cross[i][j] + 2 * v[i] * v[j] for j in range(3)]
            for i in range(3)]


def random_quat(rng):
    while True:
        q = [rng.uniform(-1, 1) for _ in range(4)]
        n = math.sqrt(sum(c * c for c in q))
        if 0.1 < n <= 1:
            return [c / n for c in q]


rng = random.Random(5)

# ---- --angles-by-axis: every Tait-Bryan sequence, against the closed form ------------------
for seq in TAIT_BRYAN:
    about = [rng.uniform(-170, 170), rng.uniform(-80, 80), rng.uniform(-170, 170)]  # about x, y, z (deg)
    written = [about["xyz".index(c.lower())] for c in seq]
    expected = flat(euler_matrix(seq, [math.radians(a) for a in written]))
    j = convert_json("--from", f"euler-{seq}", "--deg", "--angles-by-axis", "--to", "matrix", "--", *about)
    check(j is not None and max_diff(j["matrix"], expected) < 1e-14,
          f"--angles-by-axis euler-{seq}: {j and j['matrix']} vs {expected}")
    # the same rotation as the angles given in the written order
    k = convert_json("--from", f"euler-{seq}", "--deg", "--to", "matrix", "--", *written)
    check(j is not None and k is not None and j["matrix"] == k["matrix"], f"--angles-by-axis euler-{seq} = written order")


# refused with a usage error (exit 2) and a clear message: proper Euler, other formats
for seq in PROPER:
    code, out, err = run("convert", "--from", f"euler-{seq}", "--angles-by-axis", "--to", "matrix", "0.1", "0.2", "0.3")
    check(code == 2 and out == "" and "--angles-by-axis applies to Tait–Bryan sequences only" in err
          and f"euler-{seq} is a proper-Euler sequence (it repeats an axis)" in err,
          f"--angles-by-axis euler-{seq}: {code} {err}")
for fmt, vals in [("matrix", [1, 0, 0, 0, 1, 0, 0, 0, 1]), ("quat-wxyz", [1, 0, 0, 0]), ("rotvec", [0, 0, 0]),
                  ("axis-angle", [1, 0, 0, 0]), ("mrp", [0, 0, 0]), ("quat-xyzw-jpl", [0, 0, 0, 1]),
                  ("rpy", [0, 0, 0])]:
    code, out, err = run("convert", "--from", fmt, "--angles-by-axis", "--to", "matrix", *vals)
    check(code == 2 and out == "" and "--angles-by-axis applies to euler-SEQ input only" in err
          and f"not to {fmt}" in err, f"--angles-by-axis {fmt}: {code} {err}")
code, out, err = run("convert", "--from", "rpy", "--angles-by-axis", "--to", "matrix", "0", "0", "0")
check("rpy is stored by axis already" in err, f"--angles-by-axis rpy says why: {err}")

# ---- --inverse: R_BA read as R_AB, in every input format ------------------------------------
R = euler_matrix("ZYX", [0.3, -0.4, 1.1])
inputs = convert_json("--from", "matrix", "--to", "all,quat-wxyz-jpl,quat-xyzw-jpl", *flat(R))
for fmt in ["matrix", "quat-wxyz", "quat-xyzw", "rotvec", "axis-angle", "mrp", "gibbs", "rpy", "euler-zxz",
            "euler-YXZ", "quat-wxyz-jpl", "quat-xyzw-jpl"]:
    v = inputs[fmt]["angles"] if fmt.startswith("euler") else inputs[fmt]
    j = convert_json("--from", fmt, "--inverse", "--to", "matrix", "--", *v)
    check(j is not None and max_diff(j["matrix"], flat(transpose(R))) < 1e-14, f"--inverse {fmt}: {j}")
# a column-major matrix (read row-major it is R_BA)
column_major = [R[i][j] for j in range(3) for i in range(3)]
j = convert_json("--from", "matrix", "--inverse", "--to", "matrix", *column_major)
check(j is not None and j["matrix"] == flat(R), "--inverse of a column-major matrix is the matrix")
# left-handed engines: euler-ZYX(−a, −b, −c) = inverse of euler-zyx(a, b, c) (CONVENTIONS §5b)
a = convert_json("--from", "euler-ZYX", "--to", "matrix", "--", -0.3, -0.2, -0.1)
b = convert_json("--from", "euler-zyx", "--inverse", "--to", "matrix", 0.3, 0.2, 0.1)
check(a is not None and b is not None and max_diff(a["matrix"], b["matrix"]) < 1e-15, "clockwise angles = --inverse")

# ---- JPL quaternions: the transpose of the Hamilton matrix of the same numbers --------------
for _ in range(20):
    w, x, y, z = random_quat(rng)
    j = convert_json("--from", "quat-xyzw-jpl", "--to", "matrix", "--", x, y, z, w)
    check(j is not None and max_diff(j["matrix"], flat(jpl_matrix(x, y, z, w))) < 1e-14, "quat-xyzw-jpl: C(q)")
    check(j is not None and max_diff(j["matrix"], flat(transpose(hamilton_matrix(w, x, y, z)))) < 1e-14,
          "quat-xyzw-jpl: R_H(q)ᵀ")
    k = convert_json("--from", "quat-wxyz-jpl", "--to", "matrix", "--", w, x, y, z)
    check(j == k, "quat-wxyz-jpl = quat-xyzw-jpl in the other order")
    h = convert_json("--from", "quat-xyzw", "--inverse", "--to", "matrix", "--", x, y, z, w)
    check(h == j, "quat-xyzw-jpl = quat-xyzw --inverse, bit for bit")
    # written: the JPL numbers of the rotation, canonical (w >= 0); read back, the same rotation
    out = convert_json("--from", "quat-xyzw", "--to", "quat-xyzw-jpl,quat-wxyz-jpl", "--", x, y, z, w)
    q1, q2, q3, q4 = out["quat-xyzw-jpl"]
    check(q4 >= 0 and out["quat-wxyz-jpl"] == [q4, q1, q2, q3], f"--to quat-xyzw-jpl canonical: {out}")
    check(max_diff(flat(jpl_matrix(q1, q2, q3, q4)), flat(hamilton_matrix(w, x, y, z))) < 1e-14,
          "--to quat-xyzw-jpl: C(written) = the rotation")

# the JPL formats are checked as quaternions: non-unit refused, --normalize applies
code, out, err = run("convert", "--from", "quat-xyzw-jpl", "--to", "matrix", "0", "0", "0", "2")
check(code == 3 and "not of unit norm" in err and "--normalize" in err, f"non-unit JPL: {code} {err}")
code, out, err = run("convert", "--from", "quat-xyzw-jpl", "--normalize", "--to", "quat-xyzw", "0", "0", "0", "2")
check(code == 0 and "--normalize divided the quaternion by its norm 2" in err, f"--normalize JPL: {code} {err}")
# --to all is unchanged (no JPL formats in it); the help and the format list name them
j = convert_json("--from", "quat-wxyz", "--to", "all", "1", "0", "0", "0")
check(not any("jpl" in key for key in j), "--to all has no JPL formats")
code, out, err = run("convert", "--from", "quaternion", "--to", "matrix", "1", "0", "0", "0")
check(code == 2 and "quat-wxyz-jpl, quat-xyzw-jpl" in err, f"unknown format lists the JPL formats: {err}")
for sub in ("convert", "batch"):
    code, out, err = run(sub, "--help")
    check(code == 0 and "--inverse" in out and "--angles-by-axis" in out and "quat-xyzw-jpl" in out
          and "Reading other programs' conventions" in out, f"{sub} --help names the modifiers")

# ---- rotkit batch: the same readings, row by row --------------------------------------------
rows = [[rng.uniform(-170, 170), rng.uniform(-80, 80), rng.uniform(-170, 170)] for _ in range(40)]
src = os.path.join(TMP, "angles.csv")
with open(src, "w") as f:
    f.write("t,ax,ay,az\n" + "".join(f"{i},{a},{b},{c}\n" for i, (a, b, c) in enumerate(rows)))
for seq, extra in [("YXZ", ["--angles-by-axis"]), ("zxy", ["--angles-by-axis", "--inverse"]), ("XZY", ["--inverse"])]:
    code, out, err = run("batch", "--from", f"euler-{seq}", "--deg", *extra, "--to", "matrix,quat-xyzw-jpl",
                         "--columns", "ax,ay,az", "--keep", "t", src)
    check(code == 0, f"batch euler-{seq} {extra}: {code} {err}")
    lines = out.split("\n")
    check(lines[0] == "t,r11,r12,r13,r21,r22,r23,r31,r32,r33,qx,qy,qz,qw", f"batch header: {lines[0]}")
    for i, r in enumerate(rows):
        got = [float(v) for v in lines[1 + i].split(",")[1:]]
        c = convert_json("--from", f"euler-{seq}", "--deg", *extra, "--to", "matrix,quat-xyzw-jpl", "--", *r)
        check(got == c["matrix"] + c["quat-xyzw-jpl"], f"batch = convert, euler-{seq} {extra} row {i}")
        written = [r["xyz".index(ch.lower())] for ch in seq] if "--angles-by-axis" in extra else r
        M = euler_matrix(seq, [math.radians(a) for a in written])
        if "--inverse" in extra:
            M = transpose(M)
        check(max_diff(got[:9], flat(M)) < 1e-14, f"batch euler-{seq} {extra} row {i}: closed form")
# a usage error before anything is written
dst = os.path.join(TMP, "never.csv")
code, out, err = run("batch", "--from", "euler-zxz", "--angles-by-axis", "--to", "matrix", "-o", dst, src)
check(code == 2 and "--angles-by-axis applies to Tait–Bryan sequences only" in err and not os.path.exists(dst),
      f"batch --angles-by-axis euler-zxz: {code} {err}")

finish()
