"""rotkit.Rotation / Slerp vs scipy 1.10 on the same inputs, method by method, at N = 1, 10^3
and 10^6 rotations; prints a markdown table (times per call, and scipy / rotkit).

    cmake --build build/release --target _rotkit
    PYTHONPATH=build/release/python taskset -c 1 /usr/bin/python3 bench/python/bench_rotation.py

Each cell is the minimum over --repetitions runs (default 5) of the mean time of a loop of
calls long enough to last about --min-time seconds (at least one call), measured side by
side in one process, scipy and rotkit alternating. rotkit runs on one thread (the default,
like scipy); --threads 0 uses every core. Inputs: random quaternions (not normalized), their
matrices, rotation vectors, ZYX angles, vectors, MRPs; Slerp and RotationSpline over 10 keys
evaluated at N times; mean and align_vectors of N rotations / vector pairs (N = 1: of one
rotation / two pairs); random draws N rotations.
"""
import argparse
import gc
import sys
import time

import numpy as np

import rotkit
import scipy
from scipy.spatial.transform import Rotation as SRotation
from scipy.spatial.transform import RotationSpline as SSpline
from scipy.spatial.transform import Slerp as SSlerp


def inputs(n, seed=0):
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, 4))
    s = SRotation.from_quat(q)
    d = {
        "quat": q,
        "matrix": s.as_matrix(),
        "rotvec": s.as_rotvec(),
        "mrp": s.as_mrp(),
        "euler": s.as_euler("ZYX"),
        "vectors": rng.normal(size=(n, 3)),
        "other": rng.normal(size=(n, 4)),
        "times": np.sort(rng.uniform(0, 9, size=n)),
    }
    if n == 1:  # single rotations, as scipy users write them
        for k in ("quat", "matrix", "rotvec", "mrp", "euler", "vectors", "other"):
            d[k] = d[k][0]
        d["times"] = 4.5
    return d


def cases(mod, Slerp, Spline, d):
    """(name, callable) for one module; the objects are built outside the timed calls."""
    R = mod
    r = R.from_quat(d["quat"])
    o = R.from_quat(d["other"])
    keys = R.from_quat(np.random.default_rng(1).normal(size=(10, 4)))
    sl = Slerp(np.arange(10.0), keys)
    sp = Spline(np.arange(10.0), keys)
    many = r if not r.single else R.from_quat(np.atleast_2d(d["quat"]))
    a, b = np.atleast_2d(d["vectors"]), many.apply(np.atleast_2d(d["vectors"]))
    if a.shape[0] == 1:  # align_vectors needs two pairs
        a, b = np.vstack([a, [[0.0, 0, 1]]]), np.vstack([b, many.apply([0.0, 0, 1])])
    return [
        ("from_quat", lambda: R.from_quat(d["quat"])),
        ("as_quat", lambda: r.as_quat()),
        ("from_matrix", lambda: R.from_matrix(d["matrix"])),
        ("as_matrix", lambda: r.as_matrix()),
        ("from_rotvec", lambda: R.from_rotvec(d["rotvec"])),
        ("as_rotvec", lambda: r.as_rotvec()),
        ("from_euler ZYX", lambda: R.from_euler("ZYX", d["euler"])),
        ("as_euler ZYX", lambda: r.as_euler("ZYX")),
        ("as_euler zxz", lambda: r.as_euler("zxz")),
        ("from_quat + as_euler", lambda: R.from_quat(d["quat"]).as_euler("ZYX")),
        ("apply", lambda: r.apply(d["vectors"])),
        ("apply inverse", lambda: r.apply(d["vectors"], inverse=True)),
        ("__mul__", lambda: r * o),
        ("inv", lambda: r.inv()),
        ("magnitude", lambda: r.magnitude()),
        ("Slerp __call__", lambda: sl(d["times"])),
        ("as_mrp", lambda: r.as_mrp()),
        ("from_mrp", lambda: R.from_mrp(d["mrp"])),
        ("mean", lambda: many.mean()),
        ("random", lambda: R.random(None if r.single else len(r), 1)),
        ("align_vectors", lambda: R.align_vectors(a, b)),
        ("RotationSpline __call__", lambda: sp(d["times"])),
    ]


def time_call(f, min_time):
    f()  # warm up (and first-touch of the output arrays)
    loops = 1
    while True:
        t0 = time.perf_counter()
        for _ in range(loops):
            f()
        dt = time.perf_counter() - t0
        if dt >= min_time or loops >= 1 << 20:
            return dt / loops, loops
        loops = max(loops * 2, int(loops * min_time / max(dt, 1e-9)) + 1)


def measure(f, loops):
    gc.disable()
    try:
        t0 = time.perf_counter()
        for _ in range(loops):
            f()
        return (time.perf_counter() - t0) / loops
    finally:
        gc.enable()


def fmt(t):
    if t < 1e-3:
        return f"{t * 1e6:.2f} µs"
    if t < 1:
        return f"{t * 1e3:.2f} ms"
    return f"{t:.2f} s"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repetitions", type=int, default=5)
    ap.add_argument("--min-time", type=float, default=0.05, help="seconds per measured loop (default 0.05)")
    ap.add_argument("--sizes", default="1,1000,1000000")
    ap.add_argument("--threads", type=int, default=1, help="rotkit's threads (0 = all); scipy has one")
    ap.add_argument("--only", default="", help="comma-separated method names to run")
    args = ap.parse_args()
    rotkit.set_threads(args.threads)
    sizes = [int(s) for s in args.sizes.split(",")]
    only = set(filter(None, args.only.split(",")))
    print(f"rotkit {rotkit.__version__} ({rotkit.native.simd_level()}, threads={args.threads}) vs scipy "
          f"{scipy.__version__}, numpy {np.__version__}, Python {sys.version.split()[0]}; "
          f"minimum of {args.repetitions} repetitions\n")
    print("| method | N | scipy | rotkit | scipy / rotkit |")
    print("|---|---:|---:|---:|---:|")
    for n in sizes:
        d = inputs(n)
        ours = cases(rotkit.Rotation, rotkit.Slerp, rotkit.RotationSpline, d)
        theirs = cases(SRotation, SSlerp, SSpline, d)
        for (name, fo), (_, ft) in zip(ours, theirs):
            if only and name not in only:
                continue
            min_time = args.min_time if n < 10 ** 6 else 0.0
            to, lo = time_call(fo, min_time)
            tt, lt = time_call(ft, min_time)
            best_o, best_t = to, tt
            for _ in range(args.repetitions):
                best_t = min(best_t, measure(ft, lt))
                best_o = min(best_o, measure(fo, lo))
            print(f"| {name} | {n:,} | {fmt(best_t)} | {fmt(best_o)} | {best_t / best_o:.1f}× |", flush=True)


if __name__ == "__main__":
    main()
