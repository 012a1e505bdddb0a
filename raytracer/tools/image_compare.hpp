#pragma once
// Comparing two renders of the same scene (the "identical images"
// criteria of docs/models.md), on the 8-bit values as written to PNG by write_png: each channel
// v becomes round(clamp(v, 0, 1) * 255), NaN counting as 0. For an image read
// back from a PNG this is exactly its stored bytes.
//
// The comparison is not symmetric: `reference` is the image the other is
// measured against (3dla's), e.g. `imgdiff 3dla.png other.png`.
#include <cstddef>

#include "assets/image.hpp"

namespace rt {

struct ImageDiff {
  std::size_t pixels = 0;  // width * height
  // Pixels of `image` that are NaN (any channel) or black (all three channels
  // 0 after quantisation) where the reference's pixel is neither.
  std::size_t nan_or_black_where_reference_is_not = 0;
  // Pixels with |difference| > 2 (of 255) in any channel.
  std::size_t pixels_over_2_of_255 = 0;
  double mean_abs_diff = 0;  // mean |difference| over all 3 * pixels channels, in units of 1/255
  double max_abs_diff = 0;   // largest |difference| of any channel, in units of 1/255

  double fraction_over_2_of_255() const { return pixels ? double(pixels_over_2_of_255) / double(pixels) : 0.0; }
};

// Throws std::invalid_argument when the sizes differ.
ImageDiff compare_images(const Image& reference, const Image& image);

// The per-channel |difference| (8-bit values) times `gain`, clamped to 1;
// pixels counted in nan_or_black_where_reference_is_not are pure magenta.
// Throws std::invalid_argument when the sizes differ.
Image difference_image(const Image& reference, const Image& image, double gain);

}  // namespace rt
