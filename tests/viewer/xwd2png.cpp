// xwd2png IN.xwd OUT.png [--not-blank]: converts an X window dump (as `xwd`
// writes it: XWD version 7, TrueColor, 24 or 32 bits per pixel) to PNG; with
// --not-blank, fails unless the image is far from blank: at least 64 colours,
// and no one colour covering more than 90% of it.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "assets/image.hpp"

namespace {
std::uint32_t be32(const std::string& d, std::size_t at) {
  if (at + 4 > d.size()) throw std::runtime_error("truncated header");
  return std::uint32_t(std::uint8_t(d[at])) << 24 | std::uint32_t(std::uint8_t(d[at + 1])) << 16 |
         std::uint32_t(std::uint8_t(d[at + 2])) << 8 | std::uint32_t(std::uint8_t(d[at + 3]));
}
int shift_of(std::uint32_t mask) {
  int s = 0;
  while (mask && !(mask & 1)) mask >>= 1, ++s;
  return s;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4 || (argc == 4 && std::string(argv[3]) != "--not-blank")) {
    std::fprintf(stderr, "usage: xwd2png IN.xwd OUT.png [--not-blank]\n");
    return 2;
  }
  try {
    std::ifstream in(argv[1], std::ios::binary);
    if (!in) throw std::runtime_error("cannot open");
    std::string d{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::uint32_t header = be32(d, 0), version = be32(d, 4), format = be32(d, 8), width = be32(d, 16),
                  height = be32(d, 20), byte_order = be32(d, 28), bpp = be32(d, 44), line = be32(d, 48),
                  red = be32(d, 56), green = be32(d, 60), blue = be32(d, 64), ncolors = be32(d, 76);
    if (version != 7 || format != 2) throw std::runtime_error("not an XWD version 7 ZPixmap dump");
    if (bpp != 32 && bpp != 24) throw std::runtime_error("only 24 and 32 bits per pixel are read");
    if (width == 0 || height == 0 || width > 16384 || height > 16384) throw std::runtime_error("bad size");
    std::size_t data = std::size_t(header) + std::size_t(ncolors) * 12;
    if (data + std::size_t(line) * height > d.size() || line < width * (bpp / 8))
      throw std::runtime_error("truncated pixels");
    rt::Image img = rt::make_image(int(width), int(height));
    std::map<std::uint32_t, std::size_t> colours;
    for (std::uint32_t y = 0; y < height; ++y)
      for (std::uint32_t x = 0; x < width; ++x) {
        const std::size_t at = data + std::size_t(y) * line + std::size_t(x) * (bpp / 8);
        std::uint32_t p = 0;
        for (std::uint32_t k = 0; k < bpp / 8; ++k) {
          std::uint32_t byte = std::uint8_t(d[at + k]);
          p |= byte_order == 0 ? byte << (8 * k) : byte << (8 * (bpp / 8 - 1 - k));  // 0: LSBFirst
        }
        float* px = img.at(int(x), int(y));
        px[0] = float((p & red) >> shift_of(red)) / 255.f;
        px[1] = float((p & green) >> shift_of(green)) / 255.f;
        px[2] = float((p & blue) >> shift_of(blue)) / 255.f;
        ++colours[p & (red | green | blue)];
      }
    rt::write_png(argv[2], img);
    std::size_t most = 0;
    for (const auto& [c, n] : colours) most = std::max(most, n);
    std::printf("xwd2png: %ux%u, %zu colours, the commonest on %.1f%% of the pixels\n", width, height, colours.size(),
                100.0 * double(most) / (double(width) * height));
    if (argc == 4 && (colours.size() < 64 || double(most) > 0.9 * double(width) * height)) {
      std::fprintf(stderr, "xwd2png: %s looks blank\n", argv[1]);
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "xwd2png: %s: %s\n", argv[1], e.what());
    return 1;
  }
  return 0;
}
