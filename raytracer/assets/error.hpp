#pragma once
// The one error type for bad input (scene, mesh, texture, patch file):
// messages read "file:line: what is wrong", or "file: what is wrong" when no
// line is meaningful.
#include <cctype>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rt {

struct InputError : std::runtime_error {
  using runtime_error::runtime_error;
};

// A mesh library's message (tinyobjloader's, Assimp's) about the file at
// `path`, located: its first line, trimmed (`if_empty` when nothing is
// left), after "path:N: " when it names a line as they write it ("line 12",
// "Line: 12"; the first such, of at most 9 digits), else after "path: ".
// Scanned by hand: libstdc++'s std::regex recurses once a character and
// overflows the stack on a long message.
inline InputError library_error(const std::string& path, std::string message, const char* if_empty) {
  if (const auto newline = message.find('\n'); newline != std::string::npos) message.erase(newline);
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back()))) message.pop_back();
  if (message.empty()) message = if_empty;
  const std::string_view m = message;
  for (std::size_t at = m.find("ine"); at != std::string_view::npos; at = m.find("ine", at + 1)) {
    if (at == 0 || (m[at - 1] != 'l' && m[at - 1] != 'L')) continue;
    std::size_t i = at + 3;
    if (i < m.size() && m[i] == ':') ++i;
    while (i < m.size() && m[i] == ' ') ++i;
    std::size_t end = i;
    while (end < m.size() && std::isdigit(static_cast<unsigned char>(m[end]))) ++end;
    if (end > i && end - i <= 9) return InputError(path + ":" + message.substr(i, end - i) + ": " + message);
  }
  return InputError(path + ": " + message);
}

}  // namespace rt
