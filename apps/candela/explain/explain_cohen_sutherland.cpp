// `candela explain cohen-sutherland X0 Y0 X1 Y1 [--window ...]`: the window,
// the nine regions with their outcodes, the segment, each subdivision step
// (numbered, with the part it cut away) and the visible part, from
// raster::trace_line_cohen_sutherland.
#include <memory>
#include <string>

#include "explain/clip_view.hpp"
#include "explain/layout.hpp"
#include "explain/registry.hpp"

namespace candela::explain {
namespace {

using raster::CohenSutherlandAction;

std::string action_text(const raster::CohenSutherlandStep& step) {
  switch (step.action) {
    case CohenSutherlandAction::kTrivialAccept:
      return "both 0000: accept";
    case CohenSutherlandAction::kTrivialReject:
      return "AND = " + outcode_text(step.outcode0 & step.outcode1) + ": reject";
    case CohenSutherlandAction::kClipEndpoint:
      return "P" + std::to_string(step.endpoint) + " to " + edge_name(step.edge) + " edge -> " +
             point_text(step.new_point);
    case CohenSutherlandAction::kRejectInvalid:
      return "invalid input: reject";
    case CohenSutherlandAction::kRejectStepLimit:
      return "step limit: reject";
  }
  return "";
}

Table step_table(const raster::CohenSutherlandTrace& trace) {
  Table table;
  table.headers = {"#", "P0", "P1", "codes", "action"};
  for (size_t i = 0; i < trace.steps.size(); ++i) {
    const raster::CohenSutherlandStep& step = trace.steps[i];
    table.rows.push_back(
        {std::to_string(i + 1), point_text(step.segment.p0), point_text(step.segment.p1),
         outcode_text(step.outcode0) + " " + outcode_text(step.outcode1), action_text(step)});
    table.row_colors.push_back(step.action == CohenSutherlandAction::kClipEndpoint ? colors::kInk
                               : step.action == CohenSutherlandAction::kTrivialAccept
                                   ? colors::kGreen
                                   : colors::kRed);
  }
  return table;
}

void draw_steps(Canvas& canvas, const WorldView& view, const ClipInput& input,
                const raster::CohenSutherlandTrace& trace) {
  Vec2 p0 = view.to_canvas(input.segment.p0), p1 = view.to_canvas(input.segment.p1);
  canvas.dashed_line(p0, p1, colors::kMuted, 1);
  for (size_t i = 0; i < trace.steps.size(); ++i) {
    const raster::CohenSutherlandStep& step = trace.steps[i];
    if (step.action != CohenSutherlandAction::kClipEndpoint) continue;
    Vec2 old_end = step.endpoint == 0 ? step.segment.p0 : step.segment.p1;
    canvas.line(view.to_canvas(old_end), view.to_canvas(step.new_point), colors::kLightRed, 5);
  }
  if (trace.result)
    canvas.line(view.to_canvas(trace.result->p0), view.to_canvas(trace.result->p1), colors::kGreen,
                4);
  for (size_t i = 0; i < trace.steps.size(); ++i) {
    const raster::CohenSutherlandStep& step = trace.steps[i];
    if (step.action != CohenSutherlandAction::kClipEndpoint) continue;
    Vec2 at = view.to_canvas(step.new_point);
    canvas.disc(at, 9, colors::kOrange);
    canvas.text(static_cast<int>(at.x) + 1, static_cast<int>(at.y) - 4, std::to_string(i + 1),
                colors::kWhite, 1, Align::kCenter);
  }
  canvas.disc(p0, 4, colors::kInk);
  canvas.disc(p1, 4, colors::kInk);
  uint8_t code0 = raster::compute_outcode(input.segment.p0, input.window);
  uint8_t code1 = raster::compute_outcode(input.segment.p1, input.window);
  draw_label(canvas, static_cast<int>(p0.x), static_cast<int>(p0.y) + 8,
             "P0 " + outcode_text(code0), colors::kInk, colors::kWhite, Align::kCenter);
  draw_label(canvas, static_cast<int>(p1.x), static_cast<int>(p1.y) - 18,
             "P1 " + outcode_text(code1), colors::kInk, colors::kWhite, Align::kCenter);
}

Result<ImageRgba8> draw_cohen_sutherland(const ClipArgs& args) {
  Result<ClipInput> input = validate_clip_args(args);
  if (!input) return Error{input.error()};
  raster::CohenSutherlandTrace trace =
      raster::trace_line_cohen_sutherland(input->segment, input->window);
  Table table = step_table(trace);
  TableSize table_size = measure_table(table);

  int body_top = 100;
  WorldView view = fit_world(input.value(), kPageMargin, body_top, 600, 500);
  int width = std::max(kPageMargin * 3 + view.width + table_size.width, 900);
  int height = body_top + std::max(view.height + 70, table_size.height + 220) + kPageMargin;
  Canvas canvas(width, height, colors::kWhite);
  draw_title(canvas, "Cohen-Sutherland line clipping",
             "Outcodes (bits top, bottom, right, left) classify each endpoint. Both 0000: accept. "
             "A common bit: reject.\nOtherwise move an outside endpoint onto the edge of one of "
             "its bits and repeat.");
  draw_outcode_regions(canvas, view, input->window, true);
  draw_steps(canvas, view, input.value(), trace);
  int legend_y = view.top + view.height + 14;
  draw_legend(canvas, view.left, legend_y,
              {{colors::kGreen, "visible part"},
               {colors::kLightRed, "cut away"},
               {colors::kOrange, "new endpoint (step #)"},
               {colors::kWhite, "window"}});
  std::string verdict = trace.result ? "visible: " + point_text(trace.result->p0) + " to " +
                                           point_text(trace.result->p1)
                                     : "rejected: nothing is visible";
  canvas.text(view.left, legend_y + 22, verdict, trace.result ? colors::kGreen : colors::kRed, 2);

  int table_x = view.left + view.width + kPageMargin;
  canvas.text(table_x, body_top, "subdivision steps", colors::kInk, 2);
  draw_table(canvas, table_x, body_top + 26, table);
  canvas.text(table_x, body_top + 40 + table_size.height,
              "window: x in [" + format_number(input->window.xmin) + ", " +
                  format_number(input->window.xmax) + "], y in [" +
                  format_number(input->window.ymin) + ", " + format_number(input->window.ymax) +
                  "]\nEach step clips against one edge; at most four\nsubdivisions are needed.",
              colors::kMuted, 1);
  return canvas.take_image();
}

}  // namespace

DrawPage declare_cohen_sutherland(CLI::App& command) {
  auto args = std::make_shared<ClipArgs>();
  declare_clip_args(command, *args);
  return [args] { return draw_cohen_sutherland(*args); };
}

}  // namespace candela::explain
