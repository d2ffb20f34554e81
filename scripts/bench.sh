#!/usr/bin/env bash
# The speed benchmark (bench/README.md, "speed/"): builds rotkit_speed (Release),
# runs it pinned with taskset (CPU 0; the 2-thread batch variant on CPUs 0 and 1), runs the
# scipy column, and writes the markdown table.
#
#   bash scripts/bench.sh [--native] [--n N] [--repetitions R] [--statistic min|median]
#                         [--clock real|cpu] [--out FILE]
#
#   --native         build with -O2 -march=native in build/bench-native (default: the portable
#                    -O2, no -march, in build/bench)
#   --n N            elements per array (default 1000000, or ROTKIT_BENCH_N)
#   --repetitions R  runs of each benchmark (default 5)
#   --statistic S    what the table reports over the repetitions: min (default) or median
#   --clock C        real: wall-clock time (default); cpu: CPU time of the calling thread,
#                    closer to the uncontended time on a shared machine (no 2-thread column)
#   --out FILE       the table (default bench-table.md); the raw JSON stays in <build>/bench/speed/results
#   --threads        only the batch engine on 1 thread (CPU 0) and on 2 (CPUs 0 and 1), no peers
#                    and no scipy: the thread scaling of every operation in ~1 minute
#
# Exits 1 when a benchmark failed (its output was not the reference rotation); the table is
# written anyway and lists the failures.
set -euo pipefail
cd "$(dirname "$0")/.."
threads_only=0 native=0 n=${ROTKIT_BENCH_N:-1000000} reps=5 stat=min clock=real out=bench-table.md
while (($#)); do
  case "$1" in
    --native) native=1 ;;
    --threads) threads_only=1 ;;
    --n) n=$2; shift ;;
    --n=*) n=${1#--n=} ;;
    --repetitions) reps=$2; shift ;;
    --repetitions=*) reps=${1#--repetitions=} ;;
    --statistic) stat=$2; shift ;;
    --statistic=*) stat=${1#--statistic=} ;;
    --clock) clock=$2; shift ;;
    --clock=*) clock=${1#--clock=} ;;
    --out) out=$2; shift ;;
    --out=*) out=${1#--out=} ;;
    -h | --help) sed -n '2,22p' "$0"; exit 0 ;;
    *) echo "bench.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

if ((native)); then
  build=build/bench-native flags="-O2 -march=native -DNDEBUG"
else
  build=build/bench flags="-O2 -DNDEBUG"
fi
# Only the benchmark is built (the machine may be shared: low priority, at most 2 jobs).
nice -n 10 cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=$flags" \
  -DROTKIT_BUILD_TESTS=OFF -DROTKIT_BUILD_TOOLS=OFF -DROTKIT_BUILD_EXAMPLES=OFF -DROTKIT_BUILD_PYTHON=OFF >/dev/null
nice -n 10 cmake --build "$build" --target rotkit_speed -j2
exe=$build/bench/speed/rotkit_speed
results=$build/bench/speed/results
mkdir -p "$results"
rm -f "$results"/*.json

load_start=$(cut -d' ' -f1-3 /proc/loadavg)
status=0
common=(--n="$n" --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true
        --benchmark_out_format=json)
# Single-threaded variants on one core; the threaded batch variant needs the second one.
single_filter=-_threads
((threads_only)) && single_filter='/rotkit_batch/'
taskset -c 0 "$exe" "${common[@]}" --benchmark_filter="$single_filter" --benchmark_out="$results/single.json" || status=1
taskset -c 0,1 "$exe" "${common[@]}" --benchmark_filter=_threads --benchmark_out="$results/threads.json" || status=1
# scipy returns fresh arrays: with glibc's defaults each one is a new mmap, whose first touch
# page-faults (~10 µs per 4 KiB page on some VMs, ~10x scipy's own work). These tunables keep
# freed memory in the heap, so repeated calls run in the steady state of a long-lived program,
# as the C++ variants (which write into preallocated arrays) do.
if ((!threads_only)); then
  GLIBC_TUNABLES=glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=17179869184 OPENBLAS_NUM_THREADS=1 \
    taskset -c 0 /usr/bin/python3 bench/speed/scipy_bench.py --n "$n" --repetitions "$reps" \
    --out "$results/scipy.json" || status=1
fi
files=()
for f in single threads scipy; do
  [ -f "$results/$f.json" ] && files+=("$results/$f.json")
done
/usr/bin/python3 bench/speed/make_table.py --statistic "$stat" --clock "$clock" --out "$out" \
  --note "pinned: taskset -c 0 (single-threaded variants, scipy), taskset -c 0,1 (rotkit batch 2 thr)" \
  --note "load average (1, 5, 15 min) at start: $load_start; at end: $(cut -d' ' -f1-3 /proc/loadavg)" \
  "${files[@]}"
echo "bench.sh: table written to $out"
exit $status
