#include "summary.hpp"

#include <algorithm>
#include <sstream>

namespace gaigen {

static size_t lines(const std::string& s) { return size_t(std::count(s.begin(), s.end(), '\n')); }

std::string summary(const Spec& spec, const Algebra& alg, const Expansion& e, const GeneratedCode& code) {
  std::ostringstream o;
  o << "== " << spec.name << " (" << spec.file << ") ==\n";
  o << "basis (" << alg.dimension() << "):";
  for (const auto& b : spec.basis) o << " " << b;
  o << "\nmetric:";
  for (int i = 0; i < alg.dimension(); ++i)
    for (int j = i; j < alg.dimension(); ++j)
      if (!alg.metric(i, j).is_zero())
        o << " " << spec.basis[i] << "." << spec.basis[j] << "=" << alg.metric(i, j).to_string();
  o << "\nfloat types:";
  for (const auto& f : spec.float_types) o << " " << f;
  o << "\ntypes (" << e.types.size() << "):\n";
  for (const auto& t : e.types) {
    o << "  " << t.name << (t.synthetic ? " (synthetic)" : "") << ":";
    for (const Slot& s : t.slots) {
      std::string name = s.identifier;
      std::replace(name.begin(), name.end(), '_', '^');
      o << " " << name << (s.constant ? "=" + s.constant->to_string() : "");
    }
    o << "\n";
  }
  o << "constants:";
  for (const auto& [name, type] : e.constant_types) o << " " << name << " (" << type << ")";
  o << "\nspecialized functions (" << e.functions.size() << "):\n";
  for (const auto& f : e.functions) {
    o << "  " << f.name << "(";
    for (size_t i = 0; i < f.argument_types.size(); ++i) o << (i ? ", " : "") << f.argument_types[i];
    if (f.scalar_argument) o << ", F";
    o << ") -> " << f.result_type << "  [" << f.multiplications << " mul]\n";
  }
  for (const auto& note : e.not_specialized) o << "  not specialized: " << note << "\n";
  o << "generic: one multivector type, all functions, 6 products x " << (alg.dimension() + 1) * (alg.dimension() + 1)
    << " grade pairs\n";
  o << "generated code: " << spec.name << ".hpp " << code.header.size() << " bytes (" << lines(code.header)
    << " lines), " << spec.name << ".cpp " << code.source.size() << " bytes (" << lines(code.source) << " lines)\n\n";
  return o.str();
}

}  // namespace gaigen
