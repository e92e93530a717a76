// The font test sheet: every printable ASCII glyph at scales 1, 2 and 3, plus
// sample labels of the kind the pages use, to check legibility by eye.
#include <string>

#include "explain/canvas.hpp"
#include "explain/font.hpp"
#include "explain/registry.hpp"

namespace candela::explain {

DrawPage declare_font(CLI::App&) {
  return []() -> Result<ImageRgba8> {
    Canvas canvas(760, 420, colors::kWhite);
    canvas.text(20, 14, "Candela diagram font", colors::kInk, 3);
    std::string all;
    for (char c = 32; c < 127; ++c) all.push_back(c);
    int y = 60;
    for (int scale = 1; scale <= 3; ++scale) {
      canvas.text(20, y, "scale " + std::to_string(scale) + ":", colors::kMuted, 1);
      for (size_t start = 0; start < all.size(); start += 32) {
        canvas.text(80, y, all.substr(start, 32), colors::kInk, scale);
        y += (kLineHeight + 2) * scale;
      }
      y += 8;
    }
    canvas.text(20, y, "x0=3 y0=-2  d = 2dy - dx = -7  t in [0.25, 0.80]  outcode 1010",
                colors::kBlue, 1);
    canvas.text(20, y + 16, "The quick brown fox jumps over the lazy dog; 0O 1lI 5S 8B",
                colors::kRed, 2);
    return canvas.take_image();
  };
}

}  // namespace candela::explain
