// An algebra spec as read from its text file (see docs/spec-format.md).
#pragma once
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "algebra.hpp"
#include "function_kinds.hpp"

namespace gaigen {

struct Location {
  std::string file;
  int line = 0, column = 0;
  // "file:line:column", or "file" for an error about the whole file.
  std::string str() const {
    return line == 0 ? file : file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

// A spec error: "file:line:column: what is wrong".
struct SpecError : std::runtime_error {
  SpecError(const Location& at, const std::string& what) : std::runtime_error(at.str() + ": " + what) {}
};

// One coordinate of a specialized type: a basis blade as the spec wrote it
// (sign -1 when its factors were not in basis order, e.g. e3^e1), and an
// optional constant value.
struct Slot {
  Blade blade = 0;
  int sign = 1;
  std::string identifier;  // field name, from the spelling: e3^e1 -> e3_e1
  std::optional<Rational> constant;
};

struct TypeSpec {
  std::string name;
  std::vector<Slot> slots;
  bool synthetic = false;  // declared by the generator, not the spec
  Location where;
};

struct ConstantSpec {
  std::string name;
  BladeSum value;
  Location where;
};

struct FunctionSpec {
  FunctionKind kind;
  std::vector<std::string> argument_types;
  int grade = -1;  // for grade selection
  Location where;
};

struct Spec {
  std::string file;
  std::string hash;  // of the spec's text: "fnv1a64:0123456789abcdef"
  std::string name;
  std::vector<std::string> basis;
  std::vector<std::vector<Rational>> metric;
  Location metric_where;  // the largest metric entry (the basis statement if none): where an overflow of the algebra's
                          // constants is reported
  std::vector<std::string> float_types;  // "double", "float"
  int lanes = 1;                         // `lanes N`: specialized functions N coordinates at a time (lanes.hpp)
  std::vector<TypeSpec> types;
  std::vector<ConstantSpec> constants;
  std::vector<FunctionSpec> functions;
};

inline constexpr size_t max_spec_bytes = size_t(64) << 20;  // a spec file's size limit
Spec parse_spec_file(const std::string& path);
Spec parse_spec(const std::string& text, const std::string& file);

}  // namespace gaigen
