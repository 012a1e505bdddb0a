#pragma once
// An output file that appears whole or not at all: written under a unique
// temporary name in the destination's own directory (mkstemp, so no file of
// the user's is ever touched), renamed over the destination by commit(), and
// removed if commit() is never reached. Errors are std::runtime_error.
#include <cstdio>
#include <string>

namespace rt {

class AtomicFile {
 public:
  // Creates the temporary file; this is also the check that `path`'s directory is writable.
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* stream() const { return file_; }
  const std::string& path() const { return path_; }
  // Flushes, closes and renames the temporary file to path().
  void commit();

 private:
  std::string path_, temporary_;
  std::FILE* file_ = nullptr;
};

}  // namespace rt
