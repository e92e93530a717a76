// The built-in default image of `candela render` (and `make demo`): labelled
// panels that exercise the raster/ algorithms. Consumes nothing; produces
// one RGBA8 image, row 0 at the top.
#pragma once

#include "core/image.hpp"

namespace candela::demo {

inline constexpr Rgba8 kDemoBackground{250, 249, 245, 255};

ImageRgba8 render_demo();

}  // namespace candela::demo
