#include "explain/registry.hpp"

#include <array>

namespace candela::explain {

std::span<const ExplainPage> explain_pages() {
  static constexpr std::array kPages = {
      ExplainPage{"font", "the diagram font: every printable ASCII glyph at scales 1, 2 and 3",
                  "candela explain font -o font.png", declare_font},
  };
  return kPages;
}

}  // namespace candela::explain
