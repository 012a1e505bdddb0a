// Writing the generated files all or nothing: each to a unique temporary name
// in its directory, then all renamed; a failure, SIGINT or SIGTERM on the way
// removes the temporaries and leaves every existing file as it was.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace gaigen {

// after_each runs once a file's temporary is complete (tests interrupt there).
void write_files(const std::vector<std::pair<std::filesystem::path, std::string>>& files,
                 const std::function<void()>& after_each = {});

}  // namespace gaigen
