#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang, ASan + UBSan) and runs each for a bounded time
# on a copy of its seed corpus (fuzz/corpus/<target>/; the repository's corpus is never
# written). Fails if any target finds a crash, a sanitizer report or a violated invariant;
# the input that triggered it is kept in build/fuzz/findings/<target>/.
#
#   bash scripts/run-fuzzers.sh                 # every target, 20 s each, 2 at a time
#   FUZZ_SECONDS=300 bash scripts/run-fuzzers.sh fuzz_matrix
#
# Environment: FUZZ_SECONDS (per target, default 30), FUZZ_JOBS (targets run at once,
# default 2), FUZZ_BUILD_DIR (default build/fuzz).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-20}
jobs=${FUZZ_JOBS:-2}
build=${FUZZ_BUILD_DIR:-build/fuzz}

cmake -S fuzz -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j2

if (($#)); then
  targets=("$@")
else
  targets=()
  for src in fuzz/fuzz_*.cpp; do
    t=$(basename "$src" .cpp)
    [ -x "$build/$t" ] && targets+=("$t")
  done
fi

run_one() {
  local t=$1 work="$build/run/$t"
  rm -rf "$work" && mkdir -p "$work/corpus" "$build/findings/$t"
  [ -d "fuzz/corpus/$t" ] && cp fuzz/corpus/"$t"/* "$work/corpus/" 2>/dev/null || true
  local rc=0
  "$build/$t" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$build/findings/$t/" "$work/corpus" > "$work/log" 2>&1 || rc=$?
  local execs secs
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log")
  secs=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$work/log")
  if ((rc == 0)); then
    printf '%-22s ok      %10s execs in %4s s, corpus %s -> %s files\n' "$t" "${execs:-?}" "${secs:-?}" \
      "$(ls "fuzz/corpus/$t" 2>/dev/null | wc -l)" "$(ls "$work/corpus" | wc -l)"
  else
    printf '%-22s FAILED  (exit %d) after %s execs; input saved in %s\n' "$t" "$rc" "${execs:-?}" "$build/findings/$t/"
    grep -E -A6 'invariant violated|ERROR: (AddressSanitizer|libFuzzer|UndefinedBehaviorSanitizer)|runtime error' "$work/log" | head -40
  fi
  return "$rc"
}

echo "Fuzzing ${#targets[@]} targets for $seconds s each, $jobs at a time"
pids=() names=() failed=0
for t in "${targets[@]}"; do
  run_one "$t" &
  pids+=($!) names+=("$t")
  if ((${#pids[@]} >= jobs)); then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}") names=("${names[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || failed=1; done
if ((failed)); then
  echo "run-fuzzers: FAILED (see above; reproduce with $build/<target> <saved input>)"
  exit 1
fi
echo "run-fuzzers: all targets ran clean"
