#!/usr/bin/python3
"""Generates tests/unit/scipy_interp_reference.hpp: scipy 1.10 reference values for
test_spline.cpp (RotationSpline: rotations, angular rates, angular accelerations) and
test_mean.cpp (Rotation.mean with weights).

Run with Debian's interpreter (it has numpy and scipy 1.10):

    /usr/bin/python3 tests/unit/gen_scipy_interp_reference.py > tests/unit/scipy_interp_reference.hpp

Every number is printed with repr() (shortest round-trip), so the C++ side reads exactly the
doubles scipy produced. The inputs are drawn from fixed seeds; key rotations are stored as
the quaternions scipy used (scalar last, xyzw), so the C++ test needs no Euler conversion.

Two scipy runs per spline case:
  default    RotationSpline as shipped: its solve for the key rates stops when the change is
             below 1e-9 (1 + |rate|) or after 10 iterations;
  converged  the same class with MAX_ITER = 200, TOL = 1e-15 (class attributes of scipy's
             RotationSpline, overridden in a subclass): scipy's algorithm run to rounding.
The script also checks that scipy's rates are body-frame angular velocities (R(t)ᵀ R(t + δ) ≈
Exp(w δ)) and stops if not.
"""
import sys

import numpy as np
import scipy
from scipy.spatial.transform import Rotation, RotationSpline


class ConvergedSpline(RotationSpline):
    MAX_ITER = 200
    TOL = 1e-15


def rand_rotvec(rng, max_angle):
    v = rng.normal(size=3)
    v /= np.linalg.norm(v)
    return v * rng.uniform(0.3 * max_angle, max_angle)


def chain(rng, n, max_angle):
    r = [Rotation.from_rotvec(rng.normal(size=3))]
    for _ in range(n - 1):
        r.append(r[-1] * Rotation.from_rotvec(rand_rotvec(rng, max_angle)))
    return Rotation.concatenate(r)


def query_times(times, rng, n_inner=40):
    t0, tn = times[0], times[-1]
    inner = np.sort(rng.uniform(t0, tn, n_inner))
    outside = [t0 - 0.3 * (times[1] - times[0]), tn + 0.3 * (times[-1] - times[-2])]
    return np.concatenate([times, inner, outside])


def spline_cases():
    rng = np.random.default_rng(20261217)
    cases = []
    # scipy's documentation example.
    times = np.array([0.0, 10.0, 20.0, 40.0])
    angles = [[-10, 20, 30], [0, 15, 40], [-30, 45, 30], [20, 45, 90]]
    cases.append(("doc_example", times, Rotation.from_euler("XYZ", angles, degrees=True)))
    # Eight keys, uneven spacing, segment angles up to 1.5 rad.
    times = np.concatenate([[0.0], np.cumsum(rng.uniform(0.2, 2.0, 7))])
    cases.append(("random8", times, chain(rng, 8, 1.5)))
    # Two keys: constant-rate slerp.
    cases.append(("two_keys", np.array([1.0, 3.5]), chain(rng, 2, 2.0)))
    # Small segment angles (1e-5 .. 1e-3 rad): scipy's series threshold (1e-4) inside.
    times = np.concatenate([[0.0], np.cumsum(rng.uniform(0.5, 1.5, 5))])
    cases.append(("small_angles", times, chain(rng, 6, 1e-3)))
    # Large segment angles (up to 3 rad), strongly uneven spacing.
    times = np.array([0.0, 1.0, 1.3, 3.0, 3.4])
    cases.append(("large_angles", times, chain(rng, 5, 3.0)))
    # Many keys (30), moderate angles.
    times = np.concatenate([[0.0], np.cumsum(rng.uniform(0.05, 0.3, 29))])
    cases.append(("many_keys", times, chain(rng, 30, 0.8)))
    out = []
    for name, times, rots in cases:
        ts = query_times(times, rng)
        sd, sc = RotationSpline(times, rots), ConvergedSpline(times, rots)
        check_body_frame(sc, times)
        out.append(dict(name=name, times=times, keys=rots.as_quat(), ts=ts,
                        q_d=sd(ts).as_quat(), w_d=sd(ts, 1), a_d=sd(ts, 2),
                        q_c=sc(ts).as_quat(), w_c=sc(ts, 1), a_c=sc(ts, 2)))
    return out


def check_body_frame(s, times):
    for t in np.linspace(times[0], times[-1], 7)[1:-1]:
        d = 1e-6
        body = (s(t - d).inv() * s(t + d)).as_rotvec() / (2 * d)
        w = s(t, 1)
        if np.linalg.norm(body - w) > 1e-6 * (1 + np.linalg.norm(w)):
            sys.exit("scipy's RotationSpline rate is not the body-frame angular velocity at t = %r" % t)


def mean_cases():
    rng = np.random.default_rng(1217)
    out = []
    # Clustered (within ~0.5 rad of a centre), random weights.
    c = Rotation.from_rotvec(rng.normal(size=3))
    r = c * Rotation.from_rotvec(np.array([rand_rotvec(rng, 0.5) for _ in range(10)]))
    out.append(("clustered", r.as_quat(), rng.uniform(0.1, 3.0, 10)))
    # Spread over SO(3), random weights.
    out.append(("spread", Rotation.random(7, random_state=5).as_quat(), rng.uniform(0.0, 2.0, 7)))
    # Equal weights, signs of half the quaternions flipped (the mean must not notice).
    q = (c * Rotation.from_rotvec(np.array([rand_rotvec(rng, 1.0) for _ in range(9)]))).as_quat()
    q[::2] *= -1
    out.append(("flipped_signs", q, np.ones(9)))
    # Some zero weights.
    q = Rotation.random(6, random_state=11).as_quat()
    out.append(("zero_weights", q, np.array([1.0, 0.0, 2.0, 0.0, 0.5, 1.5])))
    res = []
    for name, q, w in out:
        m = Rotation.from_quat(q).mean(weights=w).as_quat()
        res.append(dict(name=name, q=q, w=w, mean=m))
    return res


def arr(a):
    a = np.atleast_1d(np.asarray(a, dtype=float))
    return "{" + ", ".join(repr(float(x)) for x in a.ravel()) + "}"


def main():
    print("// Generated by tests/unit/gen_scipy_interp_reference.py with scipy %s, numpy %s. Do not edit:"
          % (scipy.__version__, np.__version__))
    print("// rerun the script (see its docstring). Quaternions scalar last (x, y, z, w), rates in rad/s,")
    print("// accelerations in rad/s², arrays flattened row after row.")
    print("#pragma once\n#include <vector>\n\nnamespace scipy_ref {\n")
    print("struct SplineCase {\n  const char* name;\n  std::vector<double> times, keys_xyzw, ts;")
    print("  // default scipy (solve stops at 1e-9 or 10 iterations) and scipy converged to rounding")
    print("  std::vector<double> q_default, w_default, a_default, q_converged, w_converged, a_converged;\n};\n")
    print("inline const std::vector<SplineCase>& spline_cases() {\n  static const std::vector<SplineCase> cases = {")
    for c in spline_cases():
        print("    {\"%s\",\n     %s,\n     %s,\n     %s,\n     %s,\n     %s,\n     %s,\n     %s,\n     %s,\n     %s},"
              % (c["name"], arr(c["times"]), arr(c["keys"]), arr(c["ts"]), arr(c["q_d"]), arr(c["w_d"]),
                 arr(c["a_d"]), arr(c["q_c"]), arr(c["w_c"]), arr(c["a_c"])))
    print("  };\n  return cases;\n}\n")
    print("struct MeanCase {\n  const char* name;\n  std::vector<double> q_xyzw, weights, mean_xyzw;\n};\n")
    print("inline const std::vector<MeanCase>& mean_cases() {\n  static const std::vector<MeanCase> cases = {")
    for c in mean_cases():
        print("    {\"%s\", %s,\n     %s,\n     %s}," % (c["name"], arr(c["q"]), arr(c["w"]), arr(c["mean"])))
    print("  };\n  return cases;\n}\n\n}  // namespace scipy_ref")


if __name__ == "__main__":
    main()
