// gaigen SPEC --out DIR [--summary]: reads an algebra spec, writes DIR/NAME.hpp
// and DIR/NAME.cpp. Output files appear only when the whole spec is valid.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "emit.hpp"
#include "output.hpp"
#include "summary.hpp"

namespace fs = std::filesystem;

static int usage(const char* message) {
  if (message) std::cerr << "gaigen: " << message << "\n";
  std::cerr << "usage: gaigen SPEC --out DIR [--summary]\n"
               "       gaigen SPEC --summary\n"
               "Reads an algebra spec (docs/spec-format.md) and writes DIR/NAME.hpp and\n"
               "DIR/NAME.cpp: the generic and specialized implementations for each float type.\n"
               "--summary prints the algebra's types, functions and generated code size.\n";
  return 2;
}

int main(int argc, char** argv) {
  std::string spec_path, out_dir;
  bool summary = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--out") {
      if (++i == argc) return usage("--out needs a directory");
      out_dir = argv[i];
    } else if (a == "--summary") {
      summary = true;
    } else if (a == "--help" || a == "-h") {
      usage(nullptr);
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      return usage(("unknown option '" + a + "'").c_str());
    } else if (spec_path.empty()) {
      spec_path = a;
    } else {
      return usage("more than one spec given");
    }
  }
  if (spec_path.empty()) return usage("no spec given");
  if (out_dir.empty() && !summary) return usage("nothing to do: give --out DIR and/or --summary");
  try {
    gaigen::Spec spec = gaigen::parse_spec_file(spec_path);
    gaigen::Algebra algebra = gaigen::make_algebra(spec);
    gaigen::Expansion expansion = gaigen::expand(spec, algebra);
    gaigen::GeneratedCode code;
    try {
      code = gaigen::emit(spec, algebra, expansion);
    } catch (const std::overflow_error&) {   // the generic kernels hold every product of basis blades
      throw gaigen::SpecError(spec.metric_where, "the products of basis blades in this metric overflow gaigen's 64-bit rationals "
                                                 "(numerators and denominators within 2^63; see docs/spec-format.md, Limits)");
    }
    if (!out_dir.empty()) {
      fs::create_directories(out_dir);
      gaigen::write_files({{fs::path(out_dir) / (spec.name + ".hpp"), code.header},
                   {fs::path(out_dir) / (spec.name + ".cpp"), code.source},
                   {fs::path(out_dir) / (spec.name + "_testing.hpp"), code.testing}});
    }
    if (summary) std::cout << gaigen::summary(spec, algebra, expansion, code);
  } catch (const gaigen::SpecError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "gaigen: " << spec_path << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
