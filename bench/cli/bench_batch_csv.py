#!/usr/bin/python3
"""Benchmark of `rotkit batch` against the natural numpy + scipy script (target: ≤ 1/20 of its time).

The workload: N rows of `t,qx,qy,qz,qw` (a timestamp and a unit quaternion, scalar last,
every number in shortest round-trip form, as Python's repr writes it) converted to intrinsic
ZYX Euler angles in radians, keeping the timestamp column:

  rotkit:  rotkit batch --from quat-xyzw --to euler-ZYX --columns qx,qy,qz,qw --keep t IN -o OUT
  scipy:   d = numpy.loadtxt(IN, delimiter=",", skiprows=1)
           e = Rotation.from_quat(d[:, 1:5]).as_euler("ZYX")
           numpy.savetxt(OUT, numpy.column_stack([d[:, 0], e]), fmt="%.17g", delimiter=",", ...)

Both run side by side in one run, interleaved: `--repetitions` rounds, each running every
rotkit variant `--rotkit-repetitions` times and the scipy script once (minimum wall-clock time
and minimum CPU time reported for each), pinned with taskset: rotkit with 1 thread on CPU 0 and with 2 threads on CPUs 0,1;
scipy on CPU 0 (numpy's parsing and formatting are single-threaded). Input and outputs live in
a temporary directory (page cache warm after the first repetition for both). With --rss-rows M
it also runs rotkit once on an M-row file (the N-row data repeated) under /usr/bin/time -v
and reports its peak resident set size, to show that memory does not grow with the input.

Usage: /usr/bin/python3 bench/cli/bench_batch_csv.py path/to/rotkit [--rows 1000000]
           [--repetitions 3] [--rotkit-repetitions 3] [--rss-rows 10000000] [--workdir DIR]
Prints a markdown table on standard output.
"""

import argparse
import datetime
import os
import platform
import resource
import shutil
import subprocess
import sys
import tempfile
import time

SCIPY_SCRIPT = r"""
import sys, numpy
from scipy.spatial.transform import Rotation
d = numpy.loadtxt(sys.argv[1], delimiter=",", skiprows=1)
e = Rotation.from_quat(d[:, 1:5]).as_euler("ZYX")
numpy.savetxt(sys.argv[2], numpy.column_stack([d[:, 0], e]), fmt="%.17g", delimiter=",",
              header="t,ZYX_1_rad,ZYX_2_rad,ZYX_3_rad", comments="")
"""


def make_input(path, rows, seed=10):
    import numpy
    rng = numpy.random.default_rng(seed)
    q = rng.normal(size=(rows, 4))
    q /= numpy.linalg.norm(q, axis=1)[:, None]
    with open(path, "w") as f:
        f.write("t,qx,qy,qz,qw\n")
        chunk = 100000
        for s in range(0, rows, chunk):
            lines = []
            for i in range(s, min(rows, s + chunk)):
                x, y, z, w = q[i]
                lines.append(f"{i * 0.001!r},{x!r},{y!r},{z!r},{w!r}\n")
            f.write("".join(lines))


def timed(cmd, **kw):
    """Wall-clock seconds and CPU seconds (user + system) of the command."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, **kw)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


def cpu_name():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("rotkit")
    ap.add_argument("--rows", type=int, default=1000000)
    ap.add_argument("--repetitions", type=int, default=3, help="runs of the scipy script (minimum reported)")
    ap.add_argument("--rotkit-repetitions", type=int, default=3,
                    help="runs of each rotkit variant per scipy run (cheap; the minimum is less load-sensitive)")
    ap.add_argument("--rss-rows", type=int, default=0, help="also measure peak RSS on a file of this many rows")
    ap.add_argument("--workdir", default=None)
    a = ap.parse_args()
    rotkit = os.path.abspath(a.rotkit)
    have_taskset = shutil.which("taskset") is not None

    def pin(cpus, cmd):
        return (["taskset", "-c", cpus] if have_taskset else []) + cmd

    work = a.workdir or tempfile.mkdtemp(prefix="rotkit-bench-batch-")
    os.makedirs(work, exist_ok=True)
    inp = os.path.join(work, f"quat_{a.rows}.csv")
    if not os.path.exists(inp):
        make_input(inp, a.rows)
    size_mb = os.path.getsize(inp) / 1e6
    load_start = os.getloadavg()

    def rotkit_cmd(threads, src, dst):
        return [rotkit, "batch", "--from", "quat-xyzw", "--to", "euler-ZYX", "--columns", "qx,qy,qz,qw",
                "--keep", "t", "--quiet", "--threads", str(threads), src, "-o", dst]

    variants = [
        ("rotkit batch, 1 thread", "0", rotkit_cmd(1, inp, os.path.join(work, "out_rotkit1.csv"))),
        ("rotkit batch, 2 threads", "0,1", rotkit_cmd(2, inp, os.path.join(work, "out_rotkit2.csv"))),
        ("numpy.loadtxt + scipy as_euler + numpy.savetxt %.17g", "0",
         ["/usr/bin/python3", "-c", SCIPY_SCRIPT, inp, os.path.join(work, "out_scipy.csv")]),
    ]
    best = {name: float("inf") for name, _, _ in variants}
    best_cpu = dict(best)
    for _ in range(a.repetitions):  # interleaved, so that both see the same machine load
        for v, (name, cpus, cmd) in enumerate(variants):
            for _ in range(a.rotkit_repetitions if v < 2 else 1):
                wall, cpu = timed(pin(cpus, cmd))
                best[name] = min(best[name], wall)
                best_cpu[name] = min(best_cpu[name], cpu)
    load_end = os.getloadavg()

    scipy_s = best[variants[2][0]]
    print(f"* machine: {cpu_name()}, {os.cpu_count()} CPUs; {platform.system()} {platform.release()}")
    print(f"* date: {datetime.datetime.now(datetime.timezone.utc).isoformat(timespec='seconds')}")
    print(f"* input: {a.rows} rows `t,qx,qy,qz,qw` ({size_mb:.1f} MB, shortest round-trip numbers), "
          f"output `t,ZYX_1_rad,ZYX_2_rad,ZYX_3_rad[,gimbal_lock]`")
    print(f"* {a.repetitions} rounds, each: every rotkit variant {a.rotkit_repetitions} times, the scipy script once; "
          f"minimum wall-clock time (and minimum CPU time) of each; pinned with taskset "
          f"({'yes' if have_taskset else 'not available'})")
    print(f"* load average (1, 5, 15 min) at start: {' '.join(f'{x:.2f}' for x in load_start)}; "
          f"at end: {' '.join(f'{x:.2f}' for x in load_end)}")
    print()
    scipy_cpu = best_cpu[variants[2][0]]
    print("| variant | CPUs | wall time (s) | ns per row | MB/s in | scipy time / this | CPU time (s), user + sys | scipy CPU time / this |")
    print("|---|---|---|---|---|---|---|---|")
    for name, cpus, _ in variants:
        s, c = best[name], best_cpu[name]
        print(f"| {name} | {cpus} | {s:.3f} | {s / a.rows * 1e9:.0f} | {size_mb / s:.0f} | {scipy_s / s:.1f} "
              f"| {c:.3f} | {scipy_cpu / c:.1f} |")
    r2 = best[variants[1][0]]
    print()
    print(f"Target: rotkit <= 1/20 of the scipy time, i.e. <= {scipy_s / 20:.3f} s here: "
          f"{'met' if r2 <= scipy_s / 20 else 'missed'} ({scipy_s / r2:.1f}x faster with 2 threads).")

    if a.rss_rows:
        big = os.path.join(work, f"quat_{a.rss_rows}.csv")
        if not os.path.exists(big):
            with open(inp) as f:
                header = f.readline()
                body = f.read()
            reps = (a.rss_rows + a.rows - 1) // a.rows
            lines_per = a.rows
            with open(big, "w") as g:
                g.write(header)
                for r in range(reps):
                    if (r + 1) * lines_per <= a.rss_rows:
                        g.write(body)
                    else:
                        g.write("".join(body.splitlines(True)[: a.rss_rows - r * lines_per]))
        cmd = ["/usr/bin/time", "-v"] + pin("0,1", rotkit_cmd(2, big, os.path.join(work, "out_big.csv")))
        t0 = time.perf_counter()
        p = subprocess.run(cmd, capture_output=True, text=True, check=True)
        wall = time.perf_counter() - t0
        rss = next(line.split(":")[1].strip() for line in p.stderr.splitlines() if "Maximum resident set size" in line)
        big_mb = os.path.getsize(big) / 1e6
        os.remove(os.path.join(work, "out_big.csv"))
        print()
        print(f"Peak RSS, {a.rss_rows} rows ({big_mb:.0f} MB in), 2 threads: {int(rss) / 1024:.1f} MiB "
              f"(/usr/bin/time -v, Maximum resident set size {rss} kB); wall {wall:.2f} s")
    if not a.workdir:
        shutil.rmtree(work)


if __name__ == "__main__":
    sys.exit(main())
