# The lecture, runnable: one small program per topic. Each prints what it demonstrates,
# verifies its own claims numerically and exits non-zero if one fails; ctest runs each and
# also requires its key line (run_example.cmake).
set(ROTKIT_EXAMPLES
  rotation_2d         "p_1 = \\(√3, 1\\)"
  direction_cosines   "equals Rz\\(90°\\)"
  axis_rotations      "non-commutative"
  intrinsic_extrinsic "intrinsic ZYX \\(ψ, θ, φ\\) ≡ extrinsic xyz \\(φ, θ, ψ\\)"
  euler_zyx           "φ = −atan2\\(r12, r22\\)"
  chains              "R_04 = Rz\\(θ1\\) Rx\\(θ2\\) Rz\\(45°\\) Rx\\(θ3\\)"
  roll_pitch_yaw      "rpy\\(r, p, y\\) = Rz\\(y\\) Ry\\(p\\) Rx\\(r\\)"
  euler_rates         "at θ = 90° the inverse map refuses"
  rdot                "Ṙ = S\\(ω_A\\) R"
  quaternions         "ijk = −1"
  integration_drift   "stays on SO\\(3\\) to machine precision"
  typed_frames        "swaps the tags"
)
list(LENGTH ROTKIT_EXAMPLES _n)
math(EXPR _last "${_n} - 1")
foreach(i RANGE 0 ${_last} 2)
  math(EXPR j "${i} + 1")
  list(GET ROTKIT_EXAMPLES ${i} name)
  list(GET ROTKIT_EXAMPLES ${j} key)
  add_executable(example_${name} ${name}.cpp)
  target_link_libraries(example_${name} PRIVATE rotkit::rotkit rotkit_dev_flags)
  if(ROTKIT_BUILD_TESTS)
    add_test(NAME example_${name}
             COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:example_${name}> "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" "-DKEY=\\[ok\\] [^\n]*${key}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_example.cmake)
  endif()
endforeach()
