// rotkit command-line tool: builds the CLI11 application, registers the subcommands (one
// .cpp each, declared in common.hpp) and turns every error into a message on stderr and an
// exit code (0 ok, 2 usage error, 3 invalid input).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <iostream>
#include <string>
#include <vector>

#include <rotkit/errors.hpp>

#include "common.hpp"

#ifndef ROTKIT_VERSION
#define ROTKIT_VERSION "unknown"
#endif

namespace {

const char* const top_footer = R"(Examples:
  rotkit convert --from euler-ZYX --to matrix,quat-wxyz --deg 30 45 60
  rotkit convert --from quat-xyzw --to rpy --deg -- 0 0 -0.7071067811865476 0.7071067811865476
  rotkit convert --from matrix --to all --json 0 -1 0 1 0 0 0 0 1
  rotkit rates --seq ZYX --angles 10 20 30 --omega-body 0.1 0.2 0.3 --deg
  rotkit rates --seq zxz --angles 0.1 0.5 0.2 --rates 1 0 0 --json

'rotkit convert --help' lists the formats, units, ranges and checks;
'rotkit rates --help' the Euler-rate directions, frames and the gimbal-lock refusal.
Exit codes: 0 ok, 2 usage error, 3 invalid input. Conventions: docs/CONVENTIONS.md.)";

// CLI11 reads "-0.5" as a value (a dash followed by a digit), but "-.5" as the short option
// "-.". Rewrite such tokens to "-0.5" (the same decimal number) so that negative numbers work
// as values with or without "--". Tokens after "--" are left alone (they are values anyway).
std::vector<std::string> protect_negative_numbers(int argc, char** argv) {
  std::vector<std::string> args;
  bool after_marker = false;
  for (int n = 1; n < argc; ++n) {
    std::string a = argv[n];
    if (a == "--") after_marker = true;
    if (!after_marker && a.size() > 2 && a[0] == '-' && a[1] == '.' && a[2] >= '0' && a[2] <= '9')
      a.insert(1, "0");
    args.push_back(a);
  }
  return args;
}

// "-inf" or "-nan" (any case) before "--": CLI11 takes it for an unknown option; the user
// meant a (non-finite, hence invalid) value.
std::string negative_non_finite_token(int argc, char** argv) {
  for (int n = 1; n < argc; ++n) {
    std::string a = argv[n];
    if (a == "--") break;
    std::transform(a.begin(), a.end(), a.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (a == "-inf" || a == "-infinity" || a.rfind("-nan", 0) == 0) return argv[n];
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rotkit::cli;
  CLI::App app{"rotkit " ROTKIT_VERSION " - 3-D rotations with every convention explicit.", "rotkit"};
  app.set_version_flag("--version", "rotkit " ROTKIT_VERSION);
  app.require_subcommand(1);
  app.footer(top_footer);
  register_convert(app);
  register_rates(app);

  try {
    std::vector<std::string> args = protect_negative_numbers(argc, argv);
    std::reverse(args.begin(), args.end());  // CLI11 consumes a reversed vector
    app.parse(args);
    return exit_ok;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    const std::string bad = negative_non_finite_token(argc, argv);
    if (!bad.empty() && dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
      std::cerr << "rotkit: error: '" << bad << "' is not finite; NaN and Inf are not valid values\n";
      return exit_invalid;
    }
    std::cerr << "rotkit: error: " << e.what() << "\n"
              << "Run 'rotkit --help' or 'rotkit convert --help' for usage.\n";
    return exit_usage;
  } catch (const cli_error& e) {
    std::cerr << "rotkit: error: " << e.what() << "\n";
    return e.code();
  } catch (const rotkit::invalid_input& e) {
    std::cerr << "rotkit: error: " << e.what() << "\n";
    return exit_invalid;
  } catch (const std::exception& e) {
    std::cerr << "rotkit: error: internal error: " << e.what() << "\n";
    return exit_internal;
  }
}
