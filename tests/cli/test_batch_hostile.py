#!/usr/bin/env python3
"""`rotkit batch` and `rotkit plot` on files a hostile user would give them, byte for byte.

Usage: python3 tests/cli/test_batch_hostile.py path/to/rotkit

Standard library only. Every run is driven with bytes (stdin, stdout, stderr), so that NUL and
bytes that are not UTF-8 reach the tool and its messages are checked as they are written:
stderr must always be valid UTF-8 and end with the reason of the error.

  1. --to all at 180°: a format with no value at a row's rotation (gibbs: CONVENTIONS §5,
     g = tan(θ/2) n is infinite at θ = π) gets nan in its own columns; the row and every other
     format are kept, byte for byte as without that format, in every --on-error mode; the
     status names the format; `rotkit convert --to all` agrees (JSON null). A format named in
     --to is required: such a row is refused (status singular).
  2. Column numbers of any size in every flag that takes them (batch --columns, --keep; plot
     --columns, --time) under an address-space limit: memory bounded by the line, a row that
     lacks the column is missing_column, a number no line can reach is a usage error (exit 2),
     never an internal error.
  3. A UTF-8 byte order mark at the start: skipped with and without a header, in batch and
     plot, whatever the block size.
  4. NUL, control bytes, DEL, bytes that are not UTF-8 and invisible characters in each value
     column, in header names, in a plot time field, in file names and arguments: shown
     escaped (\\xNN, \\u{XXXX}), with the reason after them.
"""

import json
import math
import os
import resource
import subprocess
import tempfile

from harness import ROTKIT_CMD, check, finish

TMP = tempfile.mkdtemp(prefix="rotkit-batch-hostile-")
LIMIT_MB = 500  # address space for the column-number runs (the unfixed tool took 1.5 GB)
LIMITED = not os.environ.get("ROTKIT_EMULATOR")  # an emulator maps memory of its own


def run_bytes(*args, stdin=b"", limit_mb=None):
    """Exit code, stdout and stderr (bytes) of one rotkit run; stderr is checked to be UTF-8."""
    def limit():
        if limit_mb is not None:
            resource.setrlimit(resource.RLIMIT_AS, (limit_mb << 20, limit_mb << 20))
    p = subprocess.run([*ROTKIT_CMD, *[a if isinstance(a, bytes) else str(a) for a in args]], input=stdin,
                       capture_output=True, timeout=120, preexec_fn=limit if limit_mb and LIMITED else None)
    try:
        p.stderr.decode("utf-8")
    except UnicodeDecodeError as e:
        check(False, f"stderr is valid UTF-8 for {args}: {e}: {p.stderr[:200]!r}")
    return p.returncode, p.stdout, p.stderr


# A sanitizer build reserves terabytes of shadow memory and cannot start under the limit: the
# runs go without it then (their exit codes and messages are still checked).
if LIMITED and run_bytes("--version", limit_mb=LIMIT_MB)[0] != 0:
    print(f"note: rotkit does not start in {LIMIT_MB} MB of address space (a sanitizer build?); no limit")
    LIMITED = False


def batch(*args, stdin=b"", limit_mb=None):
    return run_bytes("batch", *args, stdin=stdin, limit_mb=limit_mb)


def lines_of(out):
    text = out.decode()
    check(text == "" or text.endswith("\n"), f"output ends with a line end: {text[-40:]!r}")
    return [line.split(",") for line in text.split("\n")[:-1]]


def write(name, data):
    p = os.path.join(TMP, name)
    with open(p, "wb") as f:
        f.write(data)
    return p


# ---- 1. --to all at 180° ----------------------------------------------------------------------

rc, out, _ = run_bytes("convert", "--from", "quat-xyzw", "--to", "all", "--json", "0", "0", "0", "1")
ALL = list(json.loads(out).keys())  # the formats of 'all', in order
check(rc == 0 and "gibbs" in ALL and len(ALL) > 30, f"the formats of --to all: {ALL}")
BUT_GIBBS = ",".join(f for f in ALL if f != "gibbs")


def gibbs_columns(header):
    return [i for i, h in enumerate(header) if h in ("gx", "gy", "gz")]


# Rows whose rotation is a half turn exactly (w = 0), or so close that tan(θ/2) overflows: no
# Gibbs vector. CONVENTIONS §4 (quaternions), §1 (matrices: R = 2nnᵀ − I), MRP p = n tan(θ/4)
# (|p| = 1 at θ = π).
half_turns = [
    ("quat-xyzw", "qx,qy,qz,qw", ["1,0,0,0", "0,0,1,0", "0,-0.6,0.8,0", "1,0,0,1e-310", "0,1,0,-4.9e-324"]),
    ("quat-wxyz", "qw,qx,qy,qz", ["0,1,0,0", "0,0,0,-1", "0,0.6,0,0.8"]),
    ("matrix", "r11,r12,r13,r21,r22,r23,r31,r32,r33",
     ["1,0,0,0,-1,0,0,0,-1", "-1,0,0,0,1,0,0,0,-1", "0,1,0,1,0,0,0,0,-1"]),
    ("mrp", "px,py,pz", ["1,0,0", "0,-1,0", "0,0,1"]),
]
# Rows at π that are not exactly a half turn in floating point (cos(π/2) = 6.1e-17 ≠ 0): a
# finite Gibbs vector (~1.6e16), written as 'rotkit convert' writes it, status ok.
near_half_turns = [
    ("rotvec", "rx,ry,rz", ["3.141592653589793,0,0", "0,-3.141592653589793,0"], []),
    ("axis-angle", "ax,ay,az,angle", ["0,0,1,3.141592653589793", "0.6,0.8,0,3.141592653589793"], []),
    ("euler-ZYX", "a,b,c", ["3.141592653589793,0,0", "0,0,3.141592653589793"], []),
    ("euler-ZYX", "a,b,c", ["180,0,0", "0,0,-180"], ["--deg"]),
    ("rpy", "r,p,y", ["3.141592653589793,0,0"], []),
]
# Full turns: every format has a value (mrp and gibbs 0 or tiny), status ok.
full_turns = [("quat-xyzw", "qx,qy,qz,qw", ["0,0,0,-1"], []), ("rotvec", "rx,ry,rz", ["6.283185307179586,0,0"], [])]


def convert_all(fmt, row, extra):
    rc, out, err = run_bytes("convert", "--from", fmt, "--to", "all", "--json", *extra, "--", *row.split(","))
    check(rc == 0, f"convert --from {fmt} --to all {row}: exit {rc} {err!r}")
    return json.loads(out) if rc == 0 else {}


for fmt, head, rows in half_turns:
    src = (head + "\n" + "".join(r + "\n" for r in rows)).encode()
    _, ref, _ = batch("--from", fmt, "--to", BUT_GIBBS, stdin=src)
    ref_rows = lines_of(ref)[1:]
    for mode in ("fail", "nan", "skip"):
        rc, out, err = batch("--from", fmt, "--to", "all", "--on-error", mode, stdin=src)
        what = f"--from {fmt} --to all --on-error {mode}"
        check(rc == 0, f"{what}: every half-turn row is written (exit {rc}, {err[-300:]!r})")
        got = lines_of(out)
        if not got:
            continue
        header, body = got[0], got[1:]
        check(len(body) == len(rows), f"{what}: one row per input row ({len(body)} for {len(rows)})")
        g = gibbs_columns(header)
        check(len(g) == 3, f"{what}: the gibbs columns gx gy gz in the header {header[:40]}")
        for r, b, ref_b in zip(rows, body, ref_rows):
            check([b[i] for i in g] == ["nan"] * 3, f"{what} row {r}: gibbs cells nan: {[b[i] for i in g]}")
            if mode == "nan":
                check(header[-1] == "status" and b[-1] == "singular:gibbs",
                      f"{what} row {r}: status names the format: {b[-1]!r}")
            others = [v for i, v in enumerate(b) if i not in g and not (mode == "nan" and i == len(b) - 1)]
            check(others == ref_b, f"{what} row {r}: every other column exactly as --to without gibbs")
            conv = convert_all(fmt, r, [])
            check(conv.get("gibbs", "missing") is None, f"convert --to all {fmt} {r}: gibbs null ({conv.get('gibbs')})")
        check(b"note: gibbs has no value for " + str(len(rows)).encode() + b" of " in err and
              b"the Gibbs vector" in err, f"{what}: the note counts the rows without gibbs: {err[-400:]!r}")

for fmt, head, rows, extra in near_half_turns + full_turns:
    src = (head + "\n" + "".join(r + "\n" for r in rows)).encode()
    rc, out, err = batch("--from", fmt, "--to", "all", "--on-error", "nan", *extra, stdin=src)
    what = f"--from {fmt} {' '.join(extra)} --to all at {rows}"
    got = lines_of(out)
    check(rc == 0 and b"has no value" not in err and len(got) == 1 + len(rows), f"{what}: exit {rc} {err!r}")
    for r, b in zip(rows, got[1:]):
        check(b[-1] == "ok" and "nan" not in b, f"{what} row {r}: every value written, status ok: {b[-1]}")
        conv = convert_all(fmt, r, extra)
        gi = gibbs_columns(got[0])
        gb = [float(b[i]) for i in gi]
        gc = conv.get("gibbs") or [math.nan] * 3
        check(all(x == y or abs(x - y) <= 4 * math.ulp(max(abs(x), abs(y))) for x, y in zip(gb, gc)),
              f"{what} row {r}: gibbs {gb} as convert's {gc}")

# A file of good, half-turn and refused rows, over many blocks and two threads.
mixed_rows = []
for i in range(60):
    mixed_rows.append(["0,0,0.6,0.8", "1,0,0,0", "0,0,0,2", "0,0,0,1"][i % 4])
mixed = ("qx,qy,qz,qw\n" + "\n".join(mixed_rows) + "\n").encode()
for threads in ("1", "2"):
    rc, out, err = batch("--from", "quat-xyzw", "--to", "all", "--on-error", "nan", "--threads", threads,
                         "--block-bytes", "40", stdin=mixed)
    st = [b[-1] for b in lines_of(out)[1:]]
    expect = [["ok", "singular:gibbs", "non_unit_quaternion", "ok"][i % 4] for i in range(60)]
    check(rc == 0 and st == expect, f"mixed rows, {threads} threads: statuses {st[:8]}")
    check(b"gibbs has no value for 15 of 60 rows (lines 3, 7, 11, 15, 19, 23, 27, 31, 35, 39, ...)" in err and
          b"15 of 60 rows could not be converted" in err, f"mixed rows, {threads} threads: the two notes {err!r}")
    rc, out, err = batch("--from", "quat-xyzw", "--to", "all", "--on-error", "skip", "--threads", threads,
                         "--block-bytes", "40", stdin=mixed)
    check(rc == 0 and len(lines_of(out)) == 1 + 45, f"mixed rows skip: the half turns are kept, the refused dropped")
    rc, out, err = batch("--from", "quat-xyzw", "--to", "all", "--threads", threads, "--block-bytes", "40", stdin=mixed)
    check(rc == 3 and b"line 4, columns 1, 2, 3, 4 (qx, qy, qz, qw): " in err and len(lines_of(out)) == 3,
          f"mixed rows fail: stops at the non-unit row (line 4), the half turn before it written: {rc} {err!r}")

# gibbs named in --to, alone or in a list: required; a half turn refuses the row.
for to in ("gibbs", "rotvec,gibbs", "all,gibbs", "gibbs,all"):
    src = b"qx,qy,qz,qw\n0,0,0,1\n1,0,0,0\n"
    rc, out, err = batch("--from", "quat-xyzw", "--to", to, stdin=src)
    check(rc == 3 and b"line 3, columns 1, 2, 3, 4 (qx, qy, qz, qw): as gibbs: the rotation angle is" in err,
          f"--to {to}: a half turn is an error of its row: {rc} {err!r}")
    rc, out, err = batch("--from", "quat-xyzw", "--to", to, "--on-error", "nan", stdin=src)
    body = lines_of(out)[1:]
    check(rc == 0 and [b[-1] for b in body] == ["ok", "singular"] and set(body[1][:-1]) == {"nan"},
          f"--to {to} --on-error nan: the half-turn row refused as singular: {[b[-1] for b in body]}")
    rc, out, err = batch("--from", "quat-xyzw", "--to", to, "--on-error", "skip", stdin=src)
    check(rc == 0 and len(lines_of(out)) == 2, f"--to {to} --on-error skip: the half-turn row dropped")
rc, out, err = run_bytes("convert", "--from", "quat-xyzw", "--to", "rotvec,gibbs", "1", "0", "0", "0")
check(rc == 3, "convert --to rotvec,gibbs refuses a half turn as batch does")

# ---- 2. column numbers of any size --------------------------------------------------------------

one_line = write("one.csv", b"0,0,0,1\n")
header_file = write("header.csv", b"t,qx,qy,qz,qw\n0,0,0,0,1\n")
MAXF = 268435457  # 256 MiB of delimiters and one field more: the most fields a line can have
reachable = ["5", "100000000", str(MAXF)]
unreachable = [str(MAXF + 1), "400000000", str(2 ** 63), str(2 ** 64 - 1), str(2 ** 64), "1" + "0" * 30]


def column_runs(n):
    """Every flag that takes column numbers, with n in it, on a file without a header (batch on
    two threads: the address-space limit is for the rows, not for a thread and arena per core)."""
    return [
        ("batch --columns", ["batch", "--threads", "2", "--from", "quat-xyzw", "--to", "rotvec", "--no-header",
                             "--columns", f"{n},1,2,3", one_line]),
        ("batch --keep", ["batch", "--threads", "2", "--from", "quat-xyzw", "--to", "rotvec", "--no-header", "--keep",
                          f"1,{n}", one_line]),
        ("plot --columns", ["plot", "--from", "quat-xyzw", "--to", "rotvec", "--no-header", "--columns", f"1,2,3,{n}",
                            one_line, "-o", os.path.join(TMP, "p.svg")]),
        ("plot --time", ["plot", "--from", "quat-xyzw", "--to", "rotvec", "--no-header", "--time", n, one_line,
                         "-o", os.path.join(TMP, "p.svg")]),
    ]


for n in reachable:
    for what, args in column_runs(n):
        rc, out, err = run_bytes(*args, limit_mb=LIMIT_MB)
        check(rc == 3 and b"internal error" not in err and f"column {n}".encode() in err and b"missing" in err,
              f"{what} {n}: the row lacks the column (exit 3, missing), in {LIMIT_MB} MB: {rc} {err[-200:]!r}")
    # and as a status, the rest of the file converted
    rc, out, err = batch("--threads", "2", "--from", "quat-xyzw", "--to", "rotvec", "--no-header", "--on-error", "nan",
                         "--keep", n, stdin=b"0,0,0,1\n0,0,1,0\n", limit_mb=LIMIT_MB)
    check(rc == 0 and [b[-1] for b in lines_of(out)] == ["missing_column"] * 2,
          f"--keep {n} --on-error nan: status missing_column: {rc} {out!r} {err[-200:]!r}")
for n in unreachable:
    for what, args in column_runs(n):
        rc, out, err = run_bytes(*args, limit_mb=LIMIT_MB)
        check(rc == 2 and f"column {n} cannot exist".encode() in err and str(MAXF).encode() in err and out == b"",
              f"{what} {n}: a usage error naming the largest column (exit 2): {rc} {err[-300:]!r}")
    # with a header, any number beyond its columns is refused as such
    rc, out, err = batch("--threads", "2", "--from", "quat-xyzw", "--to", "rotvec", "--columns", f"{n},2,3,4",
                         header_file, limit_mb=LIMIT_MB)
    check(rc == 2 and b"does not exist; the header has 5 columns" in err, f"--columns {n} with a header: {err!r}")
for bad in ("0", "-1", "1.5", "1e3", "+3"):
    rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", "--no-header", "--columns", f"{bad},1,2,3", one_line)
    check(rc == 2 and b"internal error" not in err, f"--columns {bad}: a usage error: {rc} {err!r}")
# A wide line (200000 fields): far columns, in any order, are the right fields.
wide = b",".join(str(i).encode() for i in range(1, 200001)) + b"\n"
rc, out, err = batch("--threads", "2", "--from", "rotvec", "--to", "rotvec", "--no-header", "--columns", "200000,1,2",
                     "--keep", "199999,3", "--on-error", "nan", stdin=wide, limit_mb=LIMIT_MB)
check(rc == 0 and out.startswith(b"199999,3,"), f"columns 200000, 199999 of a wide line: {out[:40]!r} {err[-200:]!r}")

# ---- 3. the byte order mark ---------------------------------------------------------------------

BOM = b"\xef\xbb\xbf"
for block in ("1", "2", "3", "4", "1048576"):
    bb = ["--block-bytes", block]
    rc, out, err = batch("--from", "quat-xyzw", "--to", "quat-wxyz", "--no-header", *bb, stdin=BOM + b"0,0,0,1\n0,0,1,0\n")
    check(rc == 0 and out == b"1,0,0,0\n0,0,0,1\n", f"BOM without a header, blocks of {block}: {rc} {out!r} {err!r}")
    rc, out, err = batch("--from", "quat-xyzw", "--to", "quat-wxyz", *bb, stdin=BOM + b"qx,qy,qz,qw\r\n0,0,0,1\r\n")
    check(rc == 0 and out == b"qw,qx,qy,qz\n1,0,0,0\n", f"BOM with a header, blocks of {block}: {rc} {out!r} {err!r}")
    rc, out, err = batch("--from", "quat-xyzw", "--to", "quat-wxyz", "--no-header", "--keep", "1", *bb,
                         stdin=BOM + b"0,0,0,1\n")
    check(rc == 0 and out == b"0,1,0,0,0\n", f"BOM not in a kept first field, blocks of {block}: {out!r}")
rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", "--no-header", stdin=BOM + b"\n\n0,0,0,1\n")
check(rc == 0 and out == b"0,0,0\n", f"BOM, then empty lines: {rc} {out!r} {err!r}")
rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", "--no-header", "--on-error", "nan",
                     stdin=BOM + b"x,0,0,1\n")
check(b"line 1, column 1: 'x' is not a number" in err, f"BOM, then a bad first field: the field without it: {err!r}")
rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", stdin=BOM)
check(rc == 3 and b"the input is empty" in err, f"a BOM alone with a header expected: empty input: {rc} {err!r}")
rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", "--no-header", stdin=BOM)
check(rc == 0 and out == b"", f"a BOM alone without a header: no rows: {rc} {out!r} {err!r}")
# Only at the start: a BOM in line 2 is text (and shown so).
rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", "--no-header", stdin=b"0,0,0,1\n" + BOM + b"0,0,0,1\n")
check(rc == 3 and b"line 2, column 1: '\\u{feff}0' is not a number" in err, f"BOM in line 2: {err!r}")
for no_header in (True, False):
    src = BOM + (b"" if no_header else b"qx,qy,qz,qw\n") + b"0,0,0,1\n0,0,0.6,0.8\n"
    p = write("bom.csv", src)
    svg = os.path.join(TMP, "bom.svg")
    rc, out, err = run_bytes("plot", "--from", "quat-xyzw", "--to", "rotvec", *(["--no-header"] if no_header else []),
                             p, "-o", svg)
    check(rc == 0 and os.path.exists(svg), f"plot of a BOM file, header {not no_header}: {rc} {err!r}")
    if os.path.exists(svg):
        os.remove(svg)
rc, out, err = run_bytes("plot", "--from", "quat-xyzw", "--to", "rotvec", "--no-header", "--time", "1", "--columns",
                         "2,3,4,5", "-o", os.path.join(TMP, "t.svg"), stdin=BOM + b"0.5,0,0,0,1\n1,0,0,0,1\n")
check(rc == 0, f"plot --time in column 1 after a BOM: {rc} {err!r}")

# ---- 4. bytes in messages -----------------------------------------------------------------------

NUMBER = b" is not a number (expected a decimal such as 0.5, -2 or 1e-3)"
# (field bytes, how the message shows them)
hostile = [
    (b"0\x001", b"0\\x001"), (b"\x00", b"\\x00"), (b"1\x01", b"1\\x01"), (b"\x1b[31m1", b"\\x1b[31m1"),
    (b"1\x7f", b"1\\x7f"), (b"1\r2", b"1\\x0d2"), (b"1\t2", b"1\\x092"), (b"\xff1", b"\\xff1"),
    (b"1\xc3", b"1\\xc3"), (b"\xc0\x80", b"\\xc0\\x80"), (b"\xed\xa0\x80", b"\\xed\\xa0\\x80"),
    (b"\xf4\x90\x80\x80", b"\\xf4\\x90\\x80\\x80"), ("1\u202e2".encode(), b"1\\u{202e}2"),
    ("\u200b1".encode(), b"\\u{200b}1"), ("1\u00852".encode(), b"1\\u{0085}2"), ("é1".encode(), "é1".encode()),
    (b"1\\x00", b"1\\\\x00"),
]
names = [b"qx", b"qy", b"qz", b"qw"]
for col in range(4):
    for field, shown in hostile:
        row = [b"0", b"0", b"0", b"1"]
        row[col] = field
        src = b"qx,qy,qz,qw\n" + b",".join(row) + b"\n"
        want = b"line 2, column %d (%s): '%s'%s\n" % (col + 1, names[col], shown, NUMBER)
        rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", stdin=src)
        check(rc == 3 and err == b"rotkit: error: " + want, f"field {field!r} in column {col + 1}: {err!r}")
        rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", "--on-error", "skip", stdin=src)
        check(rc == 0 and err.endswith(b"the first, line 2, " + want[len(b"line 2, "):]),
              f"field {field!r} in column {col + 1}, skip note: {err!r}")
# in a header name (the label of the column), and in a row without a header
for name, shown in hostile[:8]:
    src = b"qx,qy," + name + b",qw\n0,0,x,1\n"
    rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", "--columns", "1,2,3,4", stdin=src)
    check(rc == 3 and err == b"rotkit: error: line 2, column 3 (" + shown + b"): 'x'" + NUMBER + b"\n",
          f"header name {name!r}: {err!r}")
    rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", "--columns", "qx,nope,qz,qw", stdin=src)
    check(rc == 2 and b"(its columns: qx, qy, " + shown + b", qw)" in err, f"header name {name!r} listed: {err!r}")
rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", "--no-header", stdin=b"0,\x00,0,1\n")
check(err == b"rotkit: error: line 1, column 2: '\\x00'" + NUMBER + b"\n", f"NUL without a header: {err!r}")
# a too-large number, a missing column and a non-rotation after hostile bytes elsewhere in the line
rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", "--keep", "5", stdin=b"a,b,c,d,e\n1e999,0,0,1,\x00\n")
check(rc == 3 and b"'1e999' is too large" in err, f"too large: {err!r}")
rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", "--no-header", "--columns", "2,3,4,5", "--keep", "1",
                     stdin=b"\x00a,0,0\n")
check(rc == 3 and b"column 4: missing; the row has 3 columns" in err, f"missing after a NUL: {err!r}")
# a long field: its first bytes and its length
rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", "--no-header", stdin=b"\x00" * 1000 + b",0,0,1\n")
check(rc == 3 and b"'" + b"\\x00" * 80 + b"... (1000 bytes)'" + NUMBER in err, f"a long field: {err[:120]!r}...")
rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", "--no-header", stdin="é".encode() * 100 + b",0,0,1\n")
check(rc == 3 and "'" .encode() + "é".encode() * 40 + b"... (200 bytes)'" in err, f"a long UTF-8 field cut between characters")
# plot's time field
rc, out, err = run_bytes("plot", "--from", "quat-xyzw", "--to", "rotvec", "--time", "t", "--columns", "2,3,4,5", "-o", os.path.join(TMP, "x.svg"),
                         stdin=b"t,qx,qy,qz,qw\n1\x002,0,0,0,1\n")
check(rc == 3 and b"column 1 (t): '1\\x002' is not a finite number\n" in err, f"plot --time field with NUL: {err!r}")
# file names and arguments (argv cannot hold a NUL; other bytes it can)
rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", os.path.join(TMP.encode(), b"no\x01such\xff.csv"))
check(rc == 2 and b"no\\x01such\\xff.csv': No such file" in err, f"a file name with control bytes: {err!r}")
os.mkdir(os.path.join(TMP, "dir\x1b"))
rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", os.path.join(TMP, "dir\x1b"))
check(rc == 2 and b"dir\\x1b' is a directory" in err, f"a directory name with ESC: {err!r}")
rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", "--columns", b"q\x01x,qy,qz,qw", stdin=b"qx,qy,qz,qw\n")
check(rc == 2 and b"no column 'q\\x01x' in the header" in err, f"a --columns name with a control byte: {err!r}")
rc, out, err = batch("--from", "quat-xyzw", "--to", "rotvec", "--no-header", "--keep", b"\xff", stdin=b"0,0,0,1\n")
check(rc == 2 and b"'\\xff' is a column name, but the input has no header" in err, f"a --keep name not UTF-8: {err!r}")

# An empty value (an unset shell variable) for a flag that takes columns is refused, in batch
# and plot alike: it read as the flag not given.
for cmd, flag in [("batch", "--columns"), ("batch", "--keep"), ("plot", "--columns"), ("plot", "--time")]:
    extra = ["-o", os.path.join(TMP, "empty.svg")] if cmd == "plot" else []
    rc, out, err = run_bytes(cmd, "--from", "quat-xyzw", "--to", "rotvec", flag, "", *extra, stdin=b"qx,qy,qz,qw\n0,0,0,1\n")
    check(rc == 2 and flag.encode() in err and b"the value is empty" in err and out == b"",
          f"{cmd} {flag} '': refused: {rc} {err!r}")

finish()
