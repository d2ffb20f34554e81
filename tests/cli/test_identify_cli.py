#!/usr/bin/env python3
"""End-to-end tests of `rotkit identify`, driven as a user would: one pair on the command line,
CSV / TSV files, the text and the JSON answer, the exit codes, and that the answer's
convert_args really fix the data when given to `rotkit batch` and `rotkit convert`.

Usage: python3 tests/cli/test_identify_cli.py path/to/rotkit

Standard library only. The data are made from the closed forms (closed_forms.py: §1 axis
rotations, §2 Euler products; the JPL and inverse readings of §5b), so the true convention of
each data set is known here independently of rotkit.
"""

import json
import math
import os
import random
import tempfile

from closed_forms import euler_matrix, flat, max_diff, transpose

from harness import check, finish, run

TMP = tempfile.mkdtemp(prefix="rotkit-identify-test-")
rng = random.Random(7)


def write(name, text):
    p = os.path.join(TMP, name)
    with open(p, "w", newline="") as f:
        f.write(text)
    return p


def identify_json(*args):
    code, out, err = run("identify", "--json", *args)
    return code, (json.loads(out) if out else None), err


def quat_of(M):  # a unit quaternion (w, x, y, z) of a rotation matrix (Shepperd's choice of pivot)
    t = M[0][0] + M[1][1] + M[2][2]
    if t > 0:
        s = math.sqrt(t + 1) * 2
        return [s / 4, (M[2][1] - M[1][2]) / s, (M[0][2] - M[2][0]) / s, (M[1][0] - M[0][1]) / s]
    i = max(range(3), key=lambda k: M[k][k])
    j, k = (i + 1) % 3, (i + 2) % 3
    s = math.sqrt(1 + M[i][i] - M[j][j] - M[k][k]) * 2
    q = [0.0] * 4
    q[0] = (M[k][j] - M[j][k]) / s
    q[1 + i] = s / 4
    q[1 + j] = (M[j][i] + M[i][j]) / s
    q[1 + k] = (M[k][i] + M[i][k]) / s
    return q


def random_angles():
    return [rng.uniform(-170, 170), rng.uniform(-80, 80), rng.uniform(-170, 170)]


def batch_matrices(args, path, columns):
    code, out, err = run("batch", *args, "--to", "matrix", "--columns", columns, path)
    check(code == 0, f"batch {args}: {code} {err}")
    lines = out.split("\n")[:-1]
    return [[float(v) for v in line.split(",")] for line in (lines if "--no-header" in args else lines[1:])]


# ---- one pair on the command line -----------------------------------------------------------
M = euler_matrix("ZYX", [math.radians(a) for a in (30, 45, 60)])
code, out, err = run("identify", "--known", "matrix", "--unknown", "euler", "--", *flat(M), 30, 45, 60)
check(code == 0, f"one pair: exit {code}, {err}")
check(out.startswith("euler: intrinsic Z-Y-X in degrees, stored in the order written"), f"one pair: words first: {out[:200]}")
check("\nFits (of 144 hypotheses of euler):\n" in out and "read it with: --from euler-ZYX --deg" in out and "Near misses" in out, f"one pair: table {out}")
check("tolerance" in out and "hypotheses of euler" in out, "one pair: the tolerance and the space are printed")

code, j, err = identify_json("--known", "matrix", "--unknown", "euler", "--", *flat(M), 30, 45, 60)
check(code == 0 and j is not None, f"--json: {code} {err}")
for key in ("candidates", "tolerance", "pairs", "ambiguous", "separating", "classes", "fits", "summary",
            "tolerance_reason", "hypotheses"):
    check(key in j, f"--json has {key}")
check(j["pairs"] == 1 and j["fits"] is True and isinstance(j["tolerance"], float), f"--json values: {j}")
fields = ("family", "format", "unit", "angle_storage", "direction", "quat_order", "product", "frames", "residual",
          "consistent", "class", "convert_args")
for c in j["candidates"]:
    for key in fields:
        check(key in c, f"candidate has {key}")
best = j["candidates"][0]
check(best["format"] == "euler-ZYX" and best["unit"] == "deg" and best["angle_storage"] == "written"
      and best["direction"] == "forward" and best["quat_order"] is None and best["product"] is None
      and best["consistent"] is True and best["class"] == 0, f"--json best: {best}")
check(best["convert_args"] == ["--from", "euler-ZYX", "--deg"], f"convert_args: {best['convert_args']}")
check(all(not c["consistent"] for c in j["candidates"][1:]) and j["candidates"][1]["residual"] > 0.01,
      "near misses are listed after the answer, inconsistent")
# the answer is ranked: residuals ascending among the listed candidates of each kind
res = [c["residual"] for c in j["candidates"] if not c["consistent"]]
check(res == sorted(res), f"near misses by residual: {res}")

# ---- CSV: an engine that stores Tait-Bryan angles per axis in degrees (three.js 'YXZ') -----
rows = []
for _ in range(60):
    about = random_angles()  # about x, y, z
    written = [about["xyz".index(c.lower())] for c in "YXZ"]
    R = euler_matrix("YXZ", [math.radians(a) for a in written])
    rows.append((quat_of(R), [round(a, 6) for a in about], R))
text = "t,qx,qy,qz,qw,ex,ey,ez\n" + "".join(
    f"{i},{q[1]!r},{q[2]!r},{q[3]!r},{q[0]!r},{e[0]},{e[1]},{e[2]}\n" for i, (q, e, _) in enumerate(rows))
log = write("log.csv", text)
code, j, err = identify_json("--known", "quat-xyzw", "--unknown", "euler", "--known-columns", "qx,qy,qz,qw",
                             "--unknown-columns", "ex,ey,ez", log)
check(code == 0 and j["fits"] and j["pairs"] == 60, f"csv by axis: {code} {err} {j and j['summary']}")
args = j["candidates"][0]["convert_args"]
check("--angles-by-axis" in args and "--deg" in args, f"csv by axis: convert_args {args}")
check("6 significant digits" in j["tolerance_reason"] or "decimals" in j["tolerance_reason"] or
      "digit" in j["tolerance_reason"], f"the tolerance comes from the digits: {j['tolerance_reason']}")
# the class names the equivalent spellings once (CONVENTIONS §5b: one fact, one class)
check(j["consistent_classes"] == 1 and not j["ambiguous"], f"one class: {j['consistent_classes']}")
# convert_args fix the data: rotkit batch with them gives the known rotations
got = batch_matrices(args, log, "ex,ey,ez")
check(len(got) == 60 and all(max_diff(g, flat(r[2])) < 1e-5 for g, r in zip(got, rows)),
      "rotkit batch with convert_args reads the logged angles as the known rotations")
# ... and rotkit convert for one row
code, out, err = run("convert", *args, "--to", "matrix", "--json", "--", *rows[0][1])
check(code == 0 and max_diff(json.loads(out)["matrix"], flat(rows[0][2])) < 1e-5, f"convert with convert_args: {err}")
# without the modifiers (the naive reading) the data do not agree
got = batch_matrices(["--from", args[1], "--deg"], log, "ex,ey,ez")
check(max(max_diff(g, flat(r[2])) for g, r in zip(got, rows)) > 0.1, "the naive reading is wrong (the test can fail)")

# the default columns: the known format's first columns, then the next ones (TSV, no header)
tsv = write("log.tsv", "".join(f"{q[1]!r}\t{q[2]!r}\t{q[3]!r}\t{q[0]!r}\t{e[0]}\t{e[1]}\t{e[2]}\n" for q, e, _ in rows))
code, k, err = identify_json("--known", "quat-xyzw", "--unknown", "euler", "--delimiter", "tab", "--no-header", tsv)
check(code == 0 and k["candidates"][0]["convert_args"] == args, f"tsv, default columns: {code} {err}")
# standard input
code, out, err = run("identify", "--known", "quat-xyzw", "--unknown", "euler", "--known-columns", "2,3,4,5",
                     "--unknown-columns", "6,7,8", "-", stdin=text)
check(code == 0 and "--angles-by-axis" in out, f"stdin: {code} {err}")

# ---- quaternions: JPL, and matrices: column-major ---------------------------------------------
qrows = []
for _ in range(20):
    R = euler_matrix("zyx", [math.radians(a) for a in random_angles()])
    w, x, y, z = quat_of(R)
    qrows.append((R, [x, y, z, w], quat_of(transpose(R))))  # the JPL numbers of R = Hamilton of Rᵀ
text = "".join(",".join(repr(v) for v in flat(R) + [jq[1], jq[2], jq[3], jq[0]]) + "\n" for R, _, jq in qrows)
jpl = write("jpl.csv", text)
code, j, err = identify_json("--known", "matrix", "--unknown", "quat", "--no-header", jpl)
check(code == 0 and j["fits"], f"jpl: {code} {err}")
best = j["candidates"][0]
check(best["product"] == "jpl" and best["quat_order"] == "xyzw" or best["direction"] == "inverse",
      f"jpl: best {best['words']}")
members = [j["candidates"][i] for i in j["classes"][0]["members"]]
check(any(c["product"] == "jpl" and c["direction"] == "forward" for c in members)
      and any(c["product"] == "hamilton" and c["direction"] == "inverse" for c in members),
      "JPL and Hamilton-of-the-inverse are one class (CONVENTIONS §5b)")
got = batch_matrices(best["convert_args"] + ["--no-header"], jpl, "10,11,12,13")
check(all(max_diff(g, flat(r[0])) < 1e-13 for g, r in zip(got, qrows)), f"jpl: batch {best['convert_args']} fixes the data")

text = "".join(",".join(repr(v) for v in flat(R) + flat(transpose(R))) + "\n" for R, _, _ in qrows)
cm = write("column_major.csv", text)
code, j, err = identify_json("--known", "matrix", "--unknown", "matrix", "--no-header", cm)
check(code == 0 and j["fits"], f"column-major: {code} {err}")
got = batch_matrices(j["candidates"][0]["convert_args"] + ["--no-header"], cm, "10,11,12,13,14,15,16,17,18")
check(all(max_diff(g, flat(r[0])) < 1e-13 for g, r in zip(got, qrows)),
      f"column-major: {j['candidates'][0]['convert_args']} fixes the data")

# ---- nothing fits: exit 3, the answer on stdout, the reason on stderr -------------------------
garbage = write("garbage.csv", "".join(",".join(repr(v) for v in flat(R)) + f",{rng.uniform(-3, 3)},{rng.uniform(-3, 3)},"
                                       f"{rng.uniform(-3, 3)}\n" for R, _, _ in qrows))
code, out, err = run("identify", "--known", "matrix", "--unknown", "euler", "--no-header", garbage)
check(code == 3 and "no convention of euler fits; the closest is" in err and "residual" in err, f"garbage: {code} {err}")
check("Near misses" in out, "garbage: the closest candidates are printed")
code, j, err = identify_json("--known", "matrix", "--unknown", "euler", "--no-header", garbage)
check(code == 3 and j is not None and j["fits"] is False and not j["candidates"][0]["consistent"], f"garbage json: {code}")

# ---- the identity: nothing is identifiable, and it says so -------------------------------------
code, j, err = identify_json("--known", "quat-wxyz", "--unknown", "euler", "--", 1, 0, 0, 0, 0, 0, 0)
check(code == 0 and (j["known_identity"] or j["all_consistent"]) and j["ambiguous"] in (True, False),
      f"identity: {code} {err} {j and j['summary']}")

# ---- usage errors (exit 2) and invalid input (exit 3) --------------------------------------------
for args, fragment in [
    (["--known", "matrix", "--unknown", "eulerish", "--", *flat(M), 1, 2, 3], "is not a family; expected one of euler"),
    (["--known", "matrix", "--unknown", "euler", "--", 1, 2, 3], "one pair needs 12 values"),
    (["--known", "quaternion", "--unknown", "euler", "--", 1, 0, 0, 0, 1, 2, 3], "unknown format 'quaternion'"),
    (["--known", "matrix", "--unknown", "euler", "--known-columns", "1", "--", *flat(M), 1, 2, 3], "for a CSV file"),
    (["--known", "quat-xyzw", "--unknown", "euler", "--unknown-columns", "ex,ey", log], "--unknown-columns names 2"),
    (["--known", "quat-xyzw", "--unknown", "euler", "--known-columns", "qx,nope,qz,qw", log], "nope"),
    (["--known", "matrix", "--unknown", "euler", "--", *flat(M), 1, "x", 3], "is not a number"),
]:
    code, out, err = run("identify", *args)
    check(code == 2 and fragment in err and out == "", f"usage error {args[-4:]}: {code} {err}")
short = write("short.csv", "a,b,c,d,e,f,g\n0,0,0,1,1,2,3\n0,0,0\n")
code, out, err = run("identify", "--known", "quat-xyzw", "--unknown", "euler", short)
check(code == 3 and "line 3" in err and "missing" in err, f"missing column: {code} {err}")
code, out, err = run("identify", "--known", "quat-wxyz", "--unknown", "euler", "--", 0, 0, 0, 0, 1, 2, 3)
check(code == 3 and "the quaternion is zero" in err, f"known not a rotation: {code} {err}")
code, out, err = run("identify", "--help")
check(code == 0 and "--known-columns" in out and "convert_args" in out and "Exit codes" in out, "identify --help")
code, out, err = run("--help")
check(code == 0 and "identify" in out, "rotkit --help lists identify")

finish()
