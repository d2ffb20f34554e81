# Compile-time checks of the typed frame layer (include/rotkit/typed.hpp), run by ctest:
#  - typed_frames_<case>: a mismatched composition must FAIL to compile with rotkit's
#    static_assert message (and a positive control must compile);
#  - typed_frames_zero_cost: the typed and untyped versions of the same computations compile
#    to identical instruction sequences (-O2), with ${CMAKE_CXX_COMPILER} and, if installed,
#    clang++.
get_target_property(_rotkit_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(_rotkit_flags -I${PROJECT_SOURCE_DIR}/include)
foreach(dir IN LISTS _rotkit_eigen_inc)
  list(APPEND _rotkit_flags -I${dir})
endforeach()
set(_py /usr/bin/python3)
set(_src ${CMAKE_CURRENT_SOURCE_DIR}/frame_mismatch.cpp)
set(_check ${CMAKE_CURRENT_SOURCE_DIR}/check_compile.py)

add_test(NAME typed_frames_ok
         COMMAND ${_py} ${_check} ${CMAKE_CXX_COMPILER} ${_src} OK pass -- ${_rotkit_flags} -Wall -Wextra -Werror)
foreach(case ROT_ROT ROT_VEC VEC_ADD QUAT)
  string(TOLOWER ${case} lc)
  add_test(NAME typed_frames_rejects_${lc}
           COMMAND ${_py} ${_check} ${CMAKE_CXX_COMPILER} ${_src} MISMATCH_${case} fail
                   "static.assert.*frame mismatch" -- ${_rotkit_flags})
endforeach()
# inverse() swaps the tags: assigning it to the unswapped type is an ordinary type error.
add_test(NAME typed_frames_rejects_inverse
         COMMAND ${_py} ${_check} ${CMAKE_CXX_COMPILER} ${_src} MISMATCH_INVERSE fail
                 "conversion from.*Rot<Body, ?World|no viable conversion from.*Rot<Body, ?World" -- ${_rotkit_flags})

set(_zc_compilers --compiler ${CMAKE_CXX_COMPILER} --require-identical ${CMAKE_CXX_COMPILER})
find_program(ROTKIT_CLANGXX NAMES clang++ clang++-14)
if(ROTKIT_CLANGXX AND NOT ROTKIT_CLANGXX STREQUAL CMAKE_CXX_COMPILER)
  list(APPEND _zc_compilers --compiler ${ROTKIT_CLANGXX} --require-identical ${ROTKIT_CLANGXX})
endif()
add_test(NAME typed_frames_zero_cost
         COMMAND ${_py} ${CMAKE_CURRENT_SOURCE_DIR}/check_zero_cost.py ${CMAKE_CURRENT_SOURCE_DIR}/zero_cost.cpp
                 ${_rotkit_flags} ${_zc_compilers})
set_tests_properties(typed_frames_zero_cost PROPERTIES PASS_REGULAR_EXPRESSION "PASS: the typed layer costs nothing"
                     FAIL_REGULAR_EXPRESSION "FAIL")
