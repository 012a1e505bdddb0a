// gaigen SPEC --out DIR [--summary] [--instrument] [--profile FILE]... [--only-used [FILE]...]
//        [--float TYPE]... [--version] [--help]:
// reads an algebra spec (and profiles), writes DIR/NAME.hpp, DIR/NAME.cpp and
// DIR/NAME_testing.hpp. Output files appear only when everything is valid.
#include <cstdio>
#include <iostream>

#include "cli.hpp"
#include "generate.hpp"

int main(int argc, char** argv) {
  std::string spec_path, out_dir;
  std::vector<std::string> profiles, only_used_profiles, floats;
  bool summary = false, instrument = false;
  CLI::App app(
      "Reads an algebra spec (docs/spec-format.md) and writes DIR/NAME.hpp, DIR/NAME.cpp and\n"
      "DIR/NAME_testing.hpp: the generic and specialized implementations for each float type.\n"
      "A bad spec: file:line:column: what is wrong, exit status 1; a bad command line: status 2.",
      "gaigen");
  five_models::cli::configure(app);
  app.add_option("SPEC", spec_path, "the algebra spec")->required();
  app.add_option("--out", out_dir, "write the generated files into this directory")->type_name("DIR");
  app.add_flag("--summary", summary, "print the algebra's types, functions and generated code size");
  app.add_flag(
      "--instrument", instrument,
      "a profiling build: the code counts calls and fallbacks and writes a profile at exit (docs/profile-format.md)");
  app.add_option("--profile", profiles,
                 "read a profile back: a specialization for every fallback it records; give several to merge them")
      ->type_name("FILE")
      ->allow_extra_args(false);
  CLI::Option* only_used = app.add_option("--only-used", only_used_profiles,
                                          "keep only the spec's functions that the profiles saw called; the files "
                                          "after it are profiles, as with --profile")
                               ->type_name("[FILE...]")
                               ->expected(0, -1);
  app.add_option("--float", floats, "emit this float type, replacing the spec's 'float' statement (repeatable)")
      ->type_name("TYPE")
      ->check(CLI::IsMember({"double", "float"}))
      ->allow_extra_args(false);
  if (int status = five_models::cli::parse(app, argc, argv); status >= 0) return status;
  std::erase(only_used_profiles, std::string());  // CLI11's value of a bare --only-used
  profiles.insert(profiles.end(), only_used_profiles.begin(), only_used_profiles.end());
  if (out_dir.empty() && !summary)
    return five_models::cli::usage_error(app, "nothing to do: give --out DIR and/or --summary");
  if (only_used->count() > 0 && profiles.empty())
    return five_models::cli::usage_error(app, "--only-used needs at least one profile");
  for (std::size_t i = 0; i < floats.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (floats[i] == floats[j]) return five_models::cli::usage_error(app, "--float " + floats[i] + " is given twice");
  const bool only_used_set = only_used->count() > 0;
  try {
    gaigen::Spec spec = gaigen::parse_spec_file(spec_path);
    if (!floats.empty()) spec.float_types = floats;
    gaigen::Generated g = gaigen::generate(std::move(spec), {profiles, only_used_set, instrument});
    if (!out_dir.empty()) gaigen::write_generated(g, out_dir);
    if (summary) std::cout << g.summary;
  } catch (const gaigen::SpecError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "gaigen: " << spec_path << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
