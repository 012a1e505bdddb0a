// gaigen SPEC --out DIR [--summary] [--instrument] [--profile FILE]... [--only-used [FILE]...]
//        [--float TYPE]... [--version] [--help]:
// reads an algebra spec (and profiles), writes DIR/NAME.hpp, DIR/NAME.cpp and
// DIR/NAME_testing.hpp. Output files appear only when everything is valid.
#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "generate.hpp"

int main(int argc, char** argv) {
  std::string spec_path, out_dir;
  std::vector<std::string> profiles, only_used_profiles, floats;
  bool summary = false, instrument = false;
  five_models::cli::Command cmd(
      "gaigen",
      "Reads an algebra spec (docs/spec-format.md) and writes DIR/NAME.hpp, DIR/NAME.cpp and\n"
      "DIR/NAME_testing.hpp: the generic and specialized implementations for each float type.\n"
      "A bad spec: file:line:column: what is wrong, exit status 1; a bad command line: status 2.");
  cmd.option("SPEC", spec_path, "the algebra spec").required();
  cmd.option("--out", out_dir, "write the generated files into this directory").type_name("DIR");
  cmd.flag("--summary", summary, "print the algebra's types, functions and generated code size");
  cmd.flag(
      "--instrument", instrument,
      "a profiling build: the code counts calls and fallbacks and writes a profile at exit (docs/profile-format.md)");
  cmd.option("--profile", profiles,
             "read a profile back: a specialization for every fallback it records; give several to merge them")
      .type_name("FILE")
      .one_per_occurrence();
  five_models::cli::Option only_used = cmd.option("--only-used", only_used_profiles,
                                                  "keep only the spec's functions that the profiles saw called; the "
                                                  "files after it are profiles, as with --profile")
                                           .type_name("[FILE...]")
                                           .expected(0, -1);
  cmd.option("--float", floats, "emit this float type, replacing the spec's 'float' statement (repeatable)")
      .type_name("TYPE")
      .one_of({"double", "float"})
      .one_per_occurrence();
  if (int status = cmd.parse(argc, argv); status >= 0) return status;
  std::erase(only_used_profiles, std::string());  // CLI11's value of a bare --only-used
  profiles.insert(profiles.end(), only_used_profiles.begin(), only_used_profiles.end());
  if (out_dir.empty() && !summary) return cmd.usage_error("nothing to do: give --out DIR and/or --summary");
  if (only_used.count() > 0 && profiles.empty()) return cmd.usage_error("--only-used needs at least one profile");
  for (std::size_t i = 0; i < floats.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (floats[i] == floats[j]) return cmd.usage_error("--float " + floats[i] + " is given twice");
  const bool only_used_set = only_used.count() > 0;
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
