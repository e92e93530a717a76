#include "explain/registry.hpp"

#include <array>

namespace candela::explain {

std::span<const ExplainPage> explain_pages() {
  static constexpr std::array kPages = {
      ExplainPage{"bresenham", "Bresenham's line: chosen pixels and the decision variable per step",
                  "candela explain bresenham 2 9 12 1 -o bresenham.png", declare_bresenham},
      ExplainPage{"cohen-sutherland",
                  "Cohen-Sutherland clipping: outcodes, regions and each subdivision step",
                  "candela explain cohen-sutherland 0 5 16 7 --window 4,3,12,9",
                  declare_cohen_sutherland},
      ExplainPage{"font", "the diagram font: every printable ASCII glyph at scales 1, 2 and 3",
                  "candela explain font -o font.png", declare_font},
      ExplainPage{"liang-barsky",
                  "Liang-Barsky clipping: p, q and t per window edge on the parameter line",
                  "candela explain liang-barsky 0 5 16 7 --window 4,3,12,9", declare_liang_barsky},
      ExplainPage{"overview",
                  "the raster algorithms at a glance: clipping, lines, scan conversion, hidden "
                  "surfaces",
                  "candela explain overview -o overview.png", declare_overview},
      ExplainPage{"scan-conversion",
                  "polygon scan conversion: edge table, spans per scanline, even-odd vs non-zero",
                  "candela explain scan-conversion --polygon 2,2,14,2,14,12,8,4,2,12",
                  declare_scan_conversion},
      ExplainPage{"sutherland-hodgman",
                  "Sutherland-Hodgman polygon clipping: the polygon after each window edge",
                  "candela explain sutherland-hodgman --polygon 1,1,15,2,8,12 --window 4,3,12,9",
                  declare_sutherland_hodgman},
      ExplainPage{"zbuffer-vs-painter",
                  "z-buffer vs painter's algorithm on cyclic and interpenetrating polygons",
                  "candela explain zbuffer-vs-painter -o hidden.png", declare_zbuffer_vs_painter},
  };
  return kPages;
}

}  // namespace candela::explain
