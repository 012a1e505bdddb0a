#pragma once
// RGB float images and their PNG files. Pixel values are used as stored
// (byte / 255, no sRGB decoding), so writing and reading back is exact to
// 1/255 and the renderer's numbers are the file's numbers.
#include <cstddef>
#include <cstdio>
#include <cstdint>
#include <string>
#include <vector>

#include "assets/limits.hpp"

namespace rt {

struct Image {
  int width = 0, height = 0;
  std::vector<float> rgb;  // 3 * width * height, linear 0..1, row-major, top row first

  float* at(int x, int y) { return rgb.data() + 3 * (std::size_t(y) * width + x); }
  const float* at(int x, int y) const { return rgb.data() + 3 * (std::size_t(y) * width + x); }
};

// An image of the given size, every pixel black.
Image make_image(int width, int height);

// Reads any PNG (gray, palette, alpha, 8 or 16 bit) as RGB; alpha is dropped.
// Throws InputError "file: what is wrong" for a missing or unreadable file, a
// file that is not a PNG ("not a PNG file"), a corrupt PNG, zero size, a
// side over limits::kMaxImageSide or more than max_pixels pixels (checked
// from the header, before the pixels are allocated), and for anything
// open_input_file refuses.
Image read_png(const std::string& path, std::int64_t max_pixels = limits::kMaxImagePixels);

// Writes 8-bit RGB, each value clamp(v, 0, 1) * 255 + 0.5 truncated,
// through an AtomicFile (assets/atomic_file.hpp): a failure leaves no file,
// partial or temporary. Throws std::runtime_error on any I/O error.
void write_png(const std::string& path, const Image& image);
// The same into an open file; `path` names it in messages.
void write_png(std::FILE* file, const std::string& path, const Image& image);

}  // namespace rt
