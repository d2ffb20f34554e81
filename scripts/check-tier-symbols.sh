#!/usr/bin/env bash
# The batch engine's ISA tiers (src/batch/tier_<tier>.cpp, compiled with their own -m flags)
# must share no code with the rest of the program: if an inline function or template the tier
# instantiates stayed a weak symbol, the linker would keep one copy for the whole program,
# perhaps the AVX-512 one, and code running on a machine without AVX-512 would die of an
# illegal instruction. src/batch/CMakeLists.txt makes each tier's object private to it; this
# checks the library that came out, at any optimization level (-O0 emits far more weak copies):
#  - each ISA tier's member defines exactly one global symbol, its entry range_fn_<tier>();
#  - it has no section group (COMDAT), which the linker could discard in favour of another
#    object's copy;
#  - no weak symbol is defined both by a tier member and by another member.
# Usage: check-tier-symbols.sh <librotkit_batch.a> [tier ...] (default tiers: sse2 avx2 avx512 neon).
set -euo pipefail
lib=$(realpath "${1:?the rotkit_batch archive}")
shift
tiers=("$@")
[ ${#tiers[@]} -gt 0 ] || tiers=(sse2 avx2 avx512 neon)
NM=${NM:-nm} READELF=${READELF:-readelf}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && "${AR:-ar}" x "$lib")
status=0
fail() {
  echo "check-tier-symbols: $*"
  status=1
}
# Weak code and data (W, V, u): the symbols the linker merges across objects.
weak() { "$NM" --defined-only "$1" | awk '$2 == "W" || $2 == "V" || $2 == "u" {print $3}' | sort -u; }
for tier in "${tiers[@]}"; do
  member=$tmp/tier_$tier.private.o
  if [ ! -f "$member" ]; then
    fail "$(basename "$lib") has no member tier_$tier.private.o (members: $(cd "$tmp" && echo *)); the $tier tier's object did not go through the privatizing step"
    member=$tmp/tier_$tier.cpp.o  # the raw object, if that is what went in: checked all the same
    [ -f "$member" ] || continue
  fi
  name=$(basename "$member")
  entry="rotkit::batch::engine::range_fn_$tier()"
  globals=$("$NM" --defined-only --extern-only "$member" | awk '{print $3}' | c++filt)
  if [ "$globals" != "$entry" ]; then
    fail "$name defines these global symbols; only $entry may be:"
    echo "$globals" | grep -vxF "$entry" | head -20
  fi
  if ! "$READELF" -g "$member" | grep -q "There are no section groups"; then
    fail "$name has section groups (COMDAT), which the linker may merge with other objects':"
    "$READELF" -g "$member" | grep "COMDAT group" | head -10
  fi
  for other in "$tmp"/*.o; do
    [ "$other" = "$member" ] && continue
    shared=$(comm -12 <(weak "$member") <(weak "$other"))
    if [ -n "$shared" ]; then
      fail "$name and $(basename "$other") both define the weak symbols:"
      echo "$shared" | c++filt | head -20
    fi
  done
done
[ $status = 0 ] && echo "check-tier-symbols: each ISA tier of $(basename "$lib") (${tiers[*]}) exports only its entry, has no section group and shares no weak symbol"
exit $status
