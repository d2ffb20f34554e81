#!/usr/bin/python3
"""Builds the speed benchmark's markdown table from Google Benchmark JSON files
(rotkit_speed --benchmark_format=json ...) and scipy_bench.py's JSON. Standard library only.

    make_table.py [--out bench-table.md] [--statistic min|median] [--clock real|cpu] [--note TEXT]... FILE.json...

Cells are ns per element: the benchmark's real (wall-clock) time per iteration (all N
elements) divided by N, taken from the aggregate named by --statistic over the repetitions
(default: min, the run least disturbed by other processes; with a single repetition, that
run). --clock cpu uses the CPU time of the calling thread instead: on a machine shared with
other jobs it is closer to the uncontended time of the single-threaded variants, and the
2-thread column (whose work is on other threads) is left out. The ratio columns and the
speed targets are defined in bench/README.md.
"""
import argparse
import datetime
import json
import subprocess
import sys

# (operation, label) in the order of the speed table.
OPS = [
    ("quat_to_matrix", "quaternion → matrix"),
    ("matrix_to_quat", "matrix → quaternion"),
    ("euler_to_matrix", "Euler ZYX → matrix"),
    ("matrix_to_euler", "matrix → Euler ZYX"),
    ("quat_to_euler", "quaternion → Euler ZYX"),
    ("euler_to_quat", "Euler ZYX → quaternion"),
    ("rotate", "rotate a vector"),
    ("multiply", "quaternion product"),
    ("slerp", "slerp (t = 0.3)"),
    ("rotvec_to_quat", "rotation vector → quaternion"),
    ("quat_to_rotvec", "quaternion → rotation vector"),
    ("rotvec_to_matrix", "rotation vector → matrix"),
    ("matrix_to_rotvec", "matrix → rotation vector"),
]
# (variant, column header)
VARIANTS = [
    ("copy", "copy"),
    ("rotkit_scalar", "rotkit scalar"),
    ("rotkit_batch", "rotkit batch"),
    ("rotkit_batch_threads", "rotkit batch 2 thr"),
    ("eigen", "Eigen"),
    ("glm", "GLM"),
    ("kdl", "KDL"),
    ("ceres", "Ceres"),
    ("scipy", "scipy"),
]
TRANSCENDENTAL = {"euler_to_matrix", "matrix_to_euler", "quat_to_euler", "euler_to_quat"}
SLERP_ROTVEC = {"slerp", "rotvec_to_quat", "quat_to_rotvec"}
MEMORY_BOUND = {"quat_to_matrix", "matrix_to_quat", "multiply", "rotate"}

# The ratio columns: (header, numerator, denominator), and each one's target as
# (ops it applies to, "≥" or "≤", bound).
RATIOS = [
    ("× faster than Eigen (Eigen / batch)", "eigen", "rotkit_batch"),
    ("batch / copy", "rotkit_batch", "copy"),
    ("2-thread speed-up (1 thr / 2 thr)", "rotkit_batch", "rotkit_batch_threads"),
    ("scalar / Eigen", "rotkit_scalar", "eigen"),
]


def target(ratio, op):
    """The speed target for ratio column `ratio` on `op`: (relation, bound) or None."""
    if ratio == 0:
        if op in TRANSCENDENTAL:
            return ("≥", 5.0)
        if op in SLERP_ROTVEC:
            return ("≥", 3.0)
    if ratio == 1 and op in MEMORY_BOUND:
        return ("≤", 1.15)
    if ratio == 2:  # 2 threads: ≥ 1.8× where the cores compute, never slower where memory limits
        return ("≥", 1.0) if op in MEMORY_BOUND else ("≥", 1.8)
    if ratio == 3:
        return ("≤", 1.0)
    return None


CLOCKS = {"real": "wall-clock (real) time per pass / N",
          "cpu": "CPU time of the calling thread per pass / N (the 2-thread variant is left out: "
                 "its work runs on other threads)"}
UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("files", nargs="+", help="JSON files from rotkit_speed and scipy_bench.py")
    p.add_argument("--out", default="bench-table.md", help="markdown file to write (default bench-table.md)")
    p.add_argument("--statistic", choices=["min", "median"], default="min",
                   help="aggregate over the repetitions (default min)")
    p.add_argument("--clock", choices=["real", "cpu"], default="real",
                   help="wall-clock time (default) or CPU time of the calling thread")
    p.add_argument("--note", action="append", default=[], help="an extra header line (repeatable)")
    return p.parse_args()


def load(files, statistic, clock):
    """Merged context, {(op, variant): ns/element}, {(op, variant): error}, set of repetitions."""
    context, cells, errors, reps = {}, {}, {}, set()
    single = {}  # runs without aggregates (one repetition): their iteration rows
    for path in files:
        with open(path) as f:
            data = json.load(f)
        for k, v in data.get("context", {}).items():
            if k == "rotkit_peers":  # each file names its own peers: keep them all, once
                peers = context.get(k, "").split(", ") if k in context else []
                v = ", ".join(peers + [p for p in v.split(", ") if p not in peers])
            context[k] = v
        for b in data.get("benchmarks", []):
            key = tuple(b.get("run_name", b["name"]).removesuffix("/real_time").split("/")[:2])
            if len(key) != 2:
                continue
            if b.get("error_occurred"):
                errors[key] = b.get("error_message", "error")
                continue
            n = float(b.get("n") or context.get("rotkit_n") or 0)
            field = clock + "_time"
            if n <= 0 or field not in b or (clock == "cpu" and key[1] == "rotkit_batch_threads"):
                continue
            ns = b[field] * UNIT_NS[b.get("time_unit", "ns")] / n
            if b.get("run_type") == "aggregate":
                if b.get("aggregate_name") == statistic:
                    cells[key] = ns
                    reps.add(b.get("repetitions", 1))
            else:
                single.setdefault(key, []).append(ns)
    for key, values in single.items():
        if key not in cells:
            values.sort()
            cells[key] = values[0] if statistic == "min" else values[len(values) // 2]
            reps.add(len(values))
    return context, cells, errors, reps


def fmt_ns(x):
    if x is None:
        return "—"
    return f"{x:.2f}" if x < 10 else f"{x:.1f}" if x < 100 else f"{x:.0f}"


def ratio_cell(value, tgt):
    if value is None:
        return "—" if tgt is None else f"— (target {tgt[0]} {tgt[1]:g})"
    text = f"{value:.2f}"
    if tgt is None:
        return text
    ok = value >= tgt[1] if tgt[0] == "≥" else value <= tgt[1]
    if float(text) == tgt[1]:  # two decimals would hide which side of the bound it is on
        text = f"{value:.3f}"
    return f"{text} {'✓' if ok else '✗'}"


def machine():
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
        info = dict(line.split(":", 1) for line in out.splitlines() if ":" in line)
        return f"{info.get('Model name', '?').strip()}, {info.get('CPU(s)', '?').strip()} CPUs"
    except (OSError, subprocess.CalledProcessError):
        return "unknown (no lscpu)"


def table(context, cells, errors, reps, args):
    present = [(v, h) for v, h in VARIANTS if any((op, v) in cells or (op, v) in errors for op, _ in OPS)]
    lines = [
        "# rotkit speed benchmark",
        "",
        f"* machine: {machine()}",
        f"* compiler: {context.get('rotkit_compiler', '?')}; flags: `{context.get('rotkit_cxx_flags', '?')}`",
        f"* N = {context.get('rotkit_n', '?')} elements per array; "
        f"repetitions: {'/'.join(str(r) for r in sorted(reps)) or '?'} ({args.statistic} reported); "
        f"date {context.get('date', datetime.date.today().isoformat())}",
        f"* time: {CLOCKS[args.clock]}",
        f"* rotkit::batch::simd_level() = `{context.get('rotkit_simd_level', '?')}`",
        f"* peers: {context.get('rotkit_peers', '?')}",
    ] + [f"* {note}" for note in args.note] + [
        "",
        "Cells: ns per element (lower is better). Ratio columns: ✓ / ✗ = the speed target met / "
        "missed (Euler ops: batch ≥ 5× Eigen; slerp, rotation vector ↔ quaternion: ≥ 3× Eigen; "
        "q→R, R→q, product, rotate (memory-bound): batch ≤ 1.15× copy and 2 threads no slower "
        "than 1; every other op: 2 threads ≥ 1.8×; every op: scalar ≤ Eigen).",
        "",
    ]
    header = ["operation"] + [h for _, h in present] + [r[0] for r in RATIOS]
    lines.append("| " + " | ".join(header) + " |")
    lines.append("|" + "---|" * len(header))
    for op, label in OPS:
        row = [label]
        for v, _ in present:
            row.append("error" if (op, v) in errors else fmt_ns(cells.get((op, v))))
        for i, (_, num, den) in enumerate(RATIOS):
            a, b = cells.get((op, num)), cells.get((op, den))
            row.append(ratio_cell(a / b if a is not None and b else None, target(i, op)))
        lines.append("| " + " | ".join(row) + " |")
    if errors:
        lines += ["", "Failed benchmarks (not timed, or their output was not the reference rotation):", ""]
        lines += [f"* `{op}/{v}`: {msg}" for (op, v), msg in sorted(errors.items())]
    return "\n".join(lines) + "\n"


def main():
    args = parse_args()
    context, cells, errors, reps = load(args.files, args.statistic, args.clock)
    if not cells:
        sys.exit("make_table.py: no benchmark results in " + ", ".join(args.files))
    text = table(context, cells, errors, reps, args)
    with open(args.out, "w") as f:
        f.write(text)
    print(text, end="")


if __name__ == "__main__":
    main()
