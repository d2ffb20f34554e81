# A tiny project that uses rotkit the way users do: find_package from an install prefix
# (default), or add_subdirectory from a source tree (-DROTKIT_SOURCE_TREE=...).
cmake_minimum_required(VERSION 3.25)
project(rotkit_consumer LANGUAGES CXX)
if(ROTKIT_SOURCE_TREE)
  add_subdirectory(${ROTKIT_SOURCE_TREE} rotkit)
else()
  find_package(rotkit CONFIG REQUIRED)
endif()
add_executable(app main.cpp)
target_link_libraries(app PRIVATE rotkit::rotkit)
