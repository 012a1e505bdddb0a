#pragma once
// Opening the files a scene names (scene, OBJ, teapot patches, PNG): only
// regular files, no larger than limits::kMaxInputFileBytes, checked on the
// open file before anything is read. Errors are InputError "path: what".
#include <cstdio>
#include <memory>
#include <string>

namespace rt {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// The file open for reading, after the checks.
FilePtr open_input_file(const std::string& path);
// Its whole content.
std::string read_input_file(const std::string& path);

}  // namespace rt
