// `candela explain sutherland-hodgman [--polygon x,y,...] [--window ...]`:
// the polygon and the window, then the polygon after each window edge's
// clipper as small multiples (the edge, the half-plane it discards, the
// polygon before and after), then the result, from
// raster::trace_polygon_sutherland_hodgman.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "explain/clip_view.hpp"
#include "explain/layout.hpp"
#include "explain/registry.hpp"
#include "option_checks.hpp"
#include "raster/clip_polygon.hpp"

namespace candela::explain {
namespace {

constexpr int kPanelWidth = 330, kPanelHeight = 300, kGap = 16;

struct HodgmanArgs {
  // A concave arrow-like polygon poking out of every side of the window.
  std::vector<float> polygon = {2, 5, 8, 1, 14, 4, 10, 6, 13, 11, 6, 8, 5, 12};
  std::vector<float> window = {4, 3, 12, 9};
};

std::vector<Vec2> to_points(std::span<const float> values) {
  std::vector<Vec2> points;
  for (size_t i = 0; i + 1 < values.size(); i += 2) points.push_back({values[i], values[i + 1]});
  return points;
}

void draw_polygon(Canvas& canvas, const WorldView& view, std::span<const Vec2> polygon, Rgba8 fill,
                  Rgba8 outline, bool dashed) {
  std::vector<Vec2> mapped;
  for (Vec2 p : polygon) mapped.push_back(view.to_canvas(p));
  if (!dashed) canvas.fill_polygon(mapped, fill, 0.55f);
  for (size_t i = 0; i < mapped.size(); ++i) {
    Vec2 a = mapped[i], b = mapped[(i + 1) % mapped.size()];
    if (dashed)
      canvas.dashed_line(a, b, outline, 1, 4, 3);
    else
      canvas.line(a, b, outline, 2);
  }
  if (!dashed)
    for (Vec2 p : mapped) canvas.disc(p, 3, outline);
}

// One small multiple: the window, the polygon before (dashed) and after
// (filled), and the clip edge with the half-plane it throws away.
void draw_stage(Canvas& canvas, const WorldView& view, const ClipInput& frame,
                std::span<const Vec2> before, std::span<const Vec2> after, Vec2 edge_from,
                Vec2 edge_to) {
  draw_outcode_regions(canvas, view, frame.window, false);
  float dx = edge_to.x - edge_from.x, dy = edge_to.y - edge_from.y;
  float length = std::hypot(dx, dy);
  if (length > 0) {
    // The discarded side is right of the CCW edge: a big quad there and the
    // edge's whole line, both cut to the panel by Candela's own clippers.
    raster::ClipWindow panel{view.min_x, view.min_y, view.max_x, view.max_y};
    float reach = 4 * (view.max_x - view.min_x + view.max_y - view.min_y);
    Vec2 u{dx / length * reach, dy / length * reach},
        right{dy / length * reach, -dx / length * reach};
    Vec2 quad[4] = {{edge_from.x - u.x, edge_from.y - u.y},
                    {edge_from.x - u.x + right.x, edge_from.y - u.y + right.y},
                    {edge_from.x + u.x + right.x, edge_from.y + u.y + right.y},
                    {edge_from.x + u.x, edge_from.y + u.y}};
    std::vector<Vec2> shade;
    for (Vec2 p : raster::clip_polygon_sutherland_hodgman(quad, panel))
      shade.push_back(view.to_canvas(p));
    canvas.fill_polygon(shade, colors::kRed, 0.12f);
    if (auto line = raster::clip_line_liang_barsky({quad[0], quad[3]}, panel))
      canvas.line(view.to_canvas(line->p0), view.to_canvas(line->p1), colors::kRed, 1);
    canvas.line(view.to_canvas(edge_from), view.to_canvas(edge_to), colors::kRed, 3);
  }
  draw_polygon(canvas, view, before, colors::kMuted, colors::kMuted, true);
  draw_polygon(canvas, view, after, colors::kLightBlue, colors::kBlue, false);
  // The panel's frame hides whatever the shading drew past it.
  canvas.stroke_rect(view.left - 1, view.top - 1, view.width + 2, view.height + 2, colors::kWhite,
                     1);
}

Result<ImageRgba8> draw_sutherland_hodgman(const HodgmanArgs& args) {
  if (args.polygon.size() < 6 || args.polygon.size() % 2 != 0)
    return Error{"--polygon needs at least three x,y pairs"};
  ClipArgs window_args;
  window_args.window = args.window;
  std::vector<Vec2> polygon = to_points(args.polygon);
  window_args.x0 = window_args.x1 = polygon[0].x;
  window_args.y0 = window_args.y1 = polygon[0].y;
  Result<ClipInput> frame = validate_clip_args(window_args);
  if (!frame) return Error{frame.error()};
  for (Vec2 p : polygon)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::fabs(p.x) > 1e6f ||
        std::fabs(p.y) > 1e6f)
      return Error{"--polygon values must be finite numbers within +-1e6"};
  std::vector<Vec2> window = raster::window_polygon(frame->window);
  raster::SutherlandHodgmanTrace trace = raster::trace_polygon_sutherland_hodgman(polygon, window);

  Canvas canvas(kPageMargin * 2 + 3 * kPanelWidth + 2 * kGap, 120 + 2 * (kPanelHeight + kGap) + 40,
                colors::kWhite);
  draw_title(
      canvas, "Sutherland-Hodgman polygon clipping",
      "The polygon passes through one clipper per window edge (in counter-clockwise order). "
      "Each keeps the part on the\ninner side: per polygon edge it emits the inside vertices "
      "and the crossings with the clip line.");
  // Every panel shows the same world so the stages line up.
  ClipInput bounds = frame.value();
  for (Vec2 p : polygon) {
    bounds.segment.p0 = {std::min(bounds.segment.p0.x, p.x), std::min(bounds.segment.p0.y, p.y)};
    bounds.segment.p1 = {std::max(bounds.segment.p1.x, p.x), std::max(bounds.segment.p1.y, p.y)};
  }
  const char* edge_names[4] = {"bottom", "right", "top", "left"};
  for (int panel = 0; panel < 6; ++panel) {
    int x = kPageMargin + (panel % 3) * (kPanelWidth + kGap);
    int y = 104 + (panel / 3) * (kPanelHeight + kGap);
    std::string caption;
    if (panel == 0)
      caption = "input: " + std::to_string(polygon.size()) + " vertices";
    else if (panel == 5)
      caption = "result: " + std::to_string(trace.result.size()) + " vertices";
    else
      caption = std::to_string(panel) + ". after the " +
                (window.size() == 4 ? std::string(edge_names[panel - 1]) : "next") + " edge: " +
                std::to_string(trace.after_edge.size() >= static_cast<size_t>(panel)
                                   ? trace.after_edge[static_cast<size_t>(panel - 1)].size()
                                   : 0) +
                " vertices";
    int content = draw_panel(canvas, x, y, kPanelWidth, kPanelHeight, caption);
    WorldView view =
        fit_world(bounds, x + 8, content, kPanelWidth - 16, y + kPanelHeight - content - 8);
    view.left = x + (kPanelWidth - view.width) / 2;
    if (panel == 0 || panel == 5 || trace.after_edge.size() < static_cast<size_t>(panel)) {
      draw_outcode_regions(canvas, view, frame->window, false);
      if (panel == 0)
        draw_polygon(canvas, view, polygon, colors::kLightBlue, colors::kBlue, false);
      else
        draw_polygon(canvas, view, trace.result, colors::kLightGreen, colors::kGreen, false);
      continue;
    }
    size_t stage = static_cast<size_t>(panel - 1);
    std::span<const Vec2> before = stage == 0 ? std::span<const Vec2>(polygon)
                                              : std::span<const Vec2>(trace.after_edge[stage - 1]);
    draw_stage(canvas, view, frame.value(), before, trace.after_edge[stage], window[stage],
               window[(stage + 1) % window.size()]);
  }
  draw_legend(canvas, kPageMargin, canvas.height() - 30,
              {{colors::kLightBlue, "polygon after this clipper"},
               {colors::kMuted, "before (dashed)"},
               {colors::kLightRed, "half-plane discarded by the red clip edge"},
               {colors::kLightGreen, "final result"}});
  return canvas.take_image();
}

}  // namespace

DrawPage declare_sutherland_hodgman(CLI::App& command) {
  auto args = std::make_shared<HodgmanArgs>();
  command.add_option("--polygon", args->polygon, "polygon vertices X,Y,X,Y,... (at least 3)")
      ->delimiter(',')
      ->check(cli::number_in(-1e6, 1e6))
      ->capture_default_str();
  command.add_option("--window", args->window, "clip window XMIN,YMIN,XMAX,YMAX")
      ->expected(4)
      ->delimiter(',')
      ->check(cli::number_in(-1e6, 1e6))
      ->capture_default_str();
  return [args] { return draw_sutherland_hodgman(*args); };
}

}  // namespace candela::explain
