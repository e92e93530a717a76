// Shared by the line-clipping pages (Cohen–Sutherland, Liang–Barsky): their
// arguments (a segment and a clip window), the mapping of that 2-D world
// onto a diagram panel, and the window with its nine outcode regions.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "explain/canvas.hpp"
#include "raster/clip2d.hpp"

namespace candela::explain {

struct ClipArgs {
  float x0 = 3, y0 = -1, x1 = 14, y1 = 13;
  std::vector<float> window = {4, 3, 12, 9};  // xmin, ymin, xmax, ymax
};

// Declares X0 Y0 X1 Y1 and --window XMIN,YMIN,XMAX,YMAX on `command`.
void declare_clip_args(CLI::App& command, ClipArgs& args);

struct ClipInput {
  raster::Segment2 segment;
  raster::ClipWindow window;
};
// Checks the values (finite, not huge, a window of positive size).
Result<ClipInput> validate_clip_args(const ClipArgs& args);

// A uniform-scale map from world coordinates (y up) to a panel (y down).
struct WorldView {
  float min_x = 0, min_y = 0, max_x = 1, max_y = 1;
  int left = 0, top = 0, width = 1, height = 1;
  float scale = 1;

  Vec2 to_canvas(Vec2 p) const {
    return {static_cast<float>(left) + (p.x - min_x) * scale,
            static_cast<float>(top) + static_cast<float>(height) - (p.y - min_y) * scale};
  }
};

// Fits the segment and the window, with room around the window for the
// outer regions, into a panel at (left, top) of at most max_width × max_height.
WorldView fit_world(const ClipInput& input, int left, int top, int max_width, int max_height);

// The nine regions tinted by outcode (with their 4-bit codes, TBRL), the
// window outlined, and world grid ticks.
void draw_outcode_regions(Canvas& canvas, const WorldView& view, const raster::ClipWindow& window,
                          bool label_codes);

// "(1.5, 2)" with short numbers.
std::string point_text(Vec2 p);
// Outcode as the four bits top-bottom-right-left, e.g. "1010".
std::string outcode_text(uint8_t outcode);
std::string edge_name(raster::WindowEdge edge);

}  // namespace candela::explain
