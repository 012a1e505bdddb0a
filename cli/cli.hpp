// One command-line convention for every program of the project, on CLI11:
// --help lists every option with its default and allowed values, --version
// prints the project's version, --opt=value and --opt value both work, and a
// usage error prints "PROGRAM: what is wrong" (naming the option and the
// value) and a pointer to --help on stderr, and exits with status 2.
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <iostream>
#include <string>
#include <string_view>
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

// CLI11's words, in the form "OPTION: what is wrong with VALUE":
// "OPTION: N required TYPE missing" as "OPTION: missing value", and "Could
// not convert: OPTION = VALUE" as "OPTION: malformed value 'VALUE'"; any
// other message as it is. By hand: libstdc++'s std::regex recurses once a
// character and overflows the stack on a value as long as a command line
// allows.
inline std::string option_message(const std::string& message) {
  const std::string_view m = message;
  auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  constexpr std::string_view convert = "Could not convert: ";
  if (m.starts_with(convert)) {
    const std::string_view rest = m.substr(convert.size());
    const std::size_t end = std::size_t(std::find_if(rest.begin(), rest.end(), is_space) - rest.begin());
    const std::string_view value = rest.substr(std::min(rest.size(), end + 3));
    if (end > 0 && rest.substr(end, 3) == " = " && value.find_first_of("\n\r") == std::string_view::npos)
      return std::string(rest.substr(0, end)) + ": malformed value '" + std::string(value) + "'";
    return message;
  }
  // OPTION: ends the first word; then digits, " required ", and " missing" at the end.
  const std::size_t word = std::size_t(std::find_if(m.begin(), m.end(), is_space) - m.begin());
  if (word < 2 || m[word - 1] != ':' || word >= m.size() || m[word] != ' ') return message;
  std::string_view rest = m.substr(word + 1);
  std::size_t digits = 0;
  while (digits < rest.size() && rest[digits] >= '0' && rest[digits] <= '9') ++digits;
  rest.remove_prefix(digits);
  if (digits == 0 || !rest.starts_with(" required ") || !rest.ends_with(" missing") ||
      rest.size() < std::string_view(" required  missing").size() ||
      rest.find_first_of("\n\r") != std::string_view::npos)
    return message;
  return std::string(m.substr(0, word - 1)) + ": missing value";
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
    return usage_error(app, option_message(e.what()));
  }
}

}  // namespace five_models::cli
