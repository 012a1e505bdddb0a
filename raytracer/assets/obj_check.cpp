#include "assets/obj_check.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>
#include <vector>

#include "assets/error.hpp"

namespace rt {

namespace {

// Calls fn(line, words) for every line with words, comments removed.
template <class Fn>
void for_each_line(std::string_view text, Fn&& fn) {
  std::vector<std::string_view> words;
  int line = 0;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(start, end - start);
    start = end + 1;
    ++line;
    l = l.substr(0, l.find('#'));
    words.clear();
    for (std::size_t i = 0; i < l.size();) {
      while (i < l.size() && std::isspace(static_cast<unsigned char>(l[i]))) ++i;
      std::size_t j = i;
      while (j < l.size() && !std::isspace(static_cast<unsigned char>(l[j]))) ++j;
      if (j > i) words.push_back(l.substr(i, j - i));
      i = j;
    }
    if (!words.empty()) fn(line, words);
  }
}

struct Counts {
  long long item[3] = {0, 0, 0};  // positions, texture coordinates, normals: the parts of a corner v/t/n
};
constexpr const char* kItemNames[3] = {"vertex", "texture coordinate", "normal"};

class ObjChecker {
 public:
  explicit ObjChecker(const std::string& path) : path_(path) {}

  // First pass: vertex data, and the file's counts.
  void vertex_line(int line, const std::vector<std::string_view>& w) {
    const std::string_view k = w[0];
    const std::size_t values = w.size() - 1;
    if (k == "v") {
      // x y z, optionally w, or x y z r g b (vertex colours).
      if (values != 3 && values != 4 && values != 6)
        fail(line, "'v' takes 3, 4 or 6 numbers, got " + std::to_string(values));
      numbers(line, w);
      ++total_.item[0];
    } else if (k == "vt") {
      if (values < 1 || values > 3) fail(line, "'vt' takes 1 to 3 numbers, got " + std::to_string(values));
      numbers(line, w);
      ++total_.item[1];
    } else if (k == "vn") {
      if (values != 3) fail(line, "'vn' takes 3 numbers, got " + std::to_string(values));
      numbers(line, w);
      ++total_.item[2];
    }
  }

  // Second pass: faces. Relative (negative) indices count back from the
  // elements read so far; positive ones may refer forward, to the whole file.
  void face_line(int line, const std::vector<std::string_view>& w) {
    const std::string_view k = w[0];
    if (k == "v")
      ++so_far_.item[0];
    else if (k == "vt")
      ++so_far_.item[1];
    else if (k == "vn")
      ++so_far_.item[2];
    if (k != "f") return;
    for (std::size_t c = 1; c < w.size(); ++c) corner(line, w[c], c);
    if (w.size() >= 4) triangles_ += w.size() - 3;
  }

  std::uint64_t triangles() const { return triangles_; }

 private:
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(path_ + ":" + std::to_string(line) + ": " + what);
  }

  void numbers(int line, const std::vector<std::string_view>& w) const {
    for (std::size_t i = 1; i < w.size(); ++i) {
      const std::string word(w[i]);
      // A leading '+' is valid in OBJ as in C; from_chars takes only '-'.
      std::string_view digits = w[i];
      if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+') digits.remove_prefix(1);
      double v = 0;
      auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
      const bool whole = p == digits.data() + digits.size();
      if (ec == std::errc::result_out_of_range || (ec == std::errc() && whole && !(std::abs(v) <= kFloatMax)))
        fail(line, "'" + std::string(w[0]) + "' value '" + word + "' is not finite as a float");
      if (ec != std::errc() || !whole) fail(line, "'" + std::string(w[0]) + "' value '" + word + "' is not a number");
    }
  }

  void corner(int line, std::string_view corner, std::size_t position) const {
    auto malformed = [&] { fail(line, "malformed face corner '" + std::string(corner) + "'"); };
    std::size_t start = 0;
    for (int part = 0;; ++part) {
      if (part == 3) malformed();
      const std::size_t slash = corner.find('/', start);
      const std::string_view s = corner.substr(start, slash == std::string_view::npos ? slash : slash - start);
      if (s.empty() && part == 0) malformed();
      if (!s.empty()) {
        long long index = 0;
        auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), index);
        if (ec != std::errc() || p != s.data() + s.size() || index == 0) malformed();
        const long long resolved = index < 0 ? so_far_.item[part] + index + 1 : index;
        const long long have = index < 0 ? so_far_.item[part] : total_.item[part];
        if (resolved < 1 || resolved > have)
          fail(line, "face corner " + std::to_string(position) + " refers to " + kItemNames[part] + " " +
                         std::string(s) + ", but the file has " + std::to_string(have) +
                         (index < 0 ? " before this line" : ""));
      }
      if (slash == std::string_view::npos) return;
      start = slash + 1;
    }
  }

  static constexpr double kFloatMax = std::numeric_limits<float>::max();
  std::string path_;
  Counts total_, so_far_;
  std::uint64_t triangles_ = 0;
};

}  // namespace

namespace {

// UTF-16 and UTF-32 are refused by name: read as bytes they would be no OBJ lines at all.
void check_obj_encoding(const std::string& text, const std::string& path) {
  auto starts = [&](std::string_view bom) { return std::string_view(text).substr(0, bom.size()) == bom; };
  const char* encoding = starts(std::string_view("\xFF\xFE\0\0", 4))   ? "UTF-32 (little-endian)"
                         : starts(std::string_view("\0\0\xFE\xFF", 4)) ? "UTF-32 (big-endian)"
                         : starts("\xFF\xFE")                          ? "UTF-16 (little-endian)"
                         : starts("\xFE\xFF")                          ? "UTF-16 (big-endian)"
                                                                       : nullptr;
  if (encoding)
    throw InputError(
        path + ": the file is encoded as " + encoding +
        " (its byte-order mark); the OBJ reader reads ASCII or UTF-8: convert it, e.g. with iconv -t UTF-8");
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw InputError(
        path + ":" + std::to_string(1 + std::count(text.begin(), text.begin() + long(nul), '\n')) +
        ": the file has a NUL byte: not an OBJ text in ASCII or UTF-8 (UTF-16 without a byte-order mark?)");
}

}  // namespace

std::uint64_t check_obj_text(const std::string& text, const std::string& path) {
  check_obj_encoding(text, path);
  ObjChecker checker(path);
  for_each_line(text, [&](int line, const auto& words) { checker.vertex_line(line, words); });
  for_each_line(text, [&](int line, const auto& words) { checker.face_line(line, words); });
  return checker.triangles();
}

}  // namespace rt
