// compare_images: the verdict of one conformance case. Consumes Mesa's and
// Candela's output of the same program (two PNGs, or two text files) and the
// program's threshold class (thresholds.hpp); prints the metrics and exits 0
// on pass, 1 on fail, 2 on a usage or I/O error. On a failed image case it
// writes one PNG holding Mesa's image, Candela's image and a heat map of
// their difference side by side, and prints its path.
//
//   compare_images CLASS MESA_OUTPUT CANDELA_OUTPUT FAILURE_PNG
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "core/png_io.hpp"
#include "thresholds.hpp"

namespace {

using candela::ImageRgba8;
using candela::Rgba8;
using candela::conformance::ThresholdClass;

struct Metrics {
  long total = 0;
  long within = 0;
  int max_difference = 0;
  double psnr_db = 0;
};

int channel_difference(Rgba8 a, Rgba8 b) {
  return std::max(
      {std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b), std::abs(a.a - b.a)});
}

Metrics measure(const ImageRgba8& mesa, const ImageRgba8& candela, int tolerance) {
  Metrics m;
  double squared = 0;
  for (int y = 0; y < mesa.height(); ++y)
    for (int x = 0; x < mesa.width(); ++x) {
      Rgba8 a = mesa.at(x, y), b = candela.at(x, y);
      int d = channel_difference(a, b);
      m.max_difference = std::max(m.max_difference, d);
      m.within += d <= tolerance;
      for (int e : {a.r - b.r, a.g - b.g, a.b - b.b, a.a - b.a}) squared += double(e) * e;
    }
  m.total = long(mesa.width()) * mesa.height();
  double mse = squared / (4.0 * double(std::max(m.total, 1L)));
  m.psnr_db =
      mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
  return m;
}

// Black where equal; within tolerance dark blue; beyond it from red (small)
// to yellow/white (large), so that a single off pixel stands out.
Rgba8 heat(int difference, int tolerance) {
  if (difference == 0) return {0, 0, 0, 255};
  if (difference <= tolerance) return {0, 0, 160, 255};
  double t = std::min(1.0, std::log2(double(difference)) / 8.0);
  auto c = [](double v) { return uint8_t(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5); };
  return {c(0.6 + 0.4 * t * 2), c(2 * t - 0.5), c(2 * t - 1.2), 255};
}

// Mesa | Candela | heat map, each scaled by an integer so small images stay
// readable, separated by a grey gutter.
ImageRgba8 side_by_side(const ImageRgba8& mesa, const ImageRgba8& candela, int tolerance) {
  int w = mesa.width(), h = mesa.height();
  int scale = std::max(1, 256 / std::max(w, h));
  const int gutter = 4;
  ImageRgba8 out(3 * w * scale + 2 * gutter, h * scale, Rgba8{128, 128, 128, 255});
  for (int y = 0; y < h * scale; ++y)
    for (int x = 0; x < w * scale; ++x) {
      Rgba8 a = mesa.at(x / scale, y / scale), b = candela.at(x / scale, y / scale);
      // Show the colours opaque: alpha differences still count in the heat map.
      out.at(x, y) = {a.r, a.g, a.b, 255};
      out.at(x + w * scale + gutter, y) = {b.r, b.g, b.b, 255};
      out.at(x + 2 * (w * scale + gutter), y) = heat(channel_difference(a, b), tolerance);
    }
  return out;
}

int compare_pngs(const ThresholdClass& cls, const std::string& mesa_path,
                 const std::string& candela_path, const std::string& failure_path) {
  auto mesa = candela::read_png(mesa_path);
  auto candela_image = candela::read_png(candela_path);
  if (!mesa) {
    std::printf("cannot read Mesa's image: %s\n", mesa.error().c_str());
    return 2;
  }
  if (!candela_image) {
    std::printf("FAIL: cannot read Candela's image: %s\n", candela_image.error().c_str());
    return 1;
  }
  if (mesa->width() != candela_image->width() || mesa->height() != candela_image->height()) {
    std::printf("FAIL: sizes differ: Mesa %dx%d, Candela %dx%d\n", mesa->width(), mesa->height(),
                candela_image->width(), candela_image->height());
    return 1;
  }
  Metrics m = measure(mesa.value(), candela_image.value(), cls.channel_tolerance);
  long bad = m.total - m.within;
  double fraction = double(m.within) / double(std::max(m.total, 1L));
  bool pass = fraction >= cls.min_within_fraction && m.psnr_db >= cls.min_psnr_db &&
              (cls.max_bad_pixels < 0 || bad <= cls.max_bad_pixels);
  std::printf(
      "%s class=%.*s within(%d/255)=%.4f%% (need %.2f%%) bad_pixels=%ld (max %d) "
      "psnr=%.2fdB (need %.1f) max_diff=%d\n",
      pass ? "PASS" : "FAIL", int(cls.name.size()), cls.name.data(), cls.channel_tolerance,
      100.0 * fraction, 100.0 * cls.min_within_fraction, bad, cls.max_bad_pixels, m.psnr_db,
      cls.min_psnr_db, m.max_difference);
  if (!pass) {
    ImageRgba8 panel = side_by_side(mesa.value(), candela_image.value(), cls.channel_tolerance);
    if (candela::write_png(failure_path, panel))
      std::printf("side by side (Mesa | Candela | difference): %s\n", failure_path.c_str());
    else
      std::printf("could not write %s\n", failure_path.c_str());
  }
  return pass ? 0 : 1;
}

bool read_lines(const std::string& path, std::vector<std::string>& lines) {
  std::ifstream in(path);
  if (!in) return false;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return true;
}

int compare_texts(const std::string& mesa_path, const std::string& candela_path) {
  std::vector<std::string> mesa, candela_lines;
  if (!read_lines(mesa_path, mesa)) {
    std::printf("cannot read Mesa's output %s\n", mesa_path.c_str());
    return 2;
  }
  if (!read_lines(candela_path, candela_lines)) {
    std::printf("FAIL: cannot read Candela's output %s\n", candela_path.c_str());
    return 1;
  }
  size_t n = std::max(mesa.size(), candela_lines.size());
  int differing = 0;
  for (size_t i = 0; i < n; ++i) {
    const std::string& a = i < mesa.size() ? mesa[i] : "<missing>";
    const std::string& b = i < candela_lines.size() ? candela_lines[i] : "<missing>";
    if (a == b) continue;
    if (++differing <= 60)
      std::printf("line %zu:\n  mesa:    %s\n  candela: %s\n", i + 1, a.c_str(), b.c_str());
  }
  std::printf("%s class=text lines=%zu/%zu differing=%d\n", differing ? "FAIL" : "PASS",
              mesa.size(), candela_lines.size(), differing);
  return differing ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: compare_images CLASS MESA CANDELA FAILURE_PNG\n");
    return 2;
  }
  std::string class_name = argv[1];
  if (class_name == candela::conformance::kTextClass) return compare_texts(argv[2], argv[3]);
  const ThresholdClass* cls = candela::conformance::find_threshold_class(class_name);
  if (!cls) {
    std::fprintf(stderr, "unknown threshold class '%s'\n", class_name.c_str());
    return 2;
  }
  return compare_pngs(*cls, argv[2], argv[3], argv[4]);
}
