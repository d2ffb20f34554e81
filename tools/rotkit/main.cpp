// rotkit command-line tool: the program. Everything else is rotkit_cli_lib (cli.hpp).
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + (argc > 0 ? argc : 0));
  return rotkit::cli::run(args, std::cout, std::cerr);
}
