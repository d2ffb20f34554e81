#!/usr/bin/env bash
# The same bits on two machines (docs/accuracy.md, "The same bits on every machine"): compares
# the digests that the batch_tiers_identical test left in two builds' tests/tiers/tier-digests
# (one <cap>.txt per ROTKIT_SIMD cap, its first line "tier <name>"), e.g. the x86-64 release
# build and the aarch64 cross build run under qemu. Requires
#   - statuses and gimbal-lock flags: identical between every tier of A and every tier of B;
#   - outputs of the exact operations (no sin/cos/atan2): identical likewise;
#   - all outputs: identical between the FMA tiers (avx2, avx512, neon) of A and of B;
# and reports, without requiring it, whether the scalar tiers (each the platform's libm) agree.
#   scripts/compare-tier-digests.sh <digest dir A> <digest dir B>
set -euo pipefail
a=${1:?digest directory A} b=${2:?digest directory B}
fma_tiers=" avx2 avx512 neon "
tier() { head -n 1 "$1" | sed 's/^tier //'; }
body() { tail -n +2 "$1"; }
decisions() { body "$1" | sed -E 's/ out=[0-9a-f]+//'; }
exact() { body "$1" | grep ' exact ' || true; }
failures=0 compared=0
for fa in "$a"/*.txt; do
  for fb in "$b"/*.txt; do
    ta=$(tier "$fa") tb=$(tier "$fb")
    pair="$ta ($(basename "$fa")) of $a and $tb ($(basename "$fb")) of $b"
    compared=$((compared + 1))
    if ! cmp -s <(decisions "$fa") <(decisions "$fb"); then
      echo "FAIL: statuses or gimbal-lock flags differ between $pair in $(diff <(decisions "$fa") <(decisions "$fb") | grep -c '^<') operations"
      failures=$((failures + 1))
    fi
    if ! cmp -s <(exact "$fa") <(exact "$fb"); then
      echo "FAIL: outputs of the exact operations differ between $pair in $(diff <(exact "$fa") <(exact "$fb") | grep -c '^<') operations"
      failures=$((failures + 1))
    fi
    if [[ $fma_tiers == *" $ta "* && $fma_tiers == *" $tb "* ]]; then
      if cmp -s <(body "$fa") <(body "$fb"); then
        echo "ok: $pair: the same bits in all $(body "$fa" | wc -l) operation digests"
      else
        echo "FAIL: outputs differ between the FMA tiers $pair in $(diff <(body "$fa") <(body "$fb") | grep -c '^<') operations"
        failures=$((failures + 1))
      fi
    elif [[ $ta == scalar && $tb == scalar ]]; then
      n=$(diff <(body "$fa") <(body "$fb") | grep -c '^<' || true)
      echo "note: the scalar tiers (each platform's libm; not guaranteed) differ in $n of $(body "$fa" | wc -l) operation digests"
    fi
  done
done
echo "$compared tier pairs compared, $failures failed"
exit $((failures > 0))
