// OpenEXR encoding of a float image (half-float RGBA, ZIP compression) in
// memory, through the OpenEXR library (Debian libopenexr-dev), so the file
// itself is written atomically like every other output (core/file_io.hpp).
#pragma once

#include <vector>

#include "core/image.hpp"
#include "core/result.hpp"

namespace candela::cli {

// The bytes of an .exr file of `image` (row 0 at the top, as OpenEXR's
// default INCREASING_Y line order stores it), or an Error from the library.
Result<std::vector<unsigned char>> encode_exr(const ImageRgbaF& image);

}  // namespace candela::cli
