#include "explain/registry.hpp"

#include <array>

namespace candela::explain {

std::span<const ExplainPage> explain_pages() {
  static constexpr std::array kPages = {
      ExplainPage{"bresenham", "Bresenham's line: chosen pixels and the decision variable per step",
                  "candela explain bresenham 2 9 12 1 -o bresenham.png", declare_bresenham},
      ExplainPage{"font", "the diagram font: every printable ASCII glyph at scales 1, 2 and 3",
                  "candela explain font -o font.png", declare_font},
  };
  return kPages;
}

}  // namespace candela::explain
