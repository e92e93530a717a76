// `candela explain overview`: four panels of the raster algorithms at work
// (demo/demo.hpp), the image `candela render` drew before scene files.
#include "demo/demo.hpp"
#include "explain/registry.hpp"

namespace candela::explain {

DrawPage declare_overview(CLI::App&) {
  return []() -> Result<ImageRgba8> { return demo::render_demo(); };
}

}  // namespace candela::explain
