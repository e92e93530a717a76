// PNG read and write through libpng's simplified API. Writes are atomic
// (core/file_io.hpp): a failed write leaves no partial file behind.
#pragma once

#include <string>

#include "core/image.hpp"
#include "core/result.hpp"

namespace candela {

// Reads any PNG (grey, palette, 16-bit, with or without alpha) as 8-bit
// RGBA, row 0 at the top.
Result<ImageRgba8> read_png(const std::string& path);

// Writes 8-bit RGBA, row 0 at the top.
Status write_png(const std::string& path, const ImageRgba8& image);

}  // namespace candela
