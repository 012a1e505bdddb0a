// imgdiff A.png B.png [--diff OUT.png [--gain K]]
// Compares image B with the reference A (see tools/image_compare.hpp) and
// prints the counts; --diff writes the per-channel |B - A| times K (default
// 16), with magenta where B is NaN or black and A is not.
// Exit status: 0 when it ran (whatever the difference), 2 on bad usage,
// 1 when an image is unreadable or the sizes differ ("file: what is wrong").
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "assets/error.hpp"
#include "assets/image.hpp"
#include "tools/image_compare.hpp"

namespace {

int usage(const char* why) {
  std::fprintf(stderr, "imgdiff: %s\nusage: imgdiff A.png B.png [--diff OUT.png [--gain K]]\n", why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string files[2], diff_out;
  int nfiles = 0;
  double gain = 16;
  bool have_gain = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--diff" || a == "--gain") {
      if (i + 1 >= argc) return usage((a + ": missing value").c_str());
      std::string v = argv[++i];
      if (a == "--diff") {
        diff_out = v;
      } else {
        char* end = nullptr;
        gain = std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0' || !(gain > 0)) return usage(("--gain: expected a positive number, got '" + v + "'").c_str());
        have_gain = true;
      }
    } else if (a.size() > 1 && a[0] == '-') {
      return usage(("unknown option '" + a + "'").c_str());
    } else if (nfiles < 2) {
      files[nfiles++] = a;
    } else {
      return usage("more than two images");
    }
  }
  if (nfiles != 2) return usage("expected two images");
  if (have_gain && diff_out.empty()) return usage("--gain needs --diff");

  rt::Image img[2];
  for (int k = 0; k < 2; ++k) {
    try {
      img[k] = rt::read_png(files[k]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 1;
    }
  }
  if (img[0].width != img[1].width || img[0].height != img[1].height) {
    std::fprintf(stderr, "%s: size %dx%d differs from %s's %dx%d\n", files[1].c_str(), img[1].width, img[1].height,
                 files[0].c_str(), img[0].width, img[0].height);
    return 1;
  }
  rt::ImageDiff d = rt::compare_images(img[0], img[1]);
  std::printf("reference                            %s\n", files[0].c_str());
  std::printf("image                                %s\n", files[1].c_str());
  std::printf("pixels                               %zu\n", d.pixels);
  std::printf("nan_or_black_where_reference_is_not  %zu\n", d.nan_or_black_where_reference_is_not);
  std::printf("pixels_over_2_of_255                 %zu (%.4f%%)\n", d.pixels_over_2_of_255,
              100 * d.fraction_over_2_of_255());
  std::printf("mean_abs_diff                        %.6f /255\n", d.mean_abs_diff);
  std::printf("max_abs_diff                         %.0f /255\n", d.max_abs_diff);
  if (!diff_out.empty()) {
    try {
      rt::write_png(diff_out, rt::difference_image(img[0], img[1], gain));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());  // "file: what is wrong"
      return 1;
    }
  }
  return 0;
}
