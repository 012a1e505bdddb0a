// gaigen SPEC --out DIR [--summary] [--instrument] [--profile FILE]... [--only-used]:
// reads an algebra spec (and profiles), writes DIR/NAME.hpp, DIR/NAME.cpp and
// DIR/NAME_testing.hpp. Output files appear only when everything is valid.
#include <cstdio>
#include <iostream>

#include "generate.hpp"

static int usage(const char* message) {
  if (message) std::cerr << "gaigen: " << message << "\n";
  std::cerr << "usage: gaigen SPEC --out DIR [--summary] [--instrument] [--profile FILE]... [--only-used [FILE]...]\n"
               "       gaigen SPEC --summary\n"
               "Reads an algebra spec (docs/spec-format.md) and writes DIR/NAME.hpp and\n"
               "DIR/NAME.cpp: the generic and specialized implementations for each float type.\n"
               "--summary      prints the algebra's types, functions and generated code size.\n"
               "--instrument   a profiling build: the code counts calls and fallbacks and writes\n"
               "               a profile at exit (docs/profile-format.md).\n"
               "--profile F    reads a profile back: adds a specialization for every fallback it\n"
               "               records. Give several to merge them.\n"
               "--only-used    keeps only the spec's functions that the profiles saw called;\n"
               "               the files after it are profiles, as with --profile.\n";
  return 2;
}

int main(int argc, char** argv) {
  std::string spec_path, out_dir;
  std::vector<std::string> profiles;
  bool summary = false, instrument = false, only_used = false, after_only_used = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    bool option = !a.empty() && a[0] == '-';
    if (option) after_only_used = false;
    if (a == "--out") {
      if (++i == argc) return usage("--out needs a directory");
      out_dir = argv[i];
    } else if (a == "--summary") {
      summary = true;
    } else if (a == "--instrument") {
      instrument = true;
    } else if (a == "--profile") {
      if (++i == argc) return usage("--profile needs a file");
      profiles.push_back(argv[i]);
    } else if (a == "--only-used") {
      only_used = after_only_used = true;
    } else if (a == "--help" || a == "-h") {
      usage(nullptr);
      return 0;
    } else if (option) {
      return usage(("unknown option '" + a + "'").c_str());
    } else if (spec_path.empty()) {
      spec_path = a;
    } else if (after_only_used) {
      profiles.push_back(a);
    } else {
      return usage("more than one spec given");
    }
  }
  if (spec_path.empty()) return usage("no spec given");
  if (out_dir.empty() && !summary) return usage("nothing to do: give --out DIR and/or --summary");
  if (only_used && profiles.empty()) return usage("--only-used needs at least one profile");
  try {
    gaigen::Generated g = gaigen::generate(gaigen::parse_spec_file(spec_path), {profiles, only_used, instrument});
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
