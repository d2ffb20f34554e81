# The same bits on every tier: rotkit_tier_digest runs every batch operation over hard inputs
# and prints hashes of the outputs, statuses and gimbal-lock flags; compare.cmake runs it once
# per ROTKIT_SIMD cap and holds the tiers to docs/accuracy.md's "The same bits on every machine".
add_executable(rotkit_tier_digest tier_digest.cpp)
target_link_libraries(rotkit_tier_digest PRIVATE rotkit::rotkit rotkit_dev_flags)

set(ROTKIT_TIER_CAPS "${ROTKIT_SIMD_LEVELS}" CACHE STRING
    "ROTKIT_SIMD caps the batch_tiers test runs rotkit_tier_digest under (a cap the machine lacks runs the best tier below it)")
set(ROTKIT_FMA_TIERS "avx2;avx512;neon" CACHE STRING
    "Tiers (simd_level() names) whose lane FMA is fused: their outputs must be identical bit for bit")
mark_as_advanced(ROTKIT_TIER_CAPS ROTKIT_FMA_TIERS)

# Lists travel as '|'-separated strings (a ';' would split the test's arguments). The emulator
# (qemu-aarch64 when cross-compiling) is prepended by the script itself: add_test does that
# only for a target named as the COMMAND.
string(REPLACE ";" "|" rotkit_tier_caps "${ROTKIT_TIER_CAPS}")
string(REPLACE ";" "|" rotkit_fma_tiers "${ROTKIT_FMA_TIERS}")
string(REPLACE ";" "|" rotkit_tier_emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
add_test(NAME batch_tiers_identical
         COMMAND ${CMAKE_COMMAND} "-DDIGEST=$<TARGET_FILE:rotkit_tier_digest>" "-DEMULATOR=${rotkit_tier_emulator}"
                 "-DCAPS=${rotkit_tier_caps}" "-DFMA_TIERS=${rotkit_fma_tiers}"
                 "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/tier-digests" -P ${CMAKE_CURRENT_SOURCE_DIR}/compare.cmake)
