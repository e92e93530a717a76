// The display stage: from the linear float colours the renderer computes to
// the integers a display stores. Transfer functions (a power-law gamma, and
// the exact piecewise sRGB curves of IEC 61966-2-1:1999), quantisation to
// n-bit channels and to the packed RGB565 and RGB332 formats, and two ways of
// hiding the quantisation steps: ordered dithering with Bayer matrices
// (B. E. Bayer, "An optimum method for two-level rendition of continuous-tone
// pictures", IEEE ICC 1973) and error diffusion (R. W. Floyd and L.
// Steinberg, "An adaptive algorithm for spatial greyscale", Proc. SID 17(2),
// 1976).
//
// Consumes: linear values or ImageRgbaF (linear RGBA); encoded values in
//   [0, 1] for the quantisers.
// Produces: encoded floats, integer levels, packed pixels, or ImageRgba8.
//
// Every function first clamps its input to [0, 1], with NaN and −Inf going
// to 0 and +Inf to 1, so bad pixels become black or white and never spread
// (not even through error diffusion). Alpha is coverage, already linear: it
// is never gamma-encoded, and it is rounded, not dithered.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/image.hpp"
#include "core/vec.hpp"

namespace candela::raster {

// [0, 1] clamp that maps NaN to 0.
float clamp_unit(float value);

// ---- Transfer functions -------------------------------------------------
// Power law: encoded = linear^(1/gamma), linear = encoded^gamma. A gamma that
// is not finite and positive is treated as 1 (no encoding).
float gamma_encode(float linear, float gamma);
float gamma_decode(float encoded, float gamma);

// sRGB (IEC 61966-2-1): 12.92·L for L <= 0.0031308, else 1.055·L^(1/2.4) − 0.055;
// the inverse E/12.92 for E <= 0.04045, else ((E + 0.055)/1.055)^2.4.
float srgb_encode(float linear);
float srgb_decode(float encoded);

enum class TransferCurve { kLinear, kSrgb, kGamma };

struct TransferFunction {
  TransferCurve curve = TransferCurve::kSrgb;
  float gamma = 2.2f;  // used by kGamma only
};

float transfer_encode(TransferFunction transfer, float linear);
float transfer_decode(TransferFunction transfer, float encoded);

// ---- Bayer matrices ------------------------------------------------------
// The n×n index matrix built by Bayer's recursion M1 = [0],
// M2n = [[4·Mn, 4·Mn + 2], [4·Mn + 3, 4·Mn + 1]]: a permutation of 0..n²−1 in
// which every prefix 0..4^k−1 is spread one per (n/2^k)-sized block.
struct BayerMatrix {
  int size = 1;             // n, a power of two
  std::vector<int> values;  // row-major, values[y·n + x]

  // The matrix tiles the plane; any x, y (negative too) is valid.
  int at(int x, int y) const {
    return values[size_t(y & (size - 1)) * size_t(size) + size_t(x & (size - 1))];
  }
  // Threshold in (0, 1): (index + 0.5) / n², uniformly spaced over a tile.
  float threshold(int x, int y) const { return (float(at(x, y)) + 0.5f) / float(size * size); }
};

inline constexpr int kBayerMaxSize = 256;

// size is rounded down to a power of two and clamped to [1, kBayerMaxSize].
BayerMatrix make_bayer_matrix(int size);

// ---- Quantisation of one channel ----------------------------------------
// An unsigned normalised channel of `bits` bits (clamped to [1, 16]) has
// levels 0..2^bits − 1, the top one meaning 1.0.
uint32_t unorm_max_level(int bits);
// Level floor(v·max + threshold) for threshold in [0, 1): 0.5 rounds to
// nearest (error at most half a step), a Bayer threshold dithers.
uint32_t quantize_unorm(float encoded, int bits, float threshold = 0.5f);
float dequantize_unorm(uint32_t level, int bits);

// ---- Packed formats ------------------------------------------------------
// RGB565: red in bits 15..11, green 10..5, blue 4..0. RGB332: red 7..5,
// green 4..2, blue 1..0. Inputs are encoded colours; `threshold` as above.
uint16_t pack_rgb565(Vec3 encoded, float threshold = 0.5f);
Vec3 unpack_rgb565(uint16_t pixel);
uint8_t pack_rgb332(Vec3 encoded, float threshold = 0.5f);
Vec3 unpack_rgb332(uint8_t pixel);

// ---- Images ----------------------------------------------------------------
enum class PixelFormat { kRgba8888, kRgb565, kRgb332 };
enum class Dither { kNone, kOrdered, kFloydSteinberg };

struct DitherOptions {
  Dither method = Dither::kNone;
  int bayer_size = 4;  // kOrdered only
};

struct ChannelBits {
  int r = 8, g = 8, b = 8, a = 8;  // a = 0: no alpha stored (reads back as 1)
};
ChannelBits channel_bits(PixelFormat format);

// Transfer-encodes the colour channels of a linear image; alpha is clamped.
ImageRgbaF encode_image(const ImageRgbaF& linear, TransferFunction transfer);

// Quantises an ENCODED image. Floyd–Steinberg runs in Image row order, left
// to right, with the weights 7/16 (right), 3/16, 5/16, 1/16 (next row).
ImageRgba8 quantize_image_rgba8(const ImageRgbaF& encoded, DitherOptions dither = {});
std::vector<uint16_t> quantize_image_rgb565(const ImageRgbaF& encoded, DitherOptions dither = {});
std::vector<uint8_t> quantize_image_rgb332(const ImageRgbaF& encoded, DitherOptions dither = {});

// Packed pixels (width·height of them, row-major) back to 8-bit RGBA for
// viewing; a wrong-sized span gives an empty image.
ImageRgba8 expand_rgb565(std::span<const uint16_t> pixels, int width, int height);
ImageRgba8 expand_rgb332(std::span<const uint8_t> pixels, int width, int height);

// ---- Tone mapping ------------------------------------------------------------
// High-dynamic-range radiance (a path tracer's, emitters above 1) to [0, 1]
// before the transfer function, after scaling by 2^exposure:
// - kClip: each channel clamped, what a display does unasked;
// - kReinhard: the global operator of Reinhard, Stark, Shirley and Ferwerda,
//   "Photographic tone reproduction for digital images" (SIGGRAPH 2002),
//   L_d = L / (1 + L) on the Rec. 709 luminance L, the colour scaled by
//   L_d / L so hues keep their ratios (then clamped);
// - kAces: K. Narkowicz's fit of the ACES filmic curve (2015), per channel
//   x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14).
// Alpha is never tone mapped. NaN becomes 0, +Inf 1, as everywhere here.
enum class ToneCurve { kClip, kReinhard, kAces };
struct ToneMapping {
  ToneCurve curve = ToneCurve::kClip;
  float exposure = 0.0f;  // in stops
};
Vec3 tone_map(Vec3 linear, ToneMapping tone);
ImageRgbaF tone_map_image(const ImageRgbaF& linear, ToneMapping tone);

// The whole display stage: tone map, encode with the transfer function,
// quantise to the format (dithered as asked), and return what the display
// would show as 8-bit RGBA (RGB565 and RGB332 expanded back to 8 bits).
struct DisplayOptions {
  TransferFunction transfer;
  PixelFormat format = PixelFormat::kRgba8888;
  DitherOptions dither;
  ToneMapping tone;  // applied first
};

ImageRgba8 display_image(const ImageRgbaF& linear, const DisplayOptions& options);

}  // namespace candela::raster
