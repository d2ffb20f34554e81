#!/usr/bin/env python3
"""End-to-end tests of `rotkit batch`, driven as a user would.

Usage: python3 tests/cli/test_batch_cli.py path/to/rotkit

Standard library only (scipy, where /usr/bin/python3 has it, adds a cross-check). Expected
values come from the closed forms of docs/CONVENTIONS.md (§1 axis rotations, §2 Euler
sequences, §4 quaternions and their canonical sign, §5 rotation vectors, §5a arrays, §6 bad
input), from `rotkit convert` for the same row (one conversion engine, the same messages),
and from the input itself for round trips and kept columns. Prints every failed check and
exits non-zero if there was any.
"""

import glob
import json
import math
import os
import pty
import random
import re
import select
import shutil
import subprocess
import tempfile

from closed_forms import Rx, Rz, euler_matrix, flat, max_diff

from harness import ROTKIT_CMD, check, failures, finish, run

TMP = tempfile.mkdtemp(prefix="rotkit-batch-test-")


def batch(*args, stdin=None):
    return run("batch", *args, stdin=stdin)


def path(name):
    return os.path.join(TMP, name)


def write(name, text):
    with open(path(name), "w", newline="") as f:
        f.write(text)
    return path(name)


def read(name):
    with open(path(name), newline="") as f:
        return f.read()


def rows_of(text, delimiter=","):
    lines = text.split("\n")
    check(lines[-1] == "", f"output ends with a line end: {text[-40:]!r}")
    return [line.split(delimiter) for line in lines[:-1]]


def nums(row):
    return [float(x) for x in row]


def ulp_close(a, b, ulps=4, abs_tol=4e-16):
    return all(abs(x - y) <= max(abs_tol, ulps * math.ulp(max(abs(x), abs(y)))) for x, y in zip(a, b))


def random_unit_quats(n, seed):
    rng = random.Random(seed)
    out = []
    for _ in range(n):
        q = [rng.gauss(0, 1) for _ in range(4)]
        s = math.sqrt(sum(v * v for v in q))
        out.append([v / s for v in q])
    return out


def quat_matrix(w, x, y, z):
    """CONVENTIONS §4."""
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def canonical(q):
    """CONVENTIONS §4: w >= 0, at w = 0 the first non-zero of x, y, z positive."""
    for c in q:
        if c != 0:
            return list(q) if c > 0 else [-v for v in q]
    return list(q)


# ---- 1. closed forms, names, kept columns -----------------------------------------------

# A timestamp column written in ways that a number parser would rewrite (trailing zeros, +,
# exponent, -0, quoted text with the delimiter), then quaternions (x y z w, CONVENTIONS §4).
stamps = ["0.10", "+1e-3", "-0", "2.50000000000000000001", '"a,b ""c"""', "007", " 3 ", "1E+2"]
angles_deg = [(30, 45, 60), (-170, 10, 5), (90, 89, -90), (0, 0, 0), (179, -45, 120), (10, 90, 20),
              (-35, -90, 40), (1e-9, 2e-9, -3e-9)]
rows = []
for t, a in zip(stamps, angles_deg):
    R = euler_matrix("ZYX", [math.radians(v) for v in a])
    # quaternion of R by the closed form of a ZYX product (CONVENTIONS §2, §4)
    h = [math.radians(v) / 2 for v in a]
    qz = (math.cos(h[0]), 0, 0, math.sin(h[0]))
    qy = (math.cos(h[1]), 0, math.sin(h[1]), 0)
    qx = (math.cos(h[2]), math.sin(h[2]), 0, 0)

    def mul(p, q):
        return (p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3], p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2],
                p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1], p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0])
    w, x, y, z = mul(mul(qz, qy), qx)
    rows.append((t, (x, y, z, w), a, R))
src = "time,qx,qy,qz,qw,extra\n" + "".join(f"{t},{x!r},{y!r},{z!r},{w!r},junk\n" for t, (x, y, z, w), _, _ in rows)
f_quat = write("quat.csv", src)
rc, out, err = batch("--from", "quat-xyzw", "--to", "euler-ZYX,matrix", "--deg", "--columns", "qx,qy,qz,qw",
                     "--keep", "time", f_quat)
check(rc == 0 and err == "", f"quat -> euler-ZYX,matrix: exit {rc}, stderr {err!r}")
got = rows_of(out)
check(got[0] == ["time", "ZYX_1_deg", "ZYX_2_deg", "ZYX_3_deg", "gimbal_lock",
                 "r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"],
      f"output header (documented scheme): {got[0]}")
check(len(got) == 1 + len(rows), f"one output row per input row: {len(got) - 1} for {len(rows)}")
for (t, q, a, R), g in zip(rows, got[1:]):
    # kept columns byte for byte (quoted fields with the delimiter included): split naively
    # is wrong for the quoted one, so compare the line start instead.
    line = out.split("\n")[1 + rows.index((t, q, a, R))]
    check(line.startswith(t + ","), f"kept column byte-identical: {t!r} -> {line[:len(t) + 1]!r}")
    tail = line[len(t) + 1:].split(",")
    e = nums(tail[0:3])
    lock = tail[3]
    M = nums(tail[4:13])
    if abs(abs(a[1]) - 90) > 1e-6:
        check(lock == "0" and max_diff(e, a) < 1e-9, f"ZYX angles of {a}: {e} (CONVENTIONS §2), lock {lock}")
    else:
        # gimbal lock: the default policy zero-first sets the first angle to 0 (CONVENTIONS §2)
        check(lock == "1" and e[0] == 0, f"gimbal lock at {a}: angles {e}, lock {lock}")
        Re = euler_matrix("ZYX", [math.radians(v) for v in e])
        check(max_diff(flat(Re), flat(R)) < 1e-12, f"gimbal-lock angles {e} reproduce R of {a}")
    check(max_diff(M, flat(R)) < 1e-15, f"matrix of {a} (CONVENTIONS §1-§2): {M}")

# --gimbal-policy zero-third: the third angle is 0 at lock, the rotation the same
rc, out, err = batch("--from", "quat-xyzw", "--to", "euler-ZYX", "--deg", "--columns", "2,3,4,5",
                     "--gimbal-policy", "zero-third", f_quat)
for (t, q, a, R), g in zip(rows, rows_of(out)[1:]):
    e = nums(g[0:3])
    if abs(abs(a[1]) - 90) <= 1e-6:
        check(g[3] == "1" and e[2] == 0, f"zero-third at {a}: {e}")
        check(max_diff(flat(euler_matrix("ZYX", [math.radians(v) for v in e])), flat(R)) < 1e-12,
              f"zero-third angles {e} reproduce R of {a}")

# every --to format of convert, each row against `rotkit convert --json` for it (one engine:
# the batch engine's SIMD kernels may round the last bit differently, so within 4 ulp)
fmt_list = "matrix,quat-wxyz,quat-xyzw,rotvec,axis-angle,euler-ZYX,euler-zxz,euler-YXY,rpy"
rc, out, err = batch("--from", "quat-xyzw", "--to", fmt_list, "--columns", "2,3,4,5", f_quat)
got = rows_of(out)
check(got[0][:9] == ["r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"]
      and got[0][9:17] == ["quat-wxyz.qw", "quat-wxyz.qx", "quat-wxyz.qy", "quat-wxyz.qz",
                           "quat-xyzw.qx", "quat-xyzw.qy", "quat-xyzw.qz", "quat-xyzw.qw"]
      and got[0][17:24] == ["rx_rad", "ry_rad", "rz_rad", "ax", "ay", "az", "angle_rad"]
      and got[0][24:28] == ["ZYX_1_rad", "ZYX_2_rad", "ZYX_3_rad", "euler-ZYX.gimbal_lock"]
      and got[0][-4:] == ["roll_rad", "pitch_rad", "yaw_rad", "rpy.gimbal_lock"],
      f"names: duplicates prefixed by their format: {got[0]}")

for (t, q, a, R), g in zip(rows[:4], got[1:5]):
    rc2, o2, e2 = run("convert", "--json", "--from", "quat-xyzw", "--to", fmt_list, "--", *[repr(v) for v in q])
    ref = json.loads(o2)
    exp = []
    for name in fmt_list.split(","):
        v = ref[name]
        if isinstance(v, dict):
            exp += v["angles"] + [1.0 if v["gimbal_lock"] else 0.0]
        else:
            exp += v + ([math.nan] if name == "rpy" else [])
    gv = nums(g)
    check(len(gv) == len(exp) and ulp_close([x for x, y in zip(gv, exp) if y == y], [y for y in exp if y == y]),
          f"batch row = convert's values for {q}: {gv} vs {exp}")

# every --from format of convert, `--to all`, against convert for the same rows (radians and
# degrees): the same formats, the same meaning
def convert_values(fmt_in, values, to, deg):
    rc, o, e = run("convert", "--json", "--from", fmt_in, "--to", to, *(["--deg"] if deg else []), "--",
                   *[repr(v) for v in values])
    return json.loads(o) if rc == 0 else None


for fmt_in in ["matrix", "quat-wxyz", "quat-xyzw", "rotvec", "axis-angle", "euler-ZYX", "euler-zxz", "rpy"]:
    deg = fmt_in in ("rotvec", "euler-zxz", "rpy")
    ins = []
    for q in random_unit_quats(2, sum(map(ord, fmt_in))):
        v = convert_values("quat-xyzw", q, fmt_in, deg)[fmt_in]
        ins.append(v["angles"] if isinstance(v, dict) else v)
    rc, out, err = batch("--from", fmt_in, "--to", "all", *(["--deg"] if deg else []), "--no-header",
                         stdin="".join(",".join(repr(float(x)) for x in r) + "\n" for r in ins))
    got = rows_of(out)
    check(rc == 0 and len(got) == len(ins), f"--from {fmt_in} --to all: exit {rc} {err}")
    for r, g in zip(ins, got):
        ref = convert_values(fmt_in, r, "all", deg)
        exp = []
        for name, v in ref.items():
            if isinstance(v, dict):
                exp += v["angles"] + [1.0 if v["gimbal_lock"] else 0.0]
            else:
                exp += v + ([math.nan] if name == "rpy" else [])
        gv = nums(g)
        keep = [i for i, y in enumerate(exp) if y == y]
        # the batch engine's SIMD kernels and the scalar API each round to ~1 ulp of the exact
        # result in radians: they may differ by a few ulp of π (docs/accuracy.md)
        tol = 4 * math.ulp(math.pi) * (180 / math.pi if deg else 1)
        check(len(gv) == len(exp) and ulp_close([gv[i] for i in keep], [exp[i] for i in keep], abs_tol=tol),
              f"--from {fmt_in} --to all{' --deg' if deg else ''}: batch = convert for {r}")

# ---- 2. exact round trips, files and pipes ----------------------------------------------

quats = [canonical([q[3], q[0], q[1], q[2]]) for q in random_unit_quats(300, 1)]  # w x y z, w >= 0
src = "qx,qy,qz,qw\n" + "".join(f"{x!r},{y!r},{z!r},{w!r}\n" for w, x, y, z in quats)
f_in = write("rt_in.csv", src)
rc1, _, e1 = batch("--from", "quat-xyzw", "--to", "quat-wxyz", f_in, "-o", path("rt_mid.csv"))
rc2, _, e2 = batch("--from", "quat-wxyz", "--to", "quat-xyzw", path("rt_mid.csv"), "-o", path("rt_out.csv"))
check(rc1 == 0 and rc2 == 0 and read("rt_out.csv") == src,
      f"quat-xyzw -> quat-wxyz -> quat-xyzw through files reproduces the input byte for byte ({e1}{e2})")
mid = rows_of(read("rt_mid.csv"))
check(mid[0] == ["qw", "qx", "qy", "qz"] and all(nums(r) == q for r, q in zip(mid[1:], quats)),
      "quat-wxyz values are the input's doubles, exactly (shortest round-trip text)")
# the same through standard input and output ('-' and no IN)
rc1, mid_text, _ = batch("--from", "quat-xyzw", "--to", "quat-wxyz", "-", stdin=src)
rc2, back, _ = batch("--from", "quat-wxyz", "--to", "quat-xyzw", "-o", "-", stdin=mid_text)
check(rc1 == 0 and rc2 == 0 and back == src, "round trip through stdin/stdout reproduces the input")
# a matrix passes through exactly (matrix -> matrix), and Euler -> quaternion -> Euler to rounding
mats = [flat(quat_matrix(*q)) for q in quats[:50]]
msrc = "".join(",".join(repr(v) for v in m) + "\n" for m in mats)
rc, mout, err = batch("--from", "matrix", "--to", "matrix", "--no-header", "--project", stdin=msrc)
check(rc == 0, f"matrix --project: exit {rc} {err}")
rc, mout, err = batch("--from", "matrix", "--to", "matrix", "--no-header", stdin=msrc)
check(rc == 0 and mout == msrc, f"matrix -> matrix is exact ({err})")
esrc = "".join(f"{a!r},{b!r},{c!r}\n" for a, b, c in
               [(random.Random(i).uniform(-179, 179), random.Random(i + 1).uniform(-89, 89),
                 random.Random(i + 2).uniform(-179, 179)) for i in range(100)])
rc1, q_text, _ = batch("--from", "euler-ZYX", "--to", "quat-wxyz", "--deg", "--no-header", stdin=esrc)
rc2, e_text, _ = batch("--from", "quat-wxyz", "--to", "euler-ZYX", "--deg", "--no-header", stdin=q_text)
ok = all(len(r) == 4 and max_diff(nums(r[:3]), nums(s)) < 1e-11 and r[3] == "0"
         for r, s in zip(rows_of(e_text), rows_of(esrc)))
check(rc1 == 0 and rc2 == 0 and ok, "euler-ZYX -> quat-wxyz -> euler-ZYX (deg) to rounding")
for r, s in zip(rows_of(q_text)[:20], rows_of(esrc)[:20]):  # CONVENTIONS §2, §4: the canonical product
    a = [math.radians(v) for v in nums(s)]
    M = quat_matrix(*nums(r))
    check(nums(r)[0] >= 0 and max_diff(flat(M), flat(euler_matrix("ZYX", a))) < 1e-15,
          f"quaternion of ZYX {s}: canonical and R(q) = Rz Ry Rx")

# --threads and tiny blocks give the same bytes (block boundaries are invisible)
big = "t,qx,qy,qz,qw\n" + "".join(f"{i},{q[0]!r},{q[1]!r},{q[2]!r},{q[3]!r}\n"
                                  for i, q in enumerate(random_unit_quats(3000, 7)))
f_big = write("big.csv", big)
outs = []
for extra in (["--threads", "1"], ["--threads", "2", "--block-bytes", "100"], ["--threads", "3", "--block-bytes", "4096"]):
    rc, o, e = batch("--from", "quat-xyzw", "--to", "euler-ZYX,rotvec", "--columns", "2,3,4,5", "--keep", "1", *extra, f_big)
    check(rc == 0, f"{extra}: exit {rc} {e}")
    outs.append(o)
check(outs[0] == outs[1] == outs[2] and len(rows_of(outs[0])) == 3001, "same output for any threads / block size")
try:
    import numpy
    from scipy.spatial.transform import Rotation
    data = numpy.array([nums(r[1:]) for r in rows_of(big)[1:]])
    g = numpy.array([nums(r) for r in rows_of(outs[0])[1:]])
    ref_e = Rotation.from_quat(data).as_euler("ZYX")
    ref_r = Rotation.from_quat(data).as_rotvec()
    check(numpy.array_equal(g[:, 0], numpy.arange(3000)), "kept t column")
    check(numpy.abs(g[:, 1:4] - ref_e).max() < 1e-12, f"euler-ZYX = scipy as_euler('ZYX'): {numpy.abs(g[:, 1:4] - ref_e).max()}")
    check(numpy.abs(g[:, 5:8] - ref_r).max() < 1e-12, "rotvec = scipy as_rotvec")
except ImportError:
    print("note: numpy/scipy not available: the scipy cross-check is skipped (the closed forms above still ran)")

# ---- 3. --on-error: fail, nan, skip with line numbers -----------------------------------

bad = ("t,qx,qy,qz,qw\n"
       "1,0,0,0,1\n"              # line 2 ok
       "2,0,0,zero,1\n"           # line 3 not a number (column 4 qz)
       "\n"                       # line 4 empty: not a row
       "3,0,0,0,2\n"              # line 5 non-unit quaternion
       "4,0,0,0\n"                # line 6 missing column 5 (qw)
       "5,nan,0,0,1\r\n"          # line 7 NaN (CRLF line end)
       "6,0,0,0,0\n"              # line 8 zero quaternion
       "7,0,0,1e999,1\n"          # line 9 beyond the largest double
       "8,0.6,0,0,0.8")           # line 10 ok, no final line end
f_bad = write("bad.csv", bad)
common = ["--from", "quat-xyzw", "--to", "quat-wxyz", "--columns", "qx,qy,qz,qw", "--keep", "t", f_bad]
rc, out, err = batch(*common)
check(rc == 3 and "line 3, column 4 (qz): 'zero' is not a number" in err,
      f"fail: exit 3 and line 3, column, reason: {rc} {err!r}")
rc, out, err = batch(*common, "-o", path("fail_out.csv"))
check(rc == 3 and not os.path.exists(path("fail_out.csv")) and not glob.glob(path("fail_out.csv") + "*") and
      not glob.glob(os.path.join(TMP, ".rotkit-*")),
      f"fail with -o: no output file and no temporary file left ({rc})")
write("existing.csv", "precious\n")
rc, out, err = batch(*common, "-o", path("existing.csv"))
check(rc == 3 and read("existing.csv") == "precious\n", "fail with -o: an existing OUT is left as it was")

rc, out, err = batch(*common, "--on-error", "nan")
got = rows_of(out)
check(rc == 0 and got[0] == ["t", "qw", "qx", "qy", "qz", "status"], f"nan: header with status: {got[:1]} {err}")
expect = [("1", "ok"), ("2", "not_a_number"), ("3", "non_unit_quaternion"), ("4", "missing_column"),
          ("5", "non_finite"), ("6", "zero_quaternion"), ("7", "too_large"), ("8", "ok")]
check([(r[0], r[-1]) for r in got[1:]] == expect, f"nan: every row once, in order, with its status: {got[1:]}")
check(all(r[1:5] == ["nan"] * 4 for r in got[1:] if r[-1] != "ok"), "nan: refused rows have NaN values")
check(got[8][1:5] == ["0.8", "0.6", "0", "0"], f"nan: the last line without a line end is a row: {got[8]}")
check(re.search(r"6 of 8 rows could not be converted.*lines 3, 5, 6, 7, 8, 9\)", err) is not None,
      f"nan: the note counts the rows and names the lines: {err!r}")

rc, out, err = batch(*common, "--on-error", "skip")
got = rows_of(out)
check(rc == 0 and [r[0] for r in got[1:]] == ["1", "8"] and got[0] == ["t", "qw", "qx", "qy", "qz"],
      f"skip: only the good rows: {got}")
check("skipped 6 of 8 rows" in err and "lines 3, 5, 6, 7, 8, 9" in err and "line 3, column 4 (qz)" in err,
      f"skip: stderr has the count and the first line numbers: {err!r}")

# the message for each kind of row, as --on-error fail reports it (the conversion engine's words)
cases = [("5,0,0,0,2\n", "line 2, columns 2, 3, 4, 5 (qx, qy, qz, qw): the quaternion is not of unit norm", 3),
         ("5,0,0,0\n", "line 2, column 5 (qw): missing; the row has 4 columns", 3),
         ("5,0,inf,0,1\n", "line 2, column 3 (qy): value 2 (qy) is NaN or Inf", 3),
         ("5,0,0,0,0\n", "the quaternion is zero", 3),
         ("5,0,0,1e999,1\n", "line 2, column 4 (qz): '1e999' is too large", 3)]
for row, want, code in cases:
    rc, out, err = batch("--from", "quat-xyzw", "--to", "euler-ZYX", "--columns", "2,3,4,5", stdin="t,qx,qy,qz,qw\n" + row)
    check(rc == code and want in err, f"fail message for {row.strip()!r}: {rc} {err!r}")
# line numbers are the file's across block boundaries and empty lines
lines = ["a,b,c"] + [f"{i},{i},{i}" for i in range(500)]
lines[377] = "1,2,oops"
lines.insert(100, "")
rc, out, err = batch("--from", "euler-ZYX", "--to", "matrix", "--block-bytes", "64", "--threads", "2",
                     stdin="\n".join(lines) + "\n")
check(rc == 3 and "line 379, column 3 (c): 'oops'" in err, f"line number across blocks: {err!r}")
check(out.count("\n") == 1 + 376, f"stdout holds the rows before the bad one: {out.count(chr(10))} lines")

# a matrix that is not a rotation, with and without --project; a reflection even with it
near = [1.0001, 0, 0, 0, 1, 0, 0, 0, 1]
refl = [1, 0, 0, 0, 1, 0, 0, 0, -1]
msrc = ",".join(map(str, near)) + "\n" + ",".join(map(str, refl)) + "\n"
rc, out, err = batch("--from", "matrix", "--to", "rpy", "--no-header", stdin=msrc)
check(rc == 3 and "line 1" in err and "not orthonormal" in err and "--project" in err, f"not a rotation: {err!r}")
rc, out, err = batch("--from", "matrix", "--to", "quat-wxyz", "--no-header", "--project", "--on-error", "nan", stdin=msrc)
got = rows_of(out)
check(rc == 0 and nums(got[0][:4]) == [1, 0, 0, 0] and got[0][4] == "ok" and got[1][4] == "projection_failed",
      f"--project repairs a near-rotation (nearest = I), a reflection stays refused: {got}")

# --normalize: a non-unit quaternion divided by its norm (q = (0, 0, sin 45°, cos 45°) × 2)
s2 = math.sqrt(2)
rc, out, err = batch("--from", "quat-xyzw", "--to", "euler-ZYX", "--deg", "--normalize", "--no-header", stdin=f"0,0,{s2!r},{s2!r}\n")
check(rc == 0 and max_diff(nums(rows_of(out)[0][:3]), [90, 0, 0]) < 1e-12, f"--normalize: {out!r} {err}")

# ---- 4. options: --columns by name and index, --keep order, tab, --no-header, --deg -----

tsv = "id\tyaw\tpitch\troll\tnote\n" + "r1\t90\t0\t0\tx y\n" + "r2\t0\t0\t180\t\"q\"\n"
rc, out, err = batch("--from", "rpy", "--to", "matrix", "--deg", "--delimiter", "tab", "--columns", "roll,3,yaw",
                     "--keep", "note,id", stdin=tsv)
got = rows_of(out, "\t")
check(rc == 0 and got[0][:3] == ["note", "id", "r11"], f"tab: kept columns in the order given: {got[:1]} {err}")
check(got[1][:2] == ["x y", "r1"] and max_diff(nums(got[1][2:]), flat(Rz(math.pi / 2))) < 1e-15,
      f"rpy (roll, pitch, yaw) = (0, 0, 90°) is Rz(90°) (CONVENTIONS §2): {got[1]}")
check(got[2][:2] == ['"q"', "r2"] and max_diff(nums(got[2][2:]), flat(Rx(math.pi))) < 1e-15,
      f"roll 180° is Rx(180°): {got[2]}")
rc, out, err = batch("--from", "euler-zyx", "--to", "axis-angle,rotvec", "--deg", "--no-header", "--columns", "3,2,1",
                     stdin="0,0,90,ignored\n")
got = rows_of(out)
# extrinsic zyx (a, b, c) = Rx(c) Ry(b) Rz(a) (CONVENTIONS §2): a = 90° about z
check(rc == 0 and len(got) == 1 and max_diff(nums(got[0]), [0, 0, 1, 90, 0, 0, 90]) < 1e-12,
      f"--no-header (no header out), --columns by index, extrinsic zyx, --deg: {out!r} {err}")
rc, out, err = batch("--from", "euler-XYZ", "--to", "quat-wxyz", "--columns", "3,4,5", stdin="a,b,x,y,z\n,,0.5,0,0\n")
w, x = nums(rows_of(out)[1][:2])
check(rc == 0 and abs(w - math.cos(0.25)) < 1e-16 and abs(x - math.sin(0.25)) < 1e-16, f"radians by default: {out!r}")

# ---- 5. usage errors: exit 2, nothing written -------------------------------------------

usage = [
    (["--from", "quat", "--to", "matrix"], "unknown format 'quat'"),
    (["--from", "euler-ZYQ", "--to", "matrix"], "not a valid format"),
    (["--from", "quat-xyzw", "--to", "matrix", "--columns", "qx,qy,qz"], "needs 4"),
    (["--from", "quat-xyzw", "--to", "matrix", "--columns", "qx,qy,qz,nope"], "no column 'nope'"),
    (["--from", "quat-xyzw", "--to", "matrix", "--columns", "0,1,2,3"], "numbered from 1"),
    (["--from", "quat-xyzw", "--to", "matrix", "--columns", "2,3,4,9"], "does not exist"),
    (["--from", "quat-xyzw", "--to", "matrix", "--keep", "nope"], "--keep: no column 'nope'"),
    (["--from", "quat-xyzw", "--to", "matrix", "--no-header", "--columns", "qx,qy,qz,qw"], "no header"),
    (["--from", "euler-ZYX", "--to", "matrix", "--normalize"], "--normalize applies to quaternion"),
    (["--from", "quat-xyzw", "--to", "matrix", "--project"], "--project applies to matrix input only"),
    (["--from", "quat-xyzw", "--to", "matrix", "--delimiter", ":"], "not a delimiter"),
    (["--from", "quat-xyzw", "--to", "matrix", "--on-error", "ignore"], "on-error"),
    (["--from", "quat-xyzw", "--to", "matrix", "--quiet", "--progress"], "excludes"),
    (["--from", "quat-xyzw", "--to", "matrix", path("no-such-file.csv")], "cannot open"),
    (["--from", "all", "--to", "matrix"], "output format only"),
]
for args, want in usage:
    for target in ([], ["-o", path("usage_out.csv")]):
        rc, out, err = batch(*args, *target, f_quat, stdin="")
        if "no-such-file" in " ".join(args):
            rc, out, err = batch(*args, *target)
        check(rc == 2 and out == "" and want in err and not os.path.exists(path("usage_out.csv")),
              f"usage error {args} {target}: exit {rc}, stdout {out[:60]!r}, stderr {err.strip()!r}")
rc, out, err = batch("--from", "quat-xyzw", "--to", "matrix", stdin="")
check(rc == 3 and "empty" in err and out == "", f"an empty input with a header expected: {rc} {err!r}")

# ---- 6. the progress bar: on for a terminal, off otherwise, --quiet / --progress override ----


def stderr_through_pty(args, stdin_text):
    """Runs rotkit with stderr on a pseudo-terminal; returns (exit code, stdout, what the terminal got)."""
    master, slave = pty.openpty()
    p = subprocess.Popen([*ROTKIT_CMD, *args], stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=slave)
    os.close(slave)
    out, _ = p.communicate(stdin_text.encode(), timeout=60)
    got = b""
    while True:
        r, _, _ = select.select([master], [], [], 0.2)
        if not r:
            break
        try:
            chunk = os.read(master, 65536)
        except OSError:
            break
        if not chunk:
            break
        got += chunk
    os.close(master)
    return p.returncode, out.decode(), got.decode(errors="replace")


conv = ["batch", "--from", "quat-xyzw", "--to", "euler-ZYX", "--columns", "2,3,4,5"]
try:
    os.close(os.open("/dev/ptmx", os.O_RDWR))
    have_pty = True
except OSError:
    have_pty = False
    print("note: no pseudo-terminals here (/dev/ptmx): the terminal half of the progress-bar checks is skipped")
if have_pty:
    rc, out, tty = stderr_through_pty(conv + [f_big], "")
    check(rc == 0 and re.search(r"rotkit batch: 3000 rows, [0-9]+\.[0-9][kM]? rows/s \[#{20}\] 100%", tty) is not None,
          f"terminal: progress bar with rows, rows/s and percent for a file: {tty!r}")
    rc, out2, tty = stderr_through_pty(conv, big)
    check(rc == 0 and "3000 rows" in tty and "%" not in tty, f"terminal, piped input: rows and rows/s, no percent: {tty!r}")
    check(out == out2 and "rows/s" not in out, "the bar never goes to stdout")
    rc, out, tty = stderr_through_pty(conv + ["--quiet", f_big], "")
    check(rc == 0 and tty == "", f"terminal with --quiet: no bar: {tty!r}")
rc, out, err = batch(*conv[1:], f_big)
check(rc == 0 and err == "", f"not a terminal: silent: {err!r}")
rc, out, err = batch(*conv[1:], "--progress", f_big)
check(rc == 0 and "3000 rows" in err and "100%" in err and err.endswith("\n"), f"--progress, not a terminal: bar: {err!r}")

# ---- done --------------------------------------------------------------------------------

for leftover in glob.glob(os.path.join(TMP, "*rotkit-tmp*")) + glob.glob(os.path.join(TMP, ".rotkit-*")):
    check(False, f"temporary file left behind: {leftover}")
if not failures:
    shutil.rmtree(TMP)  # kept for a look when something failed
finish()
