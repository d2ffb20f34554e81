#!/usr/bin/python3
"""The scipy column of the speed benchmark (bench/README.md): the same operations as rotkit_speed, on
arrays of the same N random rotations, through scipy's Rotation (run with /usr/bin/python3,
which has numpy and scipy 1.10).

Each operation is timed as a user calls it, construction from the raw array included
(`Rotation.from_quat(q).as_matrix()`: from_quat normalizes, as rotkit's checked types
validate). The time of an operation is the minimum over --repetitions calls, each on the whole
array (the median is reported too; CPU time as well as wall-clock time). Quaternions are given scalar last, scipy's order (rotkit_speed uses scalar first; each
library gets its own layout for free).

slerp: scipy 1.10's Slerp interpolates between consecutive key rotations of one sequence, not
between pairs; its __init__/__call__ compute `r0 * Rotation.from_rotvec(t * (r0.inv() * r1).as_rotvec())`,
which is what is timed here for the N pairs (Slerp itself would also build the N − 1 unneeded
intervals between pairs).

Output: JSON in the shape of Google Benchmark's --benchmark_format=json with
--benchmark_report_aggregates_only (a "min" and a "median" aggregate per operation, run name
"<op>/scipy"),
read by make_table.py. Without scipy it prints a note and writes an empty list (exit 0), so
the smoke test passes on machines without it.
"""
import argparse
import datetime
import json
import os
import sys
import time

SEED = 20261217
SLERP_T = 0.3


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--n", type=int, default=int(os.environ.get("ROTKIT_BENCH_N", 1000000)),
                   help="elements per array (default 1000000, or ROTKIT_BENCH_N)")
    p.add_argument("--repetitions", type=int, default=5, help="calls per operation; the minimum is reported")
    p.add_argument("--out", help="write the JSON here (default: standard output)")
    a = p.parse_args()
    if a.n <= 0 or a.repetitions <= 0:
        p.error("--n and --repetitions must be positive")
    return a


def operations(np, Rotation, n):
    """(name, function) for every operation, on inputs built once here (outside the timing)."""
    rng = np.random.default_rng(SEED)

    def random_quats():  # normalized 4-D Gaussians: uniform on SO(3), random sign
        q = rng.standard_normal((n, 4))
        return q / np.linalg.norm(q, axis=1, keepdims=True)

    q, q2 = random_quats(), random_quats()  # x y z w
    rot = Rotation.from_quat(q)
    R = rot.as_matrix()
    e = rot.as_euler("ZYX")
    r = rot.as_rotvec()
    v = rng.standard_normal((n, 3))

    def slerp():
        r0 = Rotation.from_quat(q)
        return (r0 * Rotation.from_rotvec(SLERP_T * (r0.inv() * Rotation.from_quat(q2)).as_rotvec())).as_quat()

    return [
        ("quat_to_matrix", lambda: Rotation.from_quat(q).as_matrix()),
        ("matrix_to_quat", lambda: Rotation.from_matrix(R).as_quat()),
        ("euler_to_matrix", lambda: Rotation.from_euler("ZYX", e).as_matrix()),
        ("matrix_to_euler", lambda: Rotation.from_matrix(R).as_euler("ZYX")),
        ("quat_to_euler", lambda: Rotation.from_quat(q).as_euler("ZYX")),
        ("euler_to_quat", lambda: Rotation.from_euler("ZYX", e).as_quat()),
        ("rotate", lambda: Rotation.from_quat(q).apply(v)),
        ("multiply", lambda: (Rotation.from_quat(q) * Rotation.from_quat(q2)).as_quat()),
        ("slerp", slerp),
        ("rotvec_to_quat", lambda: Rotation.from_rotvec(r).as_quat()),
        ("quat_to_rotvec", lambda: Rotation.from_quat(q).as_rotvec()),
        ("rotvec_to_matrix", lambda: Rotation.from_rotvec(r).as_matrix()),
        ("matrix_to_rotvec", lambda: Rotation.from_matrix(R).as_rotvec()),
    ]


def main():
    a = parse_args()
    report = {"context": {"date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                          "executable": sys.executable, "rotkit_n": str(a.n)},
              "benchmarks": []}
    try:
        import numpy as np
        import scipy
        from scipy.spatial.transform import Rotation
    except ImportError as err:
        print(f"scipy_bench.py: scipy not available ({err}); no scipy column", file=sys.stderr)
    else:
        report["context"]["rotkit_peers"] = f"scipy {scipy.__version__} (numpy {np.__version__})"
        for name, f in operations(np, Rotation, a.n):
            runs = [timed(f) for _ in range(a.repetitions)]
            real, cpu = sorted(r for r, _ in runs), sorted(c for _, c in runs)
            for stat, i in (("min", 0), ("median", len(runs) // 2)):
                report["benchmarks"].append({
                    "name": f"{name}/scipy_{stat}", "run_name": f"{name}/scipy", "run_type": "aggregate",
                    "aggregate_name": stat, "repetitions": a.repetitions, "iterations": 1,
                    "real_time": real[i], "cpu_time": cpu[i], "time_unit": "ns", "n": float(a.n)})
    text = json.dumps(report, indent=2)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text + "\n")
    else:
        print(text)


def timed(f):
    """(wall-clock, CPU) nanoseconds of one call (numpy runs these operations on one thread)."""
    t0, c0 = time.perf_counter_ns(), time.process_time_ns()
    f()
    return time.perf_counter_ns() - t0, time.process_time_ns() - c0


if __name__ == "__main__":
    main()
