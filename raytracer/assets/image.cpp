#include "assets/image.hpp"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "assets/atomic_file.hpp"
#include "assets/error.hpp"
#include "assets/input_file.hpp"
#include "assets/limits.hpp"

namespace rt {

Image make_image(int width, int height) {
  if (width < 0 || height < 0) throw std::invalid_argument("make_image: negative size");
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.assign(std::size_t(3) * width * height, 0.0f);
  return image;
}

namespace {

// libpng reports errors by calling back and longjmp-ing to the setjmp in the
// function that drives it. Those functions (decode_*, encode_*) hold only
// trivially destructible locals, and every C++ object they fill lives in the
// caller, so a longjmp never skips a destructor.
struct PngErrorSink {
  char message[200] = "unknown libpng error";
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", message);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}  // warnings do not stop a read or write

// The decoder's plain state, shared across setjmp.
struct PngReader {
  png_structp png = nullptr;
  png_infop info = nullptr;
  PngErrorSink errors;
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0;
  std::size_t row_bytes = 0;
};

// Reads the chunks before the pixels: the header's size, nothing allocated for rows yet.
bool decode_header(PngReader& r, std::FILE* file) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_init_io(r.png, file);
  png_set_sig_bytes(r.png, 8);
  png_read_info(r.png, r.info);
  r.width = png_get_image_width(r.png, r.info);
  r.height = png_get_image_height(r.png, r.info);
  return true;
}

// Sets up conversion to 8- or 16-bit RGB (this allocates the row buffers).
bool decode_setup(PngReader& r) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_set_expand(r.png);  // palette -> RGB, low-bit gray -> 8 bits, tRNS -> alpha
  png_set_gray_to_rgb(r.png);
  png_set_strip_alpha(r.png);
  png_set_interlace_handling(r.png);
  png_read_update_info(r.png, r.info);
  r.bit_depth = png_get_bit_depth(r.png, r.info);
  r.row_bytes = png_get_rowbytes(r.png, r.info);
  return true;
}

bool decode_rows(PngReader& r, png_bytepp rows) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_read_image(r.png, rows);
  png_read_end(r.png, nullptr);
  return true;
}

}  // namespace

Image read_png(const std::string& path, std::int64_t max_pixels) {
  FilePtr file = open_input_file(path);
  png_byte signature[8] = {};
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    throw InputError(path + ": not a PNG file");

  PngReader r;
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &r.errors, on_png_error, on_png_warning);
  if (r.png) r.info = png_create_info_struct(r.png);
  struct Cleanup {
    PngReader& r;
    ~Cleanup() { png_destroy_read_struct(&r.png, r.info ? &r.info : nullptr, nullptr); }
  } cleanup{r};
  if (!r.png || !r.info) throw std::runtime_error(path + ": out of memory for libpng");
  // Any size gets through libpng's header check, to be refused below with the limit named.
  png_set_user_limits(r.png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);

  if (!decode_header(r, file.get())) throw InputError(path + ": unreadable PNG: " + r.errors.message);
  if (r.width == 0 || r.height == 0) throw InputError(path + ": image has zero size");
  if (r.width > std::uint32_t(limits::kMaxImageSide) || r.height > std::uint32_t(limits::kMaxImageSide) ||
      std::int64_t(r.width) * r.height > max_pixels)
    throw InputError(path + ": image of " + std::to_string(r.width) + "x" + std::to_string(r.height) +
                     " pixels, over the limit of " + std::to_string(max_pixels) + " pixels (sides at most " +
                     std::to_string(limits::kMaxImageSide) + ")");
  if (!decode_setup(r)) throw InputError(path + ": unreadable PNG: " + r.errors.message);
  const std::size_t bytes_per_value = r.bit_depth == 16 ? 2 : 1;
  if (r.row_bytes != std::size_t(r.width) * 3 * bytes_per_value)
    throw InputError(path + ": unsupported PNG pixel layout");

  std::vector<png_byte> pixels(r.row_bytes * r.height);
  std::vector<png_bytep> rows(r.height);
  for (png_uint_32 y = 0; y < r.height; ++y) rows[y] = pixels.data() + y * r.row_bytes;
  if (!decode_rows(r, rows.data())) throw InputError(path + ": corrupt PNG: " + r.errors.message);

  Image image = make_image(int(r.width), int(r.height));
  const std::size_t values = image.rgb.size();
  if (bytes_per_value == 2) {
    for (std::size_t k = 0; k < values; ++k)  // PNG stores 16-bit values big-endian
      image.rgb[k] = float((pixels[2 * k] << 8) | pixels[2 * k + 1]) / 65535.0f;
  } else {
    for (std::size_t k = 0; k < values; ++k) image.rgb[k] = float(pixels[k]) / 255.0f;
  }
  return image;
}

namespace {

struct PngWriter {
  png_structp png = nullptr;
  png_infop info = nullptr;
  PngErrorSink errors;
};

bool encode(PngWriter& w, std::FILE* file, png_uint_32 width, png_uint_32 height, png_bytepp rows) {
  if (setjmp(png_jmpbuf(w.png))) return false;
  png_init_io(w.png, file);
  png_set_IHDR(w.png, w.info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(w.png, w.info);
  png_write_image(w.png, rows);
  png_write_end(w.png, nullptr);
  return true;
}

png_byte to_byte(float v) {
  const float clamped = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
  return png_byte(clamped * 255.0f + 0.5f);
}

}  // namespace

void write_png(std::FILE* file, const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != std::size_t(3) * image.width * image.height)
    throw std::runtime_error(path + ": cannot write an empty or inconsistent image");
  std::vector<png_byte> pixels(image.rgb.size());
  std::transform(image.rgb.begin(), image.rgb.end(), pixels.begin(), to_byte);
  std::vector<png_bytep> rows(image.height);
  for (int y = 0; y < image.height; ++y) rows[y] = pixels.data() + std::size_t(y) * 3 * image.width;

  PngWriter w;
  w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &w.errors, on_png_error, on_png_warning);
  if (w.png) w.info = png_create_info_struct(w.png);
  struct Cleanup {
    PngWriter& w;
    ~Cleanup() { png_destroy_write_struct(&w.png, w.info ? &w.info : nullptr); }
  } cleanup{w};
  if (!w.png || !w.info) throw std::runtime_error(path + ": out of memory for libpng");
  if (!encode(w, file, png_uint_32(image.width), png_uint_32(image.height), rows.data()))
    throw std::runtime_error(path + ": cannot write PNG: " + w.errors.message);
}

void write_png(const std::string& path, const Image& image) {
  AtomicFile file(path);
  write_png(file.stream(), path, image);
  file.commit();
}

}  // namespace rt
