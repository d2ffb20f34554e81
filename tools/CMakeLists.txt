# The rotkit command-line tool (binary: <build>/tools/rotkit): a small library (rotkit_cli_lib,
# rotkit::cli::run in rotkit/cli.hpp; each subcommand in its own .cpp, declared in
# rotkit/common.hpp) plus a main that hands it argv. The CLI fuzzer links the same library.
find_package(CLI11 CONFIG REQUIRED)
find_package(FastFloat CONFIG REQUIRED)  # read_number (common.hpp): exact decimal parsing

add_library(rotkit_cli_lib STATIC
  rotkit/run.cpp
  rotkit/convert.cpp
  rotkit/rates.cpp
  rotkit/batch.cpp
  rotkit/csv.cpp
  rotkit/row_convert.cpp
  rotkit/output_file.cpp
  rotkit/svg.cpp
  rotkit/draw.cpp
  rotkit/draw_steps.cpp
  rotkit/draw_scene.cpp
  rotkit/plot.cpp
  rotkit/plot_render.cpp
  rotkit/identify.cpp)
find_package(Threads REQUIRED)
target_include_directories(rotkit_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/rotkit)
target_link_libraries(rotkit_cli_lib PUBLIC rotkit::rotkit CLI11::CLI11 FastFloat::fast_float PRIVATE rotkit_dev_flags Threads::Threads)
target_compile_definitions(rotkit_cli_lib PRIVATE ROTKIT_VERSION="${PROJECT_VERSION}")

add_executable(rotkit_cli rotkit/main.cpp)
set_target_properties(rotkit_cli PROPERTIES OUTPUT_NAME rotkit)
target_link_libraries(rotkit_cli PRIVATE rotkit_cli_lib rotkit_dev_flags)

install(TARGETS rotkit_cli)
