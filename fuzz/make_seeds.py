#!/usr/bin/env python3
"""Writes the seed corpus of the rotkit fuzz targets: fuzz/corpus/<target>/<name>.

Each seed is a small, named input in the byte layout its target reads (see the comment at
the top of fuzz/<target>.cpp): a mode byte, maybe a sequence/policy byte, then raw
little-endian doubles. The seeds cover the rows of docs/bad-input.md (zero, NaN, Inf,
subnormal, huge, norm-2 quaternions; reflections, rank-deficient and noisy matrices;
malformed sequences; huge and non-finite angles) and one regression seed per finding of
the fuzzers (names starting with "regress-"). Run from anywhere: python3 fuzz/make_seeds.py
"""
import math
import os
import shutil
import struct

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")
NAN, INF = float("nan"), float("inf")
SUB = 5e-324 * 2**40   # a subnormal (~5.4e-312)
HUGE = 1e300
DMAX = 1.7976931348623157e308


def d(*xs):
    return b"".join(struct.pack("<d", x) for x in xs)


def u16(x):
    return struct.pack("<H", x)


def quat_axis(angle, axis):
    q = [math.cos(angle / 2), 0.0, 0.0, 0.0]
    q[1 + axis] = math.sin(angle / 2)
    return q


def write(target, seeds):
    path = os.path.join(ROOT, target)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    for name, data in seeds.items():
        with open(os.path.join(path, name), "wb") as f:
            f.write(data)


I = [1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0]
c, s = math.cos(0.7), math.sin(0.7)
RZ = [c, -s, 0, s, c, 0, 0, 0, 1.0]  # row-major doesn't matter for validity: Rz or Rzᵀ

# --- sequence parser -------------------------------------------------------------------
seq = {f"valid-{n}": n.encode() for n in
       ["XYZ", "YZX", "ZXY", "XZY", "ZYX", "YXZ", "ZXZ", "XYX", "YZY", "ZYZ", "XZX", "YXY",
        "xyz", "yzx", "zxy", "xzy", "zyx", "yxz", "zxz", "xyx", "yzy", "zyz", "xzx", "yxy"]}
seq.update({
    "empty": b"", "short": b"ZY", "long": b"ZYXZ", "mixed-case": b"zYx", "repeat": b"ZZY",
    "repeat-last": b"xyy", "letters": b"abc", "space": b"Z X", "utf8-greek-chi": "ZYΧ".encode(),
    "very-long": b"ZYX" * 40, "quote-backslash": b'"\\Z', "newline": b"ZY\n",
    "regress-embedded-nul": b"\x0a\x00\x01",  # what() was cut at the NUL byte
})
write("fuzz_euler_sequence", seq)

# --- checked construction and nearest ---------------------------------------------------
mat = {
    "identity": b"\x00" + d(*I), "rz": b"\x00" + d(*RZ),
    "reflection": b"\x00" + d(-1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0),
    "zero": b"\x00" + d(*[0.0] * 9), "nan-entry": b"\x00" + d(NAN, *I[1:]),
    "inf-entry": b"\x00" + d(*I[:4], INF, *I[5:]),
    "rank-1": b"\x00" + d(1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0),
    "rank-2": b"\x00" + d(1.0, 0, 0, 0, 1.0, 0, 0, 0, 0.0),
    "scaled-2": b"\x00" + d(*[2 * x for x in I]),
    "subnormal-identity": b"\x00" + d(*[SUB * x for x in I]),
    "huge-rotation": b"\x00" + d(*[1e200 * x for x in RZ]),
    "huge-reflection": b"\x00" + d(*[-1e200 * x for x in RZ]),
    # found by fuzz_matrix: det overflowed to NaN (inf − inf), and the reflection was returned
    "regress-reflection-det-nan": b"\x00" + d(-1.0217504042164644e+178, -1.0582140828342267e+178, -1.0583553036438193e+178,
                                               -1.0583553036438193e+178, -1.0583553036438193e+178, -1.0344135426501963e+178,
                                               -1.0583553036438193e+178, -1.0583553036438193e+178, 1.126e-321),
    "defect-1e-12": b"\x00" + d(1 + 1e-12, *I[1:]),
    "defect-1e-14": b"\x00" + d(1 + 1e-14, *I[1:]),
    "defect-1e-3": b"\x00" + d(1.001, 0.0005, 0, -0.0003, 0.999, 0.0002, 0, 0.0001, 1.0),
}
for k in (0, 10, 20, 40, 45, 47, 50, 60):  # noise 2^-k: 1 ... 1e-18, around 128 eps = 2^-45.8
    mat[f"noise-2^-{k}"] = b"\x01" + d(0.9, 0.1, -0.3, 0.2) + bytes([k]) + bytes(range(7, 25))
for what, name in enumerate(["flip-column", "zero-column", "copy-column", "scale-column"]):
    mat[name] = b"\x02" + d(0.9, 0.1, -0.3, 0.2) + bytes([1, what]) + d(3.0)
write("fuzz_matrix", mat)

# --- Euler angles both ways -------------------------------------------------------------
eul = {}
quats = {"unit": [0.5, 0.5, 0.5, 0.5], "norm-2": [2.0, 0, 0, 0], "zero": [0.0] * 4,
         "nan": [NAN, 0, 0, 0], "inf": [INF, 0, 0, 0], "subnormal": [SUB, 0, SUB, 0],
         "huge": [DMAX, DMAX, 0, 0], "lock-zyx": quat_axis(math.pi / 2, 1),
         "near-unit-100eps": [1 + 100 * 2.2e-16, 0, 0, 0],
         "regress-subnormal-norm": [SUB * 1e-10, 0, 0, 0],  # normalized() returned NaN
         # ‖q‖ − 1 = 2.8477e-14, a fraction of an ulp beyond 128 eps, passes the double check
         "regress-norm-at-tolerance": [0.5, 0.500000000000057, 0.5, 0.5]}
for name, q in quats.items():
    eul[f"q-{name}"] = bytes([0, 4, 0]) + d(*q)
angles = {"ordinary": [0.3, -0.7, 1.2], "nan": [NAN, 0, 0], "inf": [0, INF, 0],
          "huge-1e300": [HUGE, -HUGE, 1e300 / 3], "subnormal": [SUB, SUB, SUB],
          "max": [DMAX, DMAX, DMAX], "lock": [0.4, math.pi / 2, -0.2]}
for name, a in angles.items():
    for seqbyte in (4, 6):  # ZYX, ZXZ
        eul[f"angles-{name}-{seqbyte}"] = bytes([1, seqbyte, 1]) + d(*a)
for k in (0, 26, 52, 60, 200, 1000):
    for lock_side in (0, 1):
        eul[f"lock-k{k}-{lock_side}"] = bytes([2, 4, k % 2, lock_side]) + u16(k) + bytes(range(40, 46))
        eul[f"lock-proper-k{k}-{lock_side}"] = bytes([2, 6, 0, lock_side]) + u16(k) + bytes(range(50, 56))
eul["matrix-rotation"] = bytes([3, 16, 0]) + d(*RZ)
eul["matrix-noisy"] = bytes([3, 16, 1]) + d(1.001, 0.0005, 0, -0.0003, 0.999, 0.0002, 0, 0.0001, 1.0)
write("fuzz_to_euler", eul)

# --- rotation vectors and axis-angle ------------------------------------------------------
rv = {}
vecs = {"small": [0.1, -0.2, 0.3], "pi": [math.pi, 0, 0], "zero": [0.0] * 3, "nan": [NAN, 0, 0],
        "inf": [0, 0, -INF], "subnormal": [SUB, -SUB, SUB], "huge": [HUGE, HUGE, 0],
        "regress-length-overflows": [DMAX, DMAX, DMAX]}  # exp returned NaN
for name, v in vecs.items():
    rv[f"vec-{name}"] = b"\x00" + d(*v)
for name, q in {"unit": [0.5, 0.5, 0.5, 0.5], "pi": [0.0, 1.0, 0, 0], "near-pi": [1e-9, 1.0, 0, 0],
                "regress-pi-w-tiny": [4.4e-258, -0.7071067811876081, -0.7071067811854869, 0],
                "subnormal": [SUB, SUB, 0, 0]}.items():
    rv[f"quat-{name}"] = b"\x01" + d(*q)
for name, (axis, angle) in {"unit-axis": ([0, 0, 1.0], 0.5), "axis-norm-2": ([0, 0, 2.0], 0.5),
                            "angle-huge": ([1.0, 0, 0], HUGE), "angle-nan": ([1.0, 0, 0], NAN),
                            "zero-axis": ([0.0, 0, 0], 1.0),
                            # angle·axis rounded differently by the three axis-angle paths
                            "regress-huge-angle-near-unit-axis": ([1.000000000000007, 4.0474e-320, 4.450419067226172e-308],
                                                                  5.823949171945637e+252),
                            # ‖axis‖ rounds to 1 + 128 eps (accepted) but is 3e-18 longer
                            "regress-axis-norm-at-tolerance": ([2.5665515338002542e-09, 1.0000000000000284, 0], 0.0)}.items():
    rv[f"axis-{name}"] = b"\x02" + d(*axis, angle)
rv["matrix-rz"] = b"\x03" + d(*RZ)
write("fuzz_rotvec", rv)

# --- slerp -----------------------------------------------------------------------------------
sl = {}
q0, q1 = [0.9, 0.1, -0.3, 0.2], [0.1, 0.7, 0.2, -0.5]
for name, t in {"t-0": 0.0, "t-1": 1.0, "t-half": 0.5, "t-neg": -0.5, "t-nan": NAN, "t-inf": INF,
                "t-huge": 1e300, "regress-t-overflows": 1e308}.items():  # slerp returned NaN
    sl[name] = b"\x00" + d(*q0, *q1, t)
sl["grid"] = b"\x01" + d(*q0, *q1) + u16(12345)
sl["nearly-equal"] = b"\x02" + d(*q0, *q1) + bytes([50]) + d(0.3, -0.2, 0.1) + d(0.25)
sl["nearly-antipodal"] = b"\x03" + d(*q0, *q1) + bytes([50]) + d(0.3, -0.2, 0.1) + d(0.75)
write("fuzz_slerp", sl)

# --- the command-line tool ---------------------------------------------------------------------
cli = {}
for name, tok in {"int": "2", "neg": "-0.5", "plus": "+1.5", "exp": "1e-3", "dot": ".5", "trail-dot": "1.",
                  "nan": "nan", "inf": "-inf", "overflow": "1e999", "underflow": "1e-400", "hex": "0x1p3",
                  "comma": "1,5", "space": " 1", "junk": "1.5x", "empty": "", "plus-minus": "+-1",
                  "nan-payload": "nan(123)", "exp-no-digits": "1e"}.items():
    cli[f"num-{name}"] = b"\x00" + tok.encode()
lines = {
    "euler-to-matrix": "convert --from euler-ZYX --to matrix,quat-wxyz --deg 30 45 60",
    "quat-to-all-json": "convert --from quat-xyzw --to all --json -- 0 0 -0.7071067811865476 0.7071067811865476",
    "matrix-project": "convert --from matrix --to euler-ZYX --deg --project 0.866 -0.5 0 0.5 0.866 0 0 0 1",
    "matrix-reflection": "convert --from matrix --to rpy -1 0 0 0 1 0 0 0 1",
    "quat-norm-2": "convert --from quat-wxyz --to matrix 2 0 0 0",
    "quat-zero-normalize": "convert --from quat-wxyz --to matrix --normalize 0 0 0 0",
    "bad-sequence": "convert --from euler-ZZX --to matrix 1 2 3",
    "too-few": "convert --from rotvec --to matrix 1 2",
    "unknown-option": "convert --from rotvec --to matrix --frobnicate 1 2 3",
    "negative-dot": "convert --from rotvec --to matrix -.5 0 0",
    "neg-inf": "convert --from rotvec --to matrix -inf 0 0",
    "help": "--help", "convert-help": "convert --help", "nothing": "",
    "gimbal": "convert --from rpy --to euler-ZYX --deg --gimbal-policy zero-third 10 90 20",
    "rates": "rates --help",
}
for name, line in lines.items():
    cli[f"argv-{name}"] = b"\x01" + line.replace(" ", "\n").encode()
for f, n in enumerate([9, 4, 4, 3, 4, 3, 3, 3]):
    vals = [1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0][:n] if f == 0 else [0.5, 0.5, 0.5, 0.5][:n] if f in (1, 2) else [0.3, -0.2, 1.1, 0.4][:n]
    cli[f"convert-{f}"] = bytes([2, f, 0]) + d(*vals)
    cli[f"convert-{f}-deg-project-normalize"] = bytes([2, f, 7]) + d(*[2 * v for v in vals])
cli["convert-huge-angles"] = bytes([2, 5, 0]) + d(HUGE, -HUGE, 1e308)
cli["convert-nan"] = bytes([2, 3, 0]) + d(NAN, 0, 0)
cli["convert-subnormal-quat"] = bytes([2, 1, 4]) + d(SUB, 0, 0, 0)
write("fuzz_cli", cli)

# fuzz_csv: mode byte (delimiter, block size, a far kept column), value and kept column selectors, the file.
csv = {
    "quat-header": bytes([0x10, 0x1f, 0x05]) + b"t,qx,qy,qz,qw\n0.5,0,0,0,1\n1,0,0,0.7071067811865476,0.7071067811865476\n",
    "quoted-crlf": bytes([0x08, 0x0b, 0x01]) + b'"a,b",1.5\r\n"x""y",-2e-3\r\n\r\n 3 ,"4"\n',
    "tabs-bad": bytes([0x15, 0x0f, 0x06]) + b"1\tnan\t1e999\n\t\tx\n+.5\t-0\t",
    "tiny-blocks": bytes([0x01, 0x1f, 0x0a]) + b"1,2,3,4,5\n6,7\n\n8,9,10,11,12,13\n",
    # a byte order mark split over blocks of 2 bytes, NUL and non-UTF-8 bytes, a far kept column
    "bom-nul-far": bytes([0x44, 0x1f, 0x05]) + b"\xef\xbb\xbf0,0\x00,0,1\n\xff,\xc3,\xe2\x80\xae,1\n",
}
write("fuzz_csv", csv)

print("seeds written to", ROOT)
