// Writing a rendered image by the output file's extension (DESIGN.md,
// "Command line"): .png (8-bit RGBA), .ppm (binary P6, 8-bit RGB) and .pfm
// (Portable Float Map, 32-bit float RGB, little-endian, rows bottom to top as
// the format prescribes). 8-bit outputs are encoded with 1/gamma (gamma 1:
// the values as rendered); PFM keeps the floats. Every write is atomic
// (core/file_io.hpp): on failure no file is left.
#pragma once

#include <string>

#include "core/image.hpp"
#include "core/result.hpp"

namespace candela::cli {

enum class ImageFormat { kPng, kPpm, kPfm };

// The format an output path asks for, or an Error naming the path (.exr:
// OpenEXR output is not available; anything else: unknown extension).
Result<ImageFormat> output_format(const std::string& path);

Status write_image(const std::string& path, const ImageRgbaF& image, float gamma = 1.0f);

// 8-bit RGBA with 1/gamma applied per colour channel.
ImageRgba8 encode_8bit(const ImageRgbaF& image, float gamma);

ImageRgbaF to_float_image(const ImageRgba8& image);

}  // namespace candela::cli
