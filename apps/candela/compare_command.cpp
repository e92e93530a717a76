// `candela compare A.png B.png [--max D] [--heatmap OUT.png]`: the
// difference of two images of the same size over R, G and B (alpha is
// ignored): the largest and the mean absolute difference in 8-bit steps,
// PSNR in dB (inf for identical images) and the share of differing pixels,
// on one line of stdout. Exit 0; 1 when the largest difference exceeds
// --max; 2 for unreadable inputs or different sizes. The heat map shows
// each pixel's largest channel difference, black (none) through red and
// yellow to white (the largest), written atomically.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "cli_output.hpp"
#include "commands.hpp"
#include "core/png_io.hpp"
#include "option_checks.hpp"

namespace candela::cli {
namespace {

struct CompareOptions {
  std::string first, second;
  int max_difference = -1;  // -1: no threshold
  std::string heatmap;
};

struct Difference {
  int max = 0;
  double mean = 0.0, psnr = INFINITY, differing_fraction = 0.0;
  Image<int> per_pixel;
};

Difference difference(const ImageRgba8& a, const ImageRgba8& b) {
  Difference d;
  d.per_pixel = Image<int>(a.width(), a.height());
  double sum = 0.0, squared = 0.0;
  size_t differing = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const Rgba8 p = a.data()[i], q = b.data()[i];
    const int channels[3] = {std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)};
    int largest = 0;
    for (int c : channels) {
      sum += c, squared += static_cast<double>(c) * c;
      largest = std::max(largest, c);
    }
    d.per_pixel.data()[i] = largest;
    d.max = std::max(d.max, largest);
    differing += largest > 0;
  }
  const double samples = 3.0 * static_cast<double>(a.size());
  d.mean = sum / samples;
  if (squared > 0) d.psnr = 10.0 * std::log10(255.0 * 255.0 / (squared / samples));
  d.differing_fraction = static_cast<double>(differing) / static_cast<double>(a.size());
  return d;
}

ImageRgba8 heatmap(const Difference& d) {
  ImageRgba8 out(d.per_pixel.width(), d.per_pixel.height());
  const float scale = d.max > 0 ? 3.0f / static_cast<float>(d.max) : 0.0f;
  for (size_t i = 0; i < out.size(); ++i) {
    const float t = static_cast<float>(d.per_pixel.data()[i]) * scale;  // 0..3
    out.data()[i] = to_rgba8({std::clamp(t, 0.0f, 1.0f), std::clamp(t - 1.0f, 0.0f, 1.0f),
                              std::clamp(t - 2.0f, 0.0f, 1.0f), 1.0f});
  }
  return out;
}

int run_compare(const CompareOptions& options) {
  Result<ImageRgba8> a = read_png(options.first), b = read_png(options.second);
  for (const Result<ImageRgba8>* image : {&a, &b})
    if (!*image) {
      std::fprintf(stderr, "candela: error: %s\n", image->error().c_str());
      return kExitUsage;
    }
  if (a->width() != b->width() || a->height() != b->height()) {
    std::fprintf(stderr, "candela: error: %s is %dx%d but %s is %dx%d\n", options.first.c_str(),
                 a->width(), a->height(), options.second.c_str(), b->width(), b->height());
    return kExitUsage;
  }
  const Difference d = difference(a.value(), b.value());
  if (std::isinf(d.psnr))
    std::printf("max %d, mean %.4f, psnr inf dB, differing pixels %.4f %%\n", d.max, d.mean,
                100.0 * d.differing_fraction);
  else
    std::printf("max %d, mean %.4f, psnr %.2f dB, differing pixels %.4f %%\n", d.max, d.mean,
                d.psnr, 100.0 * d.differing_fraction);
  if (!options.heatmap.empty()) {
    Status written = write_png(options.heatmap, heatmap(d));
    if (!written) {
      std::fprintf(stderr, "candela: error: %s\n", written.error().c_str());
      return kExitInternalError;
    }
  }
  if (options.max_difference >= 0 && d.max > options.max_difference) {
    std::fprintf(stderr, "candela: images differ by %d > --max %d\n", d.max,
                 options.max_difference);
    return kExitInternalError;
  }
  return kExitSuccess;
}

}  // namespace

RunCommand add_compare_command(CLI::App& app) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* compare = app.add_subcommand("compare", "compare two PNG images (PSNR, max, mean)");
  compare->add_option("A", options->first, "first PNG")->required();
  compare->add_option("B", options->second, "second PNG")->required();
  compare
      ->add_option("--max", options->max_difference,
                   "exit 1 when a channel differs by more than this (0-255)")
      ->check(whole_number_in(0, 255));
  compare->add_option("--heatmap", options->heatmap, "write a PNG heat map of the differences")
      ->check(writable_output({".png"}));
  return [options] { return run_compare(*options); };
}

}  // namespace candela::cli
