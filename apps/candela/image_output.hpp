// Writing a rendered image by the output file's extension (DESIGN.md,
// "Command line"): .png (8-bit RGBA), .ppm (binary P6, 8-bit RGB) and .pfm
// (Portable Float Map, 32-bit float RGB, little-endian, rows bottom to top as
// the format prescribes) and .exr (OpenEXR, half-float RGBA: exr_output.hpp). 8-bit outputs go
// through the display stage of raster/display.hpp — a transfer function (linear, a power-law gamma
// or sRGB), optionally quantised to what an RGB565 or RGB332 display holds, dithered or not — and
// PFM keeps the floats. Every write is atomic (core/file_io.hpp): on failure no file is left.
#pragma once

#include <string>
#include <vector>

#include "core/image.hpp"
#include "core/result.hpp"
#include "raster/display.hpp"

namespace candela::cli {

enum class ImageFormat { kPng, kPpm, kPfm, kExr };

// The output formats by extension (lower case), one table for the writer,
// the -o check and the help text.
struct OutputFormat {
  const char* extension;
  ImageFormat format;
};
inline constexpr OutputFormat kOutputFormats[] = {{".png", ImageFormat::kPng},
                                                  {".ppm", ImageFormat::kPpm},
                                                  {".pfm", ImageFormat::kPfm},
                                                  {".exr", ImageFormat::kExr}};

// The extensions of kOutputFormats, and as text: ".png, .ppm, .pfm or .exr".
std::vector<std::string> output_extensions();
std::string output_extension_list();

// The format an output path asks for, or an Error naming the path and the
// extensions there are.
Result<ImageFormat> output_format(const std::string& path);

// The display options of a plain 8-bit write: linear, full 8 bits, no dither.
inline raster::DisplayOptions linear_display() {
  return {{raster::TransferCurve::kLinear, 1.0f}, raster::PixelFormat::kRgba8888, {}, {}};
}

Status write_image(const std::string& path, const ImageRgbaF& image,
                   const raster::DisplayOptions& display = linear_display());

// What an 8-bit output holds: the display stage applied to the image.
ImageRgba8 encode_8bit(const ImageRgbaF& image,
                       const raster::DisplayOptions& display = linear_display());

ImageRgbaF to_float_image(const ImageRgba8& image);

}  // namespace candela::cli
