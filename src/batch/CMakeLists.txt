# The batch engine (rotkit/batch.hpp): compiled code, linked into the rotkit::rotkit target.
# One translation unit per instruction set, each with its own -m flags; batch.cpp picks the
# best one the machine has at run time, so the library itself is built portably.
find_package(Threads REQUIRED)
find_path(ROTKIT_XSIMD_INCLUDE xsimd/xsimd.hpp REQUIRED)
find_path(ROTKIT_SLEEF_INCLUDE sleef.h REQUIRED)
find_library(ROTKIT_SLEEF_LIBRARY sleef REQUIRED)

# ---- the ISA tiers -------------------------------------------------------------------------
# Each tier's instruction-set extensions, in one list: its translation unit is compiled with
# -m<ext> for each, and batch.cpp takes the tier only on a CPU where
# __builtin_cpu_supports("<ext>") holds for each (tier_isa.hpp, generated below from the same
# list), so the run-time check cannot miss an extension the compiler was allowed to use. Every
# name here is both a GCC/Clang -m option and a __builtin_cpu_supports feature name (the
# compiler rejects an unknown feature name). The ctest batch_tier_isa
# (scripts/check-tier-isa.cmake) compares the options each tier object is really compiled with
# against this list. NEON (AdvSIMD) is part of the aarch64 baseline: no extension, no check.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(ROTKIT_TIER_ISA_sse2 sse2)
  set(ROTKIT_TIER_ISA_avx2 avx2 fma)
  set(ROTKIT_TIER_ISA_avx512 avx512f avx512dq fma)
endif()
set(ROTKIT_ISA_TIERS sse2 avx2 avx512 neon)

# tier_isa.hpp: ROTKIT_TIER_CPU_HAS_<TIER>() for each tier, the run-time half of the list.
set(rotkit_tier_isa_defs "")
foreach(tier IN LISTS ROTKIT_ISA_TIERS)
  string(TOUPPER ${tier} TIER)
  set(cond "")
  foreach(ext IN LISTS ROTKIT_TIER_ISA_${tier})
    if(cond)
      string(APPEND cond " && ")
    endif()
    string(APPEND cond "__builtin_cpu_supports(\"${ext}\")")
  endforeach()
  if(NOT cond)
    set(cond "true")
  endif()
  list(JOIN ROTKIT_TIER_ISA_${tier} " " exts)
  set(what "${exts}")
  if(NOT what)
    set(what "none (the target's baseline)")
  endif()
  string(APPEND rotkit_tier_isa_defs
         "/// The ${tier} tier's extensions: ${what}\n#define ROTKIT_TIER_ISA_${TIER} \"${exts}\"\n"
         "#define ROTKIT_TIER_CPU_HAS_${TIER}() (${cond})\n")
endforeach()
configure_file(tier_isa.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/tier_isa.hpp @ONLY)

# (The element operations, elements.cpp and the files after it, run on the baseline
# instruction set: no lane kernels.)
add_library(rotkit_batch STATIC batch.cpp convert.cpp element.cpp tier_scalar.cpp elements.cpp rates.cpp angles.cpp
            projection.cpp lie.cpp sequences.cpp groups.cpp vectors.cpp)
target_sources(rotkit_batch PRIVATE degrees.cpp operands.cpp)
set_target_properties(rotkit_batch PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME batch)
target_include_directories(rotkit_batch
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(rotkit_batch SYSTEM PRIVATE ${ROTKIT_XSIMD_INCLUDE} ${ROTKIT_SLEEF_INCLUDE})
target_compile_features(rotkit_batch PUBLIC cxx_std_17)
target_link_libraries(rotkit_batch PUBLIC Eigen3::Eigen PRIVATE Threads::Threads ${ROTKIT_SLEEF_LIBRARY}
                      $<BUILD_INTERFACE:rotkit_dev_flags>)
# (rotkit_dev_flags also gives -ffp-contract=off: every tier evaluates the kernels as written.)

# Each ISA tier's object is private to it. Compiled alone (an OBJECT library with the tier's
# flags), it still defines the inline functions and templates its code uses (rotkit's
# helpers, std::min, ... : weak, in COMDAT groups), compiled for its instruction set; left
# as they are, the linker would keep one copy of each for the whole program, perhaps the
# AVX-512 one for code that runs on any machine (and at -O0 such copies abound). So the
# object is rewritten before it goes into the library: every symbol but the tier's entry
# range_fn_<tier>() made local (--keep-global-symbol) and its section groups dissolved
# (--remove-section=.group: a local symbol in a group the linker discards for another
# object's copy would be left without its code). Nothing compiled for the tier can then be
# reached except through its entry, and nothing else can be resolved to it. (The tier's copies
# are its own: a function-local static of an inline helper would be one per tier, which is
# harmless for the constants rotkit's helpers keep there.)
# scripts/check-tier-symbols.sh (ctests batch_tier_symbols and, on a Debug build of the
# library, batch_tier_symbols_debug) holds the library to that.
if(NOT CMAKE_OBJCOPY)
  message(FATAL_ERROR "rotkit_batch: objcopy (binutils) is needed to make each ISA tier's object private to it")
endif()
foreach(tier IN LISTS ROTKIT_ISA_TIERS)
  set(obj rotkit_batch_tier_${tier})
  add_library(${obj} OBJECT tier_${tier}.cpp)
  # (EXPORT_COMPILE_COMMANDS: the ctest batch_tier_isa reads the real command lines.)
  set_target_properties(${obj} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_COMPILE_COMMANDS ON)
  target_include_directories(${obj} PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}
                             ${PROJECT_SOURCE_DIR}/src)
  target_include_directories(${obj} SYSTEM PRIVATE ${ROTKIT_XSIMD_INCLUDE} ${ROTKIT_SLEEF_INCLUDE})
  target_compile_features(${obj} PRIVATE cxx_std_17)
  target_link_libraries(${obj} PRIVATE Eigen3::Eigen rotkit_dev_flags)
  list(TRANSFORM ROTKIT_TIER_ISA_${tier} PREPEND "-m" OUTPUT_VARIABLE flags)
  # -fno-gnu-unique: g++ gives the static locals of templates (run_lanes' pads) STB_GNU_UNIQUE
  # binding, which objcopy leaves global; weak instead, they are made local with the rest.
  target_compile_options(${obj} PRIVATE ${flags} $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
  # The entry's mangled name: rotkit::batch::engine::range_fn_<tier>().
  string(LENGTH "range_fn_${tier}" len)
  set(entry "_ZN6rotkit5batch6engine${len}range_fn_${tier}Ev")
  set(private ${CMAKE_CURRENT_BINARY_DIR}/tier_${tier}.private.o)
  add_custom_command(
    OUTPUT ${private}
    COMMAND ${CMAKE_OBJCOPY} --remove-section=.group --keep-global-symbol=${entry} $<TARGET_OBJECTS:${obj}> ${private}
    DEPENDS ${obj} $<TARGET_OBJECTS:${obj}>
    COMMENT "Making the ${tier} tier's symbols private to it (all but range_fn_${tier})"
    VERBATIM)
  target_sources(rotkit_batch PRIVATE ${private})
endforeach()
install(TARGETS rotkit_batch EXPORT rotkitTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
