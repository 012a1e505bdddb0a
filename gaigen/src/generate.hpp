// The whole generation, as the gaigen command runs it: a parsed spec (and
// profiles) -> algebra -> expansion -> code and summary; then the files,
// written all or nothing. The command (main.cpp) and gaigen-ui call this.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "spec.hpp"

namespace gaigen {

struct GenerateOptions {
  std::vector<std::string> profiles;  // read back (apply_profiles)
  bool only_used = false;             // keep only the functions the profiles saw called
  bool instrument = false;            // a profiling build
};

struct Generated {
  std::string name;                                        // the algebra's
  std::string summary;                                     // as --summary prints it
  std::vector<std::pair<std::string, std::string>> files;  // NAME.hpp, NAME.cpp, NAME_testing.hpp and their text
};

// Throws SpecError ("file:line:column: ...") for a bad spec or profile.
Generated generate(Spec spec, const GenerateOptions& options = {});
// Creates `dir` if needed and writes the files there (output.hpp's write_files).
void write_generated(const Generated& g, const std::filesystem::path& dir);

}  // namespace gaigen
