// gaigen-ui's logic, without a widget: the spec being edited, whose text is
// the one truth (every edit rewrites a line of it and parses it again, so the
// lists and the text cannot drift apart), its parse error located at
// line:column, generation through the library the gaigen command uses
// (generate.hpp), and a profile's report read back.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "generate.hpp"
#include "spec.hpp"

namespace gaigen::ui {

// A SpecError's message "file:line:column: what", taken apart.
struct ErrorAt {
  std::string message;       // the whole message
  int line = 0, column = 0;  // 0 when it is about the whole file
};
ErrorAt locate(const std::string& message, const std::string& file);

class SpecDocument {
 public:
  // A new spec (a small 3D Euclidean algebra) named `file`.
  explicit SpecDocument(std::string file = "untitled.gaspec");
  // Reads a spec file (as the gaigen command does); throws SpecError when it
  // cannot be read. A file that does not parse is loaded, with its error.
  static SpecDocument load(const std::string& path);
  void save(const std::string& path);

  const std::string& file() const { return file_; }
  const std::string& text() const { return text_; }
  void set_text(std::string text);
  bool ok() const { return spec_.has_value(); }
  const Spec& spec() const;  // throws std::logic_error when !ok()
  const std::optional<ErrorAt>& error() const { return error_; }

  // Edits. Each changes one line of the text and parses again; the text may
  // then have an error (e.g. a removed type that a function still takes).
  void add_type(const std::string& name, const std::string& blades);  // "type NAME = BLADES" after the last type
  void add_function(const std::string& words);                        // "function WORDS" after the last function
  void set_metric(const std::string& a, const std::string& b,
                  const std::string& value);  // replaces or adds "metric A.B = V"
  void remove_line(int line);                 // 1-based; a type's or a function's line (TypeSpec/FunctionSpec::where)
  int line_count() const;
  std::string line(int line) const;  // 1-based, without the newline

  // Generation through gaigen's library (the text as it is now); throws SpecError.
  Generated generate(const GenerateOptions& options = {}) const;

 private:
  void reparse();
  void insert_line(int after, const std::string& line);  // after line `after` (0: at the top)
  int last_line_starting(const std::string& word) const;
  std::string file_, text_;
  std::optional<Spec> spec_;
  std::optional<ErrorAt> error_;
};

// What a profile reports, for the window's list (docs/profile-format.md).
struct ProfileReport {
  struct Fallback {
    std::uint64_t count = 0;
    std::string float_type, id, function;  // "double", "@1", "op vector normalizedPoint"
    int line = 0;
  };
  std::vector<Fallback> fallbacks;        // missing specializations, as recorded, most calls first
  std::vector<std::string> to_add;        // "function ..." lines that reading it back adds (the @ID chains resolved)
  std::vector<std::string> types_to_add;  // "type ..." lines for the synthetic types those take
  std::vector<std::string> unused;        // the spec's functions no profile saw called ("gp vector vector")
  std::vector<int> unused_lines;          // their lines in the spec
};
// Reads `profile` against the document's spec; throws SpecError at
// profile:line:column for a profile that is not of this spec or not whole.
ProfileReport read_profile(const SpecDocument& doc, const std::string& profile);
// Adds the report's types and functions to the spec's text and, with
// remove_unused, deletes the unused functions' lines.
void apply_profile(SpecDocument& doc, const ProfileReport& report, bool remove_unused);

// "gp vector vector", "grade rotor 2": a function as the spec writes it.
std::string function_words(const FunctionSpec& f);

}  // namespace gaigen::ui
