#!/usr/bin/env bash
# The batch engine's AVX2 and AVX-512 translation units must not define a weak (inline or
# template) symbol that another object of the library also defines: the linker keeps one copy,
# and if it kept the AVX-512 one, code running on a machine without AVX-512 would crash with an
# illegal instruction. Usage: check-tier-symbols.sh <dir with the rotkit_batch objects>.
set -euo pipefail
dir=${1:?object directory}
# Weak code (W); weak data (V, u: inline variables, DW.ref.*) holds no instructions.
weak() { nm --defined-only "$1" | awk '$2 == "W" {print $3}' | sort -u; }
status=0
for tier in "$dir"/tier_avx2.cpp.o "$dir"/tier_avx512.cpp.o; do
  [ -f "$tier" ] || continue
  for other in "$dir"/*.o; do
    [ "$other" = "$tier" ] && continue
    shared=$(comm -12 <(weak "$tier") <(weak "$other"))
    if [ -n "$shared" ]; then
      echo "$(basename "$tier") and $(basename "$other") both define:"
      echo "$shared" | c++filt | head -20
      status=1
    fi
  done
done
[ $status = 0 ] && echo "no weak symbol shared between an ISA tier and another object"
exit $status
