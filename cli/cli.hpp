// One command-line convention for every program of the project, on CLI11:
// --help lists every option with its default and allowed values, --version
// prints the project's version, --opt=value and --opt value both work, and a
// usage error prints "PROGRAM: what is wrong" (naming the option and the
// value) and a pointer to --help on stderr, and exits with status 2.
#pragma once

#include <CLI/CLI.hpp>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

namespace five_models::cli {

inline constexpr int usage_status = 2;

// An App with --version. Each option shows its default with
// capture_default_str() or default_str(...) (not option_defaults()->
// always_capture_default(), which makes CLI11 2.1 drop a bare
// `--opt` of expected(0, -1) when a positional argument is declared).
inline void configure(CLI::App& app) {
  app.set_version_flag("--version", std::string(app.get_name()) + " " + FIVE_MODELS_VERSION,
                       "print the version and exit");
  app.get_formatter()->column_width(34);
}

// A usage error found after parsing: the message, a pointer to --help,
// status 2.
inline int usage_error(const CLI::App& app, const std::string& message) {
  std::cerr << app.get_name() << ": error: " << message << "\n"
            << "Run '" << app.get_name() << " --help' for the options.\n";
  return usage_status;
}

// Parses the command line. Returns -1 to go on, else the status to exit with:
// 0 after --help or --version (printed on stdout), 2 after a usage error.
inline int parse(CLI::App& app, int argc, const char* const* argv) {
  try {
    app.parse(argc, argv);
    return -1;
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    // An unknown option first: CLI11 checks required options before extras.
    std::string unknown;
    for (const std::string& a : app.remaining()) {
      if (!unknown.empty()) unknown += "; ";
      unknown += (a.size() > 1 && a[0] == '-' ? "unknown option '" : "unexpected argument '") + a + "'";
    }
    if (!unknown.empty()) return usage_error(app, unknown);
    // CLI11's words, in the form "OPTION: what is wrong with VALUE".
    static const std::regex missing("^(\\S+): [0-9]+ required .* missing$");
    static const std::regex convert("^Could not convert: (\\S+) = (.*)$");
    std::string message = e.what();
    message = std::regex_replace(message, missing, "$1: missing value");
    message = std::regex_replace(message, convert, "$1: malformed value '$2'");
    return usage_error(app, message);
  }
}

}  // namespace five_models::cli
