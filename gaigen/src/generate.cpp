#include "generate.hpp"

#include "emit.hpp"
#include "output.hpp"
#include "profile.hpp"
#include "summary.hpp"

namespace gaigen {

Generated generate(Spec spec, const GenerateOptions& options) {
  apply_profiles(spec, options.profiles, options.only_used);
  Algebra algebra = make_algebra(spec);
  Expansion expansion = expand(spec, algebra);
  GeneratedCode code;
  try {
    code = emit(spec, algebra, expansion, {options.instrument});
  } catch (const std::overflow_error&) {  // the generic kernels hold every product of basis blades
    throw SpecError(spec.metric_where,
                    "the products of basis blades in this metric overflow gaigen's 64-bit rationals "
                    "(numerators and denominators within 2^63; see docs/spec-format.md, Limits)");
  }
  Generated g;
  g.name = spec.name;
  g.summary = summary(spec, algebra, expansion, code);
  g.files = {{spec.name + ".hpp", std::move(code.header)},
             {spec.name + ".cpp", std::move(code.source)},
             {spec.name + "_testing.hpp", std::move(code.testing)}};
  return g;
}

void write_generated(const Generated& g, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  for (const auto& [name, text] : g.files) files.emplace_back(dir / name, text);
  write_files(files);
}

}  // namespace gaigen
