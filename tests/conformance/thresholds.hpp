// The pass thresholds of the differential conformance suite, in one table
// (STYLE.md habit 5). Each program declares its class in its header
// ("// conformance-class: NAME"); tests/conformance/compare_images.cpp looks
// the class up here. Mesa's llvmpipe (GALLIUM_DRIVER=llvmpipe,
// LP_NUM_THREADS=1) is the reference image.
//
// A pixel is "within" when each of its R, G, B, A channels differs from
// Mesa's by at most `channel_tolerance` (out of 255). A test passes when
//   within pixels / all pixels >= min_within_fraction,
//   PSNR over all channels       >= min_psnr_db (identical images: +inf), and
//   pixels not within            <= max_bad_pixels (when >= 0).
#pragma once

#include <array>
#include <string_view>

namespace candela::conformance {

struct ThresholdClass {
  std::string_view name;
  int channel_tolerance;       // per channel, out of 255
  double min_within_fraction;  // of all pixels
  double min_psnr_db;
  int max_bad_pixels;  // -1: no limit beyond the fraction
  std::string_view rationale;
};

inline constexpr std::array kThresholdClasses = {
    // Filled primitives (triangles, quads, polygons, rects): the issue's
    // numbers. Coverage follows the same fill rule as llvmpipe, so only
    // colour/depth interpolation rounding and the odd edge pixel (exact
    // centre hits after a different vertex transform order) may differ.
    ThresholdClass{"filled", 2, 0.995, 40.0, -1,
                   "issue 3: >= 99.5 % of pixels within 2/255 and PSNR >= 40 dB"},
    // Lines and points: the spec leaves freedom (diamond exit, wide lines,
    // stipple, point sizes); Candela matches llvmpipe. The class is the
    // tightest that holds: on 2026-12-13 every passing line and point case
    // (36 of 40) matched llvmpipe with max_diff 0, so the same pixels must
    // be lit and each channel may differ only by the one step of float to
    // 8-bit rounding that the spec allows everywhere (as in "exact").
    ThresholdClass{"lines", 1, 1.0, 40.0, 0,
                   "tightest that holds: the same pixels as llvmpipe, each within 1/255"},
    ThresholdClass{"points", 1, 1.0, 40.0, 0,
                   "tightest that holds: the same pixels as llvmpipe, each within 1/255"},
    // No rasterization freedom at all (clears, scissor, masks, buffer
    // formats, read-back of flat colours): only the float -> 8-bit rounding
    // of a colour may differ, by one step.
    ThresholdClass{"exact", 1, 1.0, 40.0, 0,
                   "no freedom: every pixel within 1/255 (float to unorm rounding)"},
};

// Text programs (glGetError sequences, glGet values, glReadPixels dumps)
// compare line by line and must be identical; they have no table entry.
inline constexpr std::string_view kTextClass = "text";

constexpr const ThresholdClass* find_threshold_class(std::string_view name) {
  for (const ThresholdClass& c : kThresholdClasses)
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace candela::conformance
