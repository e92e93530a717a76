#include "demo/demo.hpp"

#include "explain/canvas.hpp"

namespace candela::demo {

using explain::Align;
using explain::Canvas;
namespace colors = explain::colors;

ImageRgba8 render_demo() {
  Canvas canvas(1200, 800, kDemoBackground);
  canvas.text(600, 16, "Candela: the raster algorithms", colors::kInk, 3, Align::kCenter);
  return canvas.take_image();
}

}  // namespace candela::demo
