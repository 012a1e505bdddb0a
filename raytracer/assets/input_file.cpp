#include "assets/input_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "assets/error.hpp"
#include "assets/limits.hpp"

namespace rt {

FilePtr open_input_file(const std::string& path) {
  FilePtr file(std::fopen(path.c_str(), "rb"));
  if (!file) throw InputError(path + ": cannot read file: " + std::strerror(errno));
  struct stat st {};
  if (fstat(fileno(file.get()), &st) != 0) throw InputError(path + ": cannot read file: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not a file");
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": is not a regular file");
  if (st.st_size > limits::kMaxInputFileBytes)
    throw InputError(path + ": file of " + std::to_string(st.st_size) + " bytes, over the limit of " +
                     std::to_string(limits::kMaxInputFileBytes));
  return file;
}

std::string read_input_file(const std::string& path) {
  FilePtr file = open_input_file(path);
  std::string text;
  std::vector<char> buffer(1 << 16);
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), file.get())) > 0;) {
    text.append(buffer.data(), n);
    if (std::int64_t(text.size()) > limits::kMaxInputFileBytes)  // it grew since the check
      throw InputError(path + ": file over the limit of " + std::to_string(limits::kMaxInputFileBytes) + " bytes");
  }
  if (std::ferror(file.get())) throw InputError(path + ": read error: " + std::strerror(errno));
  return text;
}

}  // namespace rt
