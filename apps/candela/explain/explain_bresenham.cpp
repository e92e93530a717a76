// `candela explain bresenham X0 Y0 X1 Y1`: the pixel grid, the ideal line
// between the two pixel centres, the pixels Bresenham's walk chose (numbered
// by step), the midpoint each step tested, and a table of the decision
// variable per step, all from raster::trace_line_bresenham.
#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>

#include "explain/canvas.hpp"
#include "explain/layout.hpp"
#include "explain/registry.hpp"
#include "option_checks.hpp"
#include "raster/bresenham.hpp"

namespace candela::explain {
namespace {

constexpr int kMaxSpan = 40;  // pixels per axis the grid can show legibly

struct BresenhamArgs {
  int x0 = 1, y0 = 2, x1 = 15, y1 = 8;
};

std::string pixel_text(Vec2i p) {
  return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")";
}

// The move to the next pixel in words, e.g. "x+1" or "x+1 y-1".
std::string move_text(const raster::BresenhamTrace& trace, bool minor_stepped) {
  std::string major = trace.x_major ? "x" : "y", minor = trace.x_major ? "y" : "x";
  std::string text = major + (trace.major_step > 0 ? "+1" : "-1");
  if (minor_stepped) text += " " + minor + (trace.minor_step > 0 ? "+1" : "-1");
  return text;
}

// The midpoint tested at a step: half-way between the two candidate pixels
// of the next major position.
Vec2 tested_midpoint(const raster::BresenhamTrace& trace, Vec2i pixel) {
  Vec2 centre{static_cast<float>(pixel.x) + 0.5f, static_cast<float>(pixel.y) + 0.5f};
  float major = static_cast<float>(trace.major_step),
        minor = 0.5f * static_cast<float>(trace.minor_step);
  return trace.x_major ? Vec2{centre.x + major, centre.y + minor}
                       : Vec2{centre.x + minor, centre.y + major};
}

Table decision_table(const raster::BresenhamTrace& trace) {
  Table table;
  std::string test = trace.tie_threshold == 0 ? "d>0?" : "d>-1?";
  table.headers = {"step", "pixel", "d", test, "next"};
  for (size_t i = 0; i < trace.steps.size(); ++i) {
    const raster::BresenhamTraceStep& step = trace.steps[i];
    bool last = i + 1 == trace.steps.size();
    table.rows.push_back({std::to_string(i), pixel_text(step.pixel),
                          last ? "" : std::to_string(step.decision),
                          last ? "" : (step.minor_stepped ? "yes" : "no"),
                          last ? "end" : move_text(trace, step.minor_stepped)});
    table.row_colors.push_back(step.minor_stepped ? colors::kBlue : colors::kInk);
  }
  return table;
}

void draw_line_grid(Canvas& canvas, const GridView& grid, const raster::BresenhamTrace& trace) {
  draw_grid(canvas, grid, grid.columns > 24 ? 5 : 1);
  for (size_t i = 0; i < trace.steps.size(); ++i) {
    Vec2i p = trace.steps[i].pixel;
    fill_cell(canvas, grid, p.x, p.y, colors::kLightBlue);
    if (grid.cell >= 18) {
      Vec2i corner = grid.cell_corner(p.x, p.y);
      canvas.text(corner.x + 3, corner.y + 3, std::to_string(i), colors::kBlue, 1);
    }
  }
  for (int y = grid.first_y; y < grid.first_y + grid.rows; ++y)
    for (int x = grid.first_x; x < grid.first_x + grid.columns; ++x)
      canvas.disc(grid.centre(x, y), 1.5f, colors::kMuted);
  for (size_t i = 0; i + 1 < trace.steps.size(); ++i) {
    Vec2 midpoint = grid.to_canvas(tested_midpoint(trace, trace.steps[i].pixel));
    canvas.ring(midpoint, std::max(2.5f, static_cast<float>(grid.cell) / 7), colors::kOrange, 1.5f);
  }
  canvas.smooth_line(grid.centre(trace.start.x, trace.start.y),
                     grid.centre(trace.end.x, trace.end.y), colors::kRed);
  canvas.smooth_line(grid.centre(trace.start.x, trace.start.y) + Vec2{0, 1},
                     grid.centre(trace.end.x, trace.end.y) + Vec2{0, 1}, colors::kRed);
}

Result<ImageRgba8> draw_bresenham(const BresenhamArgs& args) {
  Vec2i p0{args.x0, args.y0}, p1{args.x1, args.y1};
  int span_x = std::abs(p1.x - p0.x) + 1, span_y = std::abs(p1.y - p0.y) + 1;
  if (span_x > kMaxSpan || span_y > kMaxSpan)
    return Error{"the diagram shows lines up to " + std::to_string(kMaxSpan) +
                 " pixels per axis; got " + std::to_string(span_x) + " x " +
                 std::to_string(span_y)};
  raster::BresenhamTrace trace = raster::trace_line_bresenham(p0, p1);

  GridView grid;
  grid.columns = span_x + 2;
  grid.rows = span_y + 2;
  grid.first_x = std::min(p0.x, p1.x) - 1;
  grid.first_y = std::min(p0.y, p1.y) - 1;
  grid.cell = std::clamp(600 / std::max(grid.columns, grid.rows), 12, 44);
  Table table = decision_table(trace);
  TableSize table_size = measure_table(table);

  int width = std::max(kPageMargin * 3 + 24 + grid.width() + table_size.width, 760);
  int body_top = 96;
  int height = body_top + std::max(grid.height() + 80, table_size.height + 40) + kPageMargin;
  Canvas canvas(width, height, colors::kWhite);
  std::string major = trace.x_major ? "x" : "y", minor = trace.x_major ? "y" : "x";
  draw_title(canvas, "Bresenham's line " + pixel_text(p0) + " to " + pixel_text(p1),
             "d" + major + " = " + std::to_string(trace.major_delta) + ", d" + minor + " = " +
                 std::to_string(trace.minor_delta) + " (" + major + " major).  d0 = 2d" + minor +
                 " - d" + major + " = " + std::to_string(trace.initial_decision) +
                 ";  every step d += 2d" + minor + ";  when " + minor + " steps, also d -= 2d" +
                 major + ".");
  grid.left = kPageMargin + 24;
  grid.top = body_top;
  draw_line_grid(canvas, grid, trace);
  int legend_y = grid.top + grid.height() + 24;
  draw_legend(canvas, grid.left, legend_y,
              {{colors::kLightBlue, "chosen pixel (step number)"},
               {colors::kRed, "ideal line"},
               {colors::kOrange, "midpoint tested"}});
  canvas.text(grid.left, legend_y + 18,
              "d > 0: the ideal line passes beyond the midpoint, so the minor axis steps.\n"
              "d = 0 is a tie; it goes to the smaller coordinate (the test is d > -1 when\n"
              "the minor axis runs downwards), so the pixels do not depend on the direction.",
              colors::kMuted, 1);
  int table_x = grid.left + grid.width() + 24;
  canvas.text(table_x, body_top - 2, "decision variable per step", colors::kInk, 1);
  draw_table(canvas, table_x, body_top + 14, table);
  return canvas.take_image();
}

}  // namespace

DrawPage declare_bresenham(CLI::App& command) {
  auto args = std::make_shared<BresenhamArgs>();
  // Far enough for any line the diagram shows (kMaxSpan), near enough that
  // the span x1 - x0 never overflows an int.
  const CLI::Validator pixel = cli::whole_number_in(-1000000, 1000000);
  CLI::Option* x0_option =
      command.add_option("X0", args->x0, "start pixel x")->check(pixel)->capture_default_str();
  CLI::Option* y0_option =
      command.add_option("Y0", args->y0, "start pixel y")->check(pixel)->capture_default_str();
  CLI::Option* x1_option =
      command.add_option("X1", args->x1, "end pixel x")->check(pixel)->capture_default_str();
  CLI::Option* y1_option =
      command.add_option("Y1", args->y1, "end pixel y")->check(pixel)->capture_default_str();
  // The endpoints come all four or not at all (then the defaults draw).
  for (CLI::Option* option : {x0_option, y0_option, x1_option, y1_option})
    for (CLI::Option* other : {x0_option, y0_option, x1_option, y1_option})
      if (option != other) option->needs(other);
  return [args] { return draw_bresenham(*args); };
}

}  // namespace candela::explain
