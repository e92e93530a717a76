#include "explain/clip_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "explain/layout.hpp"
#include "option_checks.hpp"

namespace candela::explain {
namespace {

constexpr float kMaxCoordinate = 1e6f;  // beyond this the picture says nothing

bool reasonable(float v) {
  return std::isfinite(v) && std::fabs(v) <= kMaxCoordinate;
}

}  // namespace

void declare_clip_args(CLI::App& command, ClipArgs& args) {
  const CLI::Validator coordinate = cli::number_in(-kMaxCoordinate, kMaxCoordinate);
  CLI::Option* x0_option = command.add_option("X0", args.x0, "segment start x")
                               ->check(coordinate)
                               ->capture_default_str();
  CLI::Option* y0_option = command.add_option("Y0", args.y0, "segment start y")
                               ->check(coordinate)
                               ->capture_default_str();
  CLI::Option* x1_option =
      command.add_option("X1", args.x1, "segment end x")->check(coordinate)->capture_default_str();
  CLI::Option* y1_option =
      command.add_option("Y1", args.y1, "segment end y")->check(coordinate)->capture_default_str();
  // The endpoints come all four or not at all (then the defaults draw).
  for (CLI::Option* option : {x0_option, y0_option, x1_option, y1_option})
    for (CLI::Option* other : {x0_option, y0_option, x1_option, y1_option})
      if (option != other) option->needs(other);
  command.add_option("--window", args.window, "clip window XMIN,YMIN,XMAX,YMAX")
      ->expected(4)
      ->delimiter(',')
      ->check(coordinate)
      ->capture_default_str();
}

Result<ClipInput> validate_clip_args(const ClipArgs& args) {
  for (float v : {args.x0, args.y0, args.x1, args.y1})
    if (!reasonable(v)) return Error{"segment coordinates must be finite numbers within +-1e6"};
  if (args.window.size() != 4) return Error{"--window needs four numbers XMIN,YMIN,XMAX,YMAX"};
  for (float v : args.window)
    if (!reasonable(v)) return Error{"--window values must be finite numbers within +-1e6"};
  raster::ClipWindow window{args.window[0], args.window[1], args.window[2], args.window[3]};
  if (!(window.xmin < window.xmax && window.ymin < window.ymax)) {
    char given[128];
    std::snprintf(given, sizeof given, "%g,%g,%g,%g", window.xmin, window.ymin, window.xmax,
                  window.ymax);
    return Error{std::string("--window ") + given + ": needs XMIN < XMAX and YMIN < YMAX"};
  }
  return ClipInput{{{args.x0, args.y0}, {args.x1, args.y1}}, window};
}

WorldView fit_world(const ClipInput& input, int left, int top, int max_width, int max_height) {
  const raster::ClipWindow& w = input.window;
  float margin_x = (w.xmax - w.xmin) * 0.45f, margin_y = (w.ymax - w.ymin) * 0.45f;
  WorldView view;
  view.min_x = std::min({w.xmin - margin_x, input.segment.p0.x, input.segment.p1.x});
  view.max_x = std::max({w.xmax + margin_x, input.segment.p0.x, input.segment.p1.x});
  view.min_y = std::min({w.ymin - margin_y, input.segment.p0.y, input.segment.p1.y});
  view.max_y = std::max({w.ymax + margin_y, input.segment.p0.y, input.segment.p1.y});
  float pad = 0.04f * std::max(view.max_x - view.min_x, view.max_y - view.min_y);
  view.min_x -= pad, view.max_x += pad, view.min_y -= pad, view.max_y += pad;
  view.scale = std::min(static_cast<float>(max_width) / (view.max_x - view.min_x),
                        static_cast<float>(max_height) / (view.max_y - view.min_y));
  view.left = left;
  view.top = top;
  view.width = static_cast<int>(std::ceil((view.max_x - view.min_x) * view.scale));
  view.height = static_cast<int>(std::ceil((view.max_y - view.min_y) * view.scale));
  return view;
}

void draw_outcode_regions(Canvas& canvas, const WorldView& view, const raster::ClipWindow& window,
                          bool label_codes) {
  canvas.fill_rect(view.left, view.top, view.width, view.height, colors::kPanel);
  Vec2 low = view.to_canvas({window.xmin, window.ymin});
  Vec2 high = view.to_canvas({window.xmax, window.ymax});
  int wx0 = static_cast<int>(std::lround(low.x)), wx1 = static_cast<int>(std::lround(high.x));
  int wy0 = static_cast<int>(std::lround(high.y)), wy1 = static_cast<int>(std::lround(low.y));
  canvas.fill_rect(wx0, wy0, wx1 - wx0, wy1 - wy0, colors::kWhite);
  // The extended window edges split the plane into the nine regions.
  canvas.dashed_line({static_cast<float>(wx0), static_cast<float>(view.top)},
                     {static_cast<float>(wx0), static_cast<float>(view.top + view.height)},
                     colors::kMuted);
  canvas.dashed_line({static_cast<float>(wx1), static_cast<float>(view.top)},
                     {static_cast<float>(wx1), static_cast<float>(view.top + view.height)},
                     colors::kMuted);
  canvas.dashed_line({static_cast<float>(view.left), static_cast<float>(wy0)},
                     {static_cast<float>(view.left + view.width), static_cast<float>(wy0)},
                     colors::kMuted);
  canvas.dashed_line({static_cast<float>(view.left), static_cast<float>(wy1)},
                     {static_cast<float>(view.left + view.width), static_cast<float>(wy1)},
                     colors::kMuted);
  canvas.stroke_rect(wx0 - 1, wy0 - 1, wx1 - wx0 + 3, wy1 - wy0 + 3, colors::kInk, 2);
  if (!label_codes) return;
  // Codes hug the window so the segment's far ends rarely cover them.
  int columns[3] = {wx0 - 8, (wx0 + wx1) / 2, wx1 + 8};
  int rows[3] = {wy0 - 26, wy0 + 8, wy1 + 8};
  Align aligns[3] = {Align::kRight, Align::kCenter, Align::kLeft};
  uint8_t column_bits[3] = {raster::kOutcodeLeft, 0, raster::kOutcodeRight};
  uint8_t row_bits[3] = {raster::kOutcodeTop, 0, raster::kOutcodeBottom};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      uint8_t code = static_cast<uint8_t>(column_bits[c] | row_bits[r]);
      int y = r == 1 && c != 1 ? (wy0 + wy1) / 2 - 9 : rows[r];
      canvas.text(columns[c], y, outcode_text(code), code == 0 ? colors::kGreen : colors::kMuted, 2,
                  aligns[c]);
    }
}

std::string point_text(Vec2 p) {
  return "(" + format_number(p.x) + ", " + format_number(p.y) + ")";
}

std::string outcode_text(uint8_t outcode) {
  std::string text;
  for (uint8_t bit :
       {raster::kOutcodeTop, raster::kOutcodeBottom, raster::kOutcodeRight, raster::kOutcodeLeft})
    text.push_back((outcode & bit) ? '1' : '0');
  return text;
}

std::string edge_name(raster::WindowEdge edge) {
  switch (edge) {
    case raster::WindowEdge::kLeft:
      return "left";
    case raster::WindowEdge::kRight:
      return "right";
    case raster::WindowEdge::kBottom:
      return "bottom";
    case raster::WindowEdge::kTop:
      return "top";
    case raster::WindowEdge::kNone:
      break;
  }
  return "-";
}

}  // namespace candela::explain
