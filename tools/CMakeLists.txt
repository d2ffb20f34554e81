# The rotkit command-line tool (binary: <build>/tools/rotkit). Each subcommand lives in its
# own .cpp under rotkit/ and is registered from main.cpp (declarations in rotkit/common.hpp).
find_package(CLI11 CONFIG REQUIRED)

add_executable(rotkit_cli
  rotkit/main.cpp
  rotkit/convert.cpp
  rotkit/rates.cpp)
set_target_properties(rotkit_cli PROPERTIES OUTPUT_NAME rotkit)
target_link_libraries(rotkit_cli PRIVATE rotkit::rotkit rotkit_dev_flags CLI11::CLI11)
target_compile_definitions(rotkit_cli PRIVATE ROTKIT_VERSION="${PROJECT_VERSION}")

install(TARGETS rotkit_cli)
