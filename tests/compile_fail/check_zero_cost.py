#!/usr/bin/env python3
"""Zero-cost check for rotkit's typed frames (include/rotkit/typed.hpp).

Compiles zero_cost.cpp to assembly (-O2) with each given compiler and compares every
plain_X / typed_X function pair:
  * identical  — the same instruction sequence (local labels normalized);
  * equivalent — same number of instructions, same arithmetic and control-flow
                 instructions (mul/add/sub/div/sqrt/fma, calls, jumps, ret) as multisets;
                 only register choice / order of data moves differ.
The test fails if any pair is neither, i.e. if the typed layer adds work. With
--require-identical COMPILER it also fails unless that compiler's pairs are all identical.

usage: check_zero_cost.py SOURCE -I... [-I...] --compiler CXX [--compiler CXX2]
                          [--require-identical CXX]
"""
import collections
import re
import shutil
import subprocess
import sys

ARITH = re.compile(r"^v?(mul|add|sub|div|sqrt|fmadd|fmsub|fnmadd|fnmsub|vfmadd|vfmsub|vfnmadd|call|j[a-z]+|ret)")


def functions(asm):
    out, name = {}, None
    for line in asm.splitlines():
        m = re.match(r"^(plain_\w+|typed_\w+):", line)
        if m:
            name = m.group(1)
            out[name] = []
            continue
        if name is None:
            continue
        t = line.strip()
        if t.startswith(".size") or t == ".cfi_endproc":
            name = None
            continue
        if not t or t.startswith(".") or t.endswith(":") or t.startswith("#"):
            continue
        out[name].append(re.sub(r"\.L\w+", ".L", t))
    return out


def main(argv):
    src, incs, compilers, strict = None, [], [], []
    it = iter(argv)
    for a in it:
        if a.startswith("-I"):
            incs.append(a)
        elif a == "--compiler":
            compilers.append(next(it))
        elif a == "--require-identical":
            strict.append(next(it))
        else:
            src = a
    failed = False
    for cxx in compilers:
        if shutil.which(cxx) is None:
            print(f"{cxx}: not found, skipped")
            if cxx in strict:
                failed = True
            continue
        cmd = [cxx, "-std=c++17", "-O2", "-DNDEBUG", "-fno-asynchronous-unwind-tables", "-S", "-o", "-", *incs, src]
        res = subprocess.run(cmd, capture_output=True, text=True)
        if res.returncode != 0:
            print(" ".join(cmd))
            print(res.stderr)
            return 1
        fns = functions(res.stdout)
        pairs = sorted(n[len("plain_"):] for n in fns if n.startswith("plain_"))
        if not pairs:
            print(f"{cxx}: no plain_/typed_ functions found")
            return 1
        print(f"{cxx}:")
        for p in pairs:
            a, b = fns[f"plain_{p}"], fns.get(f"typed_{p}", [])
            ops_a = collections.Counter(x.split()[0] for x in a if ARITH.match(x.split()[0]))
            ops_b = collections.Counter(x.split()[0] for x in b if ARITH.match(x.split()[0]))
            if a == b:
                verdict = "identical"
            elif len(a) == len(b) and ops_a == ops_b:
                verdict = "equivalent (same count and arithmetic; data moves scheduled differently)"
                if cxx in strict:
                    failed = True
                    verdict += "  <-- must be identical"
            else:
                verdict = f"DIFFERENT: typed adds work (arith plain {dict(ops_a)} typed {dict(ops_b)})"
                failed = True
            print(f"  {p:16s} {len(a):4d} vs {len(b):4d} instructions: {verdict}")
    print("FAIL" if failed else "PASS: the typed layer costs nothing")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
