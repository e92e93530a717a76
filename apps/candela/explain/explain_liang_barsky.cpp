// `candela explain liang-barsky X0 Y0 X1 Y1 [--window ...]`: the segment as
// P(t) = P0 + t (P1 - P0), one inequality p t <= q per window edge with its
// entering or leaving t, the parameter line t in [0, 1] with those values,
// and the interval [t_enter, t_leave] that remains visible, from
// raster::trace_line_liang_barsky.
#include <algorithm>
#include <memory>
#include <string>

#include "explain/clip_view.hpp"
#include "explain/layout.hpp"
#include "explain/registry.hpp"

namespace candela::explain {
namespace {

using raster::LiangBarskyAction;

constexpr double kShownMin = -0.5, kShownMax = 1.5;  // the drawn stretch of the t axis

struct Parametrisation {
  Vec2 origin, direction;  // P(t) = origin + t direction
  Vec2 at(double t) const {
    return {origin.x + static_cast<float>(t) * direction.x,
            origin.y + static_cast<float>(t) * direction.y};
  }
};

Parametrisation parametrise(const ClipInput& input, const raster::LiangBarskyTrace& trace) {
  Vec2 a = trace.reversed ? input.segment.p1 : input.segment.p0;
  Vec2 b = trace.reversed ? input.segment.p0 : input.segment.p1;
  return {a, {b.x - a.x, b.y - a.y}};
}

std::string kind_text(LiangBarskyAction action) {
  switch (action) {
    case LiangBarskyAction::kParallelInside:
      return "parallel, inside";
    case LiangBarskyAction::kParallelOutside:
      return "parallel, outside";
    case LiangBarskyAction::kEntering:
      return "p<0 entering";
    case LiangBarskyAction::kLeaving:
      return "p>0 leaving";
  }
  return "";
}

Rgba8 kind_color(LiangBarskyAction action) {
  return action == LiangBarskyAction::kEntering  ? colors::kGreen
         : action == LiangBarskyAction::kLeaving ? colors::kRed
                                                 : colors::kMuted;
}

Table edge_table(const raster::LiangBarskyTrace& trace) {
  Table table;
  table.headers = {"edge", "p", "q", "t = q/p", "kind", "t_enter", "t_leave"};
  for (const raster::LiangBarskyStep& step : trace.steps) {
    bool parallel = step.action == LiangBarskyAction::kParallelInside ||
                    step.action == LiangBarskyAction::kParallelOutside;
    table.rows.push_back({edge_name(step.edge), format_number(step.p), format_number(step.q),
                          parallel ? "-" : format_number(step.t, 3), kind_text(step.action),
                          format_number(step.t_enter, 3),
                          step.empty ? "empty" : format_number(step.t_leave, 3)});
    table.row_colors.push_back(kind_color(step.action));
  }
  return table;
}

void draw_world(Canvas& canvas, const WorldView& view, const ClipInput& input,
                const raster::LiangBarskyTrace& trace) {
  draw_outcode_regions(canvas, view, input.window, false);
  Parametrisation line = parametrise(input, trace);
  canvas.line(view.to_canvas(input.segment.p0), view.to_canvas(input.segment.p1), colors::kLightRed,
              3);
  if (trace.result)
    canvas.line(view.to_canvas(trace.result->p0), view.to_canvas(trace.result->p1), colors::kGreen,
                4);
  for (const raster::LiangBarskyStep& step : trace.steps) {
    if (step.action != LiangBarskyAction::kEntering && step.action != LiangBarskyAction::kLeaving)
      continue;
    Vec2 at = view.to_canvas(line.at(step.t));
    canvas.ring(at, 5, kind_color(step.action), 2);
    draw_label(canvas, static_cast<int>(at.x) + 8, static_cast<int>(at.y) - 4,
               edge_name(step.edge) + " t=" + format_number(step.t, 2), kind_color(step.action),
               colors::kWhite);
  }
  Vec2 p0 = view.to_canvas(input.segment.p0), p1 = view.to_canvas(input.segment.p1);
  canvas.disc(p0, 4, colors::kInk);
  canvas.disc(p1, 4, colors::kInk);
  draw_label(canvas, static_cast<int>(p0.x) - 8, static_cast<int>(p0.y) + 6,
             trace.reversed ? "P0 (t=1)" : "P0 (t=0)", colors::kInk, colors::kWhite, Align::kRight);
  draw_label(canvas, static_cast<int>(p1.x) - 8, static_cast<int>(p1.y) - 6,
             trace.reversed ? "P1 (t=0)" : "P1 (t=1)", colors::kInk, colors::kWhite, Align::kRight);
}

// The t axis from kShownMin to kShownMax with [0, 1] emphasised, each edge's
// t marked (clamped to the axis ends with its true value in the label) and
// the surviving interval as a bar.
void draw_parameter_line(Canvas& canvas, int left, int top, int width,
                         const raster::LiangBarskyTrace& trace) {
  auto x_of = [&](double t) {
    double clamped = std::clamp(t, kShownMin, kShownMax);
    return static_cast<float>(left) +
           static_cast<float>((clamped - kShownMin) / (kShownMax - kShownMin)) *
               static_cast<float>(width);
  };
  float axis_y = static_cast<float>(top + 60);
  canvas.line({x_of(kShownMin), axis_y}, {x_of(kShownMax), axis_y}, colors::kMuted, 1);
  canvas.line({x_of(0), axis_y}, {x_of(1), axis_y}, colors::kInk, 3);
  for (double t = kShownMin; t <= kShownMax + 1e-9; t += 0.25) {
    canvas.line({x_of(t), axis_y - 4}, {x_of(t), axis_y + 4}, colors::kInk, 1);
    canvas.text(static_cast<int>(x_of(t)), static_cast<int>(axis_y) + 10, format_number(t),
                colors::kMuted, 1, Align::kCenter);
  }
  int entering_count = 0, leaving_count = 0;  // alternate label heights per side
  for (const raster::LiangBarskyStep& step : trace.steps) {
    if (step.action != LiangBarskyAction::kEntering && step.action != LiangBarskyAction::kLeaving)
      continue;
    float x = x_of(step.t);
    Rgba8 color = kind_color(step.action);
    bool entering = step.action == LiangBarskyAction::kEntering;
    // Entering marks sit above the axis, leaving marks below.
    int stagger = entering ? entering_count++ % 2 : leaving_count++ % 2;
    float tip = entering ? axis_y - 6 : axis_y + 26;
    float tail = entering ? axis_y - 30 - 16.0f * static_cast<float>(stagger)
                          : axis_y + 50 + 16.0f * static_cast<float>(stagger);
    canvas.arrow({x, tail}, {x, tip}, color, 2, 7);
    int text_y = entering ? static_cast<int>(tail) - 12 : static_cast<int>(tail) + 3;
    canvas.text(static_cast<int>(x), text_y, edge_name(step.edge) + " " + format_number(step.t, 2),
                color, 1, Align::kCenter);
  }
  bool visible = trace.result.has_value() && !trace.steps.empty();
  if (visible) {
    const raster::LiangBarskyStep& last = trace.steps.back();
    canvas.fill_rect(static_cast<int>(x_of(last.t_enter)), static_cast<int>(axis_y) - 3,
                     std::max(2, static_cast<int>(x_of(last.t_leave) - x_of(last.t_enter))), 7,
                     colors::kGreen);
  }
  canvas.text(left, top, "parameter line t", colors::kInk, 2);
}

Result<ImageRgba8> draw_liang_barsky(const ClipArgs& args) {
  Result<ClipInput> input = validate_clip_args(args);
  if (!input) return Error{input.error()};
  raster::LiangBarskyTrace trace = raster::trace_line_liang_barsky(input->segment, input->window);
  Table table = edge_table(trace);
  TableSize table_size = measure_table(table);

  int body_top = 100;
  WorldView view = fit_world(input.value(), kPageMargin, body_top, 480, 380);
  int width = std::max(kPageMargin * 3 + view.width + table_size.width, 1000);
  int height = body_top + view.height + 230;
  Canvas canvas(width, height, colors::kWhite);
  draw_title(
      canvas, "Liang-Barsky line clipping",
      "P(t) = P0 + t (P1 - P0). Each window edge gives p t <= q: p < 0 enters (t_enter = max), "
      "p > 0 leaves (t_leave = min),\np = 0 is parallel (q < 0: outside). Visible iff "
      "t_enter <= t_leave, starting from [0, 1].");
  draw_world(canvas, view, input.value(), trace);

  int table_x = view.left + view.width + kPageMargin;
  canvas.text(table_x, body_top, "one inequality per edge", colors::kInk, 2);
  draw_table(canvas, table_x, body_top + 26, table);
  std::string verdict;
  if (trace.invalid_input)
    verdict = "invalid input: rejected";
  else if (trace.result)
    verdict = "t in [" + format_number(trace.steps.back().t_enter, 3) + ", " +
              format_number(trace.steps.back().t_leave, 3) + "]: visible\n" +
              point_text(trace.result->p0) + " to " + point_text(trace.result->p1);
  else
    verdict = "empty interval: rejected";
  canvas.text(table_x, body_top + 40 + table_size.height, verdict,
              trace.result ? colors::kGreen : colors::kRed, 2);
  if (trace.reversed)
    canvas.text(table_x, body_top + 90 + table_size.height,
                "(P0 is far away: t runs from P1 to P0 for precision)", colors::kMuted, 1);
  draw_parameter_line(canvas, kPageMargin + 20, view.top + view.height + 20,
                      width - 2 * kPageMargin - 40, trace);
  return canvas.take_image();
}

}  // namespace

DrawPage declare_liang_barsky(CLI::App& command) {
  auto args = std::make_shared<ClipArgs>();
  declare_clip_args(command, *args);
  return [args] { return draw_liang_barsky(*args); };
}

}  // namespace candela::explain
