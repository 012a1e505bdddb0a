// A program's command line on cli.hpp's convention, without CLI11 in the
// program's own translation unit: CLI11 is compiled once, in command.cpp
// (each file that includes CLI/CLI.hpp costs seconds more to compile).
//   five_models::cli::Command cmd("figure4", "what it does");
//   cmd.option("--runs", runs, "rounds").type_name("N").capture_default().at_least(1);
//   if (int status = cmd.parse(argc, argv); status >= 0) return status;
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace CLI {
class Option;
}

namespace five_models::cli {

class Option {
 public:
  explicit Option(CLI::Option* o) : o_(o) {}
  Option& type_name(const std::string& name);    // the value's name in --help: FILE, N, a|b|c
  Option& default_str(const std::string& text);  // the default shown in --help
  Option& capture_default();                     // show the bound variable's value as the default
  Option& required();
  Option& expected(int min, int max);                      // number of values (max -1: any)
  Option& one_per_occurrence();                            // --opt A --opt B, not --opt A B
  Option& delimiter(char c);                               // --opt a,b,c
  Option& at_least(long long min);                         // an integer >= min
  Option& between(long long min, long long max);           // an integer in min..max
  Option& one_of(const std::vector<std::string>& values);  // shown in --help as TYPE:{a,b}
  Option& positive_number();                               // a finite number > 0
  Option& needs(const Option& other);
  std::size_t count() const;  // how often it was given

 private:
  CLI::Option* o_;
};

class Command {
 public:
  Command(const std::string& name, const std::string& description);
  ~Command();
  Command(const Command&) = delete;
  Command& operator=(const Command&) = delete;

  Option option(const std::string& name, std::string& into, const std::string& help);
  Option option(const std::string& name, int& into, const std::string& help);
  Option option(const std::string& name, double& into, const std::string& help);
  Option option(const std::string& name, std::vector<std::string>& into, const std::string& help);
  Option flag(const std::string& name, bool& into, const std::string& help);
  void footer(const std::string& text);

  // -1 to go on, else the status to exit with (0 after --help or --version, 2 on a usage error).
  int parse(int argc, const char* const* argv);
  // "NAME: error: MESSAGE" and a pointer to --help on stderr; returns 2.
  int usage_error(const std::string& message) const;
  // The options given on the command line, by their long names.
  std::vector<std::string> given() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace five_models::cli
