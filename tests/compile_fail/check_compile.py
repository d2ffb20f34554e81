#!/usr/bin/env python3
"""Compile-outcome test: compiles SOURCE with -DCASE_<NAME> and checks the outcome.

usage: check_compile.py CXX SOURCE CASE (pass|fail) [REGEX] -- [compiler flags...]

'pass' requires the compilation to succeed. 'fail' requires it to fail AND the compiler's
output to match REGEX (so that an unrelated error, e.g. a typo or a missing header, does not
count as the expected rejection).
"""
import re
import subprocess
import sys


def main(argv):
    sep = argv.index("--")
    head, flags = argv[:sep], argv[sep + 1:]
    cxx, src, case, expect = head[:4]
    regex = head[4] if len(head) > 4 else None
    cmd = [cxx, "-std=c++17", "-fsyntax-only", f"-DCASE_{case}", *flags, src]
    res = subprocess.run(cmd, capture_output=True, text=True)
    out = res.stdout + res.stderr
    if expect == "pass":
        if res.returncode != 0:
            print(f"FAIL: case {case} (positive control) did not compile:\n{' '.join(cmd)}\n{out}")
            return 1
        print(f"PASS: case {case} compiles")
        return 0
    if res.returncode == 0:
        print(f"FAIL: case {case} compiled, but mismatched frames must be rejected:\n{' '.join(cmd)}")
        return 1
    if regex and not re.search(regex, out):
        print(f"FAIL: case {case} was rejected, but not with the expected message /{regex}/:\n{out}")
        return 1
    first = next((l for l in out.splitlines() if "static assertion failed" in l or "static_assert" in l), "")
    print(f"PASS: case {case} rejected: {first.strip()}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
