# Benchmarks and the accuracy report. Each tool lives in its own folder.

# rotkit_link_peers(<target> <prefix>): the C++ peers rotkit is compared against, each one
# only if found (so every tool builds with any subset of them). For each peer found, <target>
# gets its headers as SYSTEM includes (their warnings do not meet our -Werror), its libraries,
# and the definition <prefix>_HAVE_KDL / _HAVE_CERES / _HAVE_GLM. Eigen is always there.
function(rotkit_link_peers target prefix)
  set(found Eigen)
  find_package(orocos_kdl QUIET)
  if(orocos_kdl_FOUND)
    target_include_directories(${target} SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
    target_link_libraries(${target} PRIVATE ${orocos_kdl_LIBRARIES})
    target_compile_definitions(${target} PRIVATE ${prefix}_HAVE_KDL)
    list(APPEND found "KDL ${orocos_kdl_VERSION}")
  endif()
  find_package(Ceres QUIET)
  if(Ceres_FOUND)
    target_link_libraries(${target} PRIVATE Ceres::ceres)
    target_compile_definitions(${target} PRIVATE ${prefix}_HAVE_CERES)
    list(APPEND found "Ceres ${Ceres_VERSION}")
  endif()
  find_path(ROTKIT_GLM_INCLUDE_DIR glm/gtc/quaternion.hpp)
  if(ROTKIT_GLM_INCLUDE_DIR)
    target_include_directories(${target} SYSTEM PRIVATE ${ROTKIT_GLM_INCLUDE_DIR})
    target_compile_definitions(${target} PRIVATE ${prefix}_HAVE_GLM)
    list(APPEND found "GLM (${ROTKIT_GLM_INCLUDE_DIR})")
  endif()
  list(JOIN found ", " found)
  message(STATUS "${target} peers: ${found}")
endfunction()

add_subdirectory(accuracy)
add_subdirectory(speed)
add_subdirectory(identify)
