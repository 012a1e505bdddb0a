#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "assets/texture.hpp"

namespace rt {
namespace {

// 4 x 2 texture: red channel = column index / 3, green = 1 on the top row.
Texture stripes() {
  Texture t{make_image(4, 2)};
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      t.image.at(x, y)[0] = float(x) / 3;
      t.image.at(x, y)[1] = y == 0 ? 1.0f : 0.0f;
    }
  return t;
}

TEST(Texture, PixelCentresReturnPixels) {
  const Texture t = stripes();
  // Pixel (x, y) has its centre at u = (x + 0.5) / 4, v = 1 - (y + 0.5) / 2.
  EXPECT_NEAR(t.sample(2.5 / 4, 0.75)[0], 2.0 / 3, 1e-6);  // float pixels
  EXPECT_NEAR(t.sample(2.5 / 4, 0.75)[1], 1.0, 1e-6);      // v near 1: top row
  EXPECT_NEAR(t.sample(2.5 / 4, 0.25)[1], 0.0, 1e-6);      // v near 0: bottom row
}

TEST(Texture, HugeAndNonFiniteCoordinates) {
  const Texture t = stripes();
  // 2^80 + 2.5/4 is 2^80 in double: the sample of u = 0 (wrapped, no integer overflow).
  EXPECT_NEAR(t.sample(std::ldexp(1.0, 80), 0.75)[0], t.sample(0, 0.75)[0], 1e-6);
  EXPECT_NEAR(t.sample(-3e38, 0.75)[0], t.sample(0, 0.75)[0], 1e-6);
  EXPECT_EQ(t.sample(std::numeric_limits<double>::infinity(), 0.5), (Vec3d{0, 0, 0}));
  EXPECT_EQ(t.sample(0.5, std::nan("")), (Vec3d{0, 0, 0}));
}

TEST(Texture, BilinearBetweenCentres) {
  const Texture t = stripes();
  EXPECT_NEAR(t.sample(2.0 / 4, 0.75)[0], 0.5, 1e-6);  // halfway between columns 1 and 2
  EXPECT_NEAR(t.sample(1.5 / 4, 0.5)[1], 0.5, 1e-6);   // halfway between the rows
}

TEST(Texture, LookupsRepeat) {
  const Texture t = stripes();
  for (double u : {0.1, 0.37, 0.5, 0.93})
    for (double v : {0.2, 0.6}) {
      const Vec3d c = t.sample(u, v);
      for (const Vec3d& shifted : {t.sample(u + 1, v), t.sample(u - 3, v), t.sample(u, v + 2), t.sample(u, v - 1)})
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(shifted[k], c[k], 1e-9);
    }
  // Across the seam, column 3 blends into column 0.
  EXPECT_NEAR(t.sample(0.0, 0.75)[0], 0.5, 1e-6);
}

TEST(Texture, GradientOfALinearRamp) {
  // Height grows by 1/16 per pixel in x (luminance of equal RGB is that value).
  Texture t{make_image(16, 16)};
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      for (int k = 0; k < 3; ++k) t.image.at(x, y)[k] = float(x) / 16;
  const Vec2d g = t.gradient(0.5, 0.5);
  EXPECT_NEAR(g[0], 1.0, 1e-5);  // one height unit per unit of u
  EXPECT_NEAR(g[1], 0.0, 1e-9);
}

}  // namespace
}  // namespace rt
