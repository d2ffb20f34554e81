#!/usr/bin/python3
"""Generates the series coefficients of include/rotkit/detail/kernels/so3.hpp (so3_series):
exact rationals rounded to 64-bit-significand hex literals (long double; double and float
round them again), as many terms as reach 2^-66 relative at theta = 1 (long double's eps is
2^-63), the threshold of the series branch.

  a(t) = (1 - cos t)/t^2         = sum_k (-1)^k t^(2k) / (2k+2)!
  b(t) = (t - sin t)/t^3         = sum_k (-1)^k t^(2k) / (2k+3)!
  c(t) = (1 - (t/2)cot(t/2))/t^2 = sum_{k>=1} |B_2k| t^(2k-2) / (2k)!     (B: Bernoulli numbers)
"""
from fractions import Fraction as F
from math import factorial


def bernoulli(n):
    a, out = [F(0)] * (n + 1), []
    for m in range(n + 1):
        a[m] = F(1, m + 1)
        for j in range(m, 0, -1):
            a[j - 1] = j * (a[j - 1] - a[j])
        out.append(a[0])
    return out


def hex64(x):
    """x rounded to a 64-bit significand, as a C hex literal with the L suffix."""
    if x == 0:
        return "0.0L"
    s = "-" if x < 0 else ""
    x = abs(x)
    e = 0
    while x >= 2:
        x /= 2
        e += 1
    while x < 1:
        x *= 2
        e -= 1
    m = round(x * 2**63)  # 1.xxx with 63 fraction bits
    if m == 2**64:
        m //= 2
        e += 1
    frac = m - 2**63
    return f"{s}0x1.{frac << 1:016x}p{e}L"  # 63 bits -> 64 bits of hex digits (last bit 0)


B = bernoulli(60)
series = {
    "a": [F((-1) ** k, factorial(2 * k + 2)) for k in range(20)],
    "b": [F((-1) ** k, factorial(2 * k + 3)) for k in range(20)],
    "c": [abs(B[2 * k]) / factorial(2 * k) for k in range(1, 25)],
}
for name, co in series.items():
    value = sum(co)
    n = next(i for i in range(len(co)) if abs(co[i]) / abs(value) < F(1, 2**66))
    print(f"// {name}: {n} terms, first omitted {float(abs(co[n]) / value):.1e} relative at t = 1")
    print("{" + ", ".join(hex64(c) for c in co[:n]) + "}")
