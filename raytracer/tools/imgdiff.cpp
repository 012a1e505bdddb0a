// imgdiff A.png B.png [--diff OUT.png [--gain K]] [--help] [--version]
// Compares image B with the reference A (see tools/image_compare.hpp) and
// prints the counts; --diff writes the per-channel |B - A| times K (default
// 16), with magenta where B is NaN or black and A is not.
// Exit status: 0 when it ran (whatever the difference), 2 on bad usage,
// 1 when an image is unreadable or the sizes differ ("file: what is wrong").
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "assets/error.hpp"
#include "assets/image.hpp"
#include "command.hpp"
#include "tools/image_compare.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> files;
  std::string diff_out;
  double gain = 16;
  five_models::cli::Command cmd(
      "imgdiff",
      "Compares image B with the reference A and prints the counts; --diff writes the per-channel\n"
      "|B - A| times the gain, magenta where B is NaN or black and A is not. Exit status 0 when it\n"
      "ran (whatever the difference), 1 when an image is unreadable or the sizes differ, 2 on bad usage.");
  cmd.option("A.png B.png", files, "the reference and the image").expected(2, 2).required();
  five_models::cli::Option diff = cmd.option("--diff", diff_out, "write the difference image").type_name("OUT.png");
  cmd.option("--gain", gain, "the difference image's gain, K > 0 (needs --diff)")
      .capture_default()
      .type_name("K")
      .positive_number()
      .needs(diff);
  if (int status = cmd.parse(argc, argv); status >= 0) return status;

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
