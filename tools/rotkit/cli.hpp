// rotkit command-line tool as a library (target rotkit_cli_lib): main.cpp, the CLI fuzzer
// and tests call run() with the arguments and the streams to print to.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace rotkit::cli {

/// Runs the rotkit command line `args` (without the program name, e.g. {"convert", "--from",
/// "rpy", ...}), printing results to `out` and notes and errors to `err`.
/// @return the exit code: 0 ok, 2 usage error, 3 invalid input (1: an internal error, a bug).
///   Never throws for any arguments.
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace rotkit::cli
