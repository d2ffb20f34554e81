// rotkit command-line tool: builds the CLI11 application, registers the subcommands (one
// .cpp each, declared in common.hpp) and turns every error into a message on the error
// stream and an exit code (0 ok, 2 usage error, 3 invalid input).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <string>
#include <vector>

#include <rotkit/errors.hpp>

#include "cli.hpp"
#include "common.hpp"

#ifndef ROTKIT_VERSION
#define ROTKIT_VERSION "unknown"
#endif

namespace rotkit::cli {
namespace {

const char* const top_footer = R"(Examples:
  rotkit convert --from euler-ZYX --to matrix,quat-wxyz --deg 30 45 60
  rotkit convert --from quat-xyzw --to rpy --deg -- 0 0 -0.7071067811865476 0.7071067811865476
  rotkit convert --from matrix --to all --json 0 -1 0 1 0 0 0 0 1
  rotkit rates --seq ZYX --angles 10 20 30 --omega-body 0.1 0.2 0.3 --deg
  rotkit rates --seq zxz --angles 0.1 0.5 0.2 --rates 1 0 0 --json
  rotkit batch --from quat-xyzw --to euler-ZYX --deg --columns qx,qy,qz,qw --keep t imu.csv -o angles.csv
  rotkit draw --from euler-ZYX --deg --steps euler-ZYX -o steps.svg 30 45 60
  rotkit plot --from quat-xyzw --to euler-ZYX --deg --columns qx,qy,qz,qw --time t imu.csv -o angles.svg
  rotkit identify --known quat-xyzw --unknown euler --known-columns qx,qy,qz,qw --unknown-columns ex,ey,ez log.csv

'rotkit convert --help' lists the formats, units, ranges and checks;
'rotkit rates --help' the Euler-rate directions, frames and the gimbal-lock refusal;
'rotkit batch --help' the CSV columns, output names and bad-row modes;
'rotkit draw --help' the projection and the step panels; 'rotkit plot --help' the breaks and shading;
'rotkit identify --help' the conventions it tries, the tolerance and the JSON fields.
Exit codes: 0 ok, 2 usage error, 3 invalid input (identify: also "no convention fits"). Conventions: docs/CONVENTIONS.md.)";

// Values that CLI11 would take for options, rewritten before "--" (tokens after it are values
// anyway): "-.5" becomes "-0.5" (the same decimal number), and "-inf" / "-nan" are protected
// (common.hpp), so that negative numbers and non-finite values work as values everywhere.
std::vector<std::string> protect_values(const std::vector<std::string>& in) {
  std::vector<std::string> args;
  bool after_marker = false;
  for (std::string a : in) {
    if (a == "--") after_marker = true;
    if (!after_marker) {
      if (a.size() > 2 && a[0] == '-' && a[1] == '.' && a[2] >= '0' && a[2] <= '9') a.insert(1, "0");
      if (is_negative_non_finite(a)) a = protect_value(a);
    }
    args.push_back(a);
  }
  return args;
}

// A "-inf" or "-nan" before "--", for a token CLI11 found no place for.
std::string negative_non_finite_token(const std::vector<std::string>& args) {
  for (const std::string& a : args) {
    if (a == "--") break;
    if (is_negative_non_finite(a)) return a;
  }
  return {};
}

}  // namespace

void restores_values(CLI::Option* option) {
  option->transform([](std::string s) { return restore_value(std::move(s)); }, "", "");
}

int run(const std::vector<std::string>& in, std::ostream& out, std::ostream& err) {
  try {
    const Context ctx{out, err};
    CLI::App app{"rotkit " ROTKIT_VERSION " - 3-D rotations with every convention explicit.", "rotkit"};
    app.set_version_flag("--version", "rotkit " ROTKIT_VERSION);
    app.require_subcommand(1);
    app.footer(top_footer);
    register_convert(app, ctx);
    register_rates(app, ctx);
#ifndef ROTKIT_CLI_WITHOUT_BATCH  // the fuzz build (fuzz/CMakeLists.txt): no batch engine, no file-writing subcommands
    register_batch(app, ctx);
    register_draw(app, ctx);
    register_plot(app, ctx);
    register_identify(app, ctx);
#endif
    try {
      std::vector<std::string> args = protect_values(in);
      std::reverse(args.begin(), args.end());  // CLI11 consumes a reversed vector
      app.parse(args);
      return exit_ok;
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == 0) return app.exit(e, out, err);  // --help, --version
      const std::string bad = negative_non_finite_token(in);
      if (!bad.empty() && dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
        err << "rotkit: error: '" << bad << "' is not finite; NaN and Inf are not valid values\n";
        return exit_invalid;
      }
      err << "rotkit: error: " << restore_value(e.what()) << "\n"
          << "Run 'rotkit --help' or 'rotkit convert --help' for usage.\n";
      return exit_usage;
    }
  } catch (const cli_error& e) {
    err << "rotkit: error: " << e.message() << "\n";
    return e.code();
  } catch (const rotkit::invalid_input& e) {
    err << "rotkit: error: " << library_message(e) << "\n";
    return exit_invalid;
  } catch (const rotkit::singular_configuration& e) {
    err << "rotkit: error: " << library_message(e) << "\n";
    return exit_invalid;
  } catch (const std::exception& e) {
    err << "rotkit: error: internal error: " << e.what() << "\n";
    return exit_internal;
  } catch (...) {
    err << "rotkit: error: internal error: an unknown exception\n";
    return exit_internal;
  }
}

}  // namespace rotkit::cli
