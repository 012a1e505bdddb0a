#include <gtest/gtest.h>

#include "assets/procedural.hpp"
#include "assets/texture.hpp"

namespace rt {
namespace {

TEST(Procedural, GenerationIsDeterministic) {
  for (const ProceduralTexture& texture : procedural_textures()) {
    const Image a = texture.make(64), b = texture.make(64);
    EXPECT_EQ(a.width, 64);
    EXPECT_EQ(a.rgb, b.rgb) << texture.file_name;
  }
}

TEST(Procedural, TexturesHaveContrast) {
  for (const ProceduralTexture& texture : procedural_textures()) {
    const Image image = texture.make(64);
    const auto [lo, hi] = std::minmax_element(image.rgb.begin(), image.rgb.end());
    EXPECT_GT(*hi - *lo, 0.2f) << texture.file_name;
  }
}

TEST(Procedural, NoiseIsPeriodicAndBounded) {
  for (double x : {0.1, 1.7, 3.3})
    for (double y : {0.25, 2.9}) {
      const double n = value_noise(x, y, 4, 3, 7);
      EXPECT_GE(n, 0.0);
      EXPECT_LE(n, 1.0);
      EXPECT_NEAR(value_noise(x + 4, y - 3, 4, 3, 7), n, 1e-12);
      EXPECT_NEAR(fbm(x - 4, y + 6, 4, 4, 3, 7), fbm(x, y, 4, 4, 3, 7), 1e-12);
    }
  EXPECT_NE(lattice_value(1, 2, 0), lattice_value(2, 1, 0));
  EXPECT_NE(lattice_value(1, 2, 0), lattice_value(1, 2, 1));
}

TEST(Procedural, TexturesTileWithoutSeams) {
  // The jump across the wrap-around edge is no bigger than inside the image.
  for (const ProceduralTexture& texture : procedural_textures()) {
    const Image image = texture.make(128);
    double inside = 0, seam = 0;
    for (int y = 0; y < 128; ++y) {
      for (int k = 0; k < 3; ++k) {
        seam = std::max(seam, double(std::abs(image.at(127, y)[k] - image.at(0, y)[k])));
        for (int x = 0; x + 1 < 128; ++x)
          inside = std::max(inside, double(std::abs(image.at(x + 1, y)[k] - image.at(x, y)[k])));
      }
    }
    EXPECT_LE(seam, inside + 1e-6) << texture.file_name;
  }
}

}  // namespace
}  // namespace rt
