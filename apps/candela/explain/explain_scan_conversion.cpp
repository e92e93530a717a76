// `candela explain scan-conversion [--polygon x,y,...]`: a self-intersecting
// polygon scan-converted with the edge table / active edge table, shown on
// the pixel grid under the even-odd and the non-zero rule side by side,
// with the edge table and each scanline's crossings (winding after each) and
// spans, from raster::trace_polygon_fill.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "explain/canvas.hpp"
#include "explain/layout.hpp"
#include "explain/registry.hpp"
#include "option_checks.hpp"
#include "raster/polygon_fill.hpp"

namespace candela::explain {
namespace {

constexpr int kMaxGrid = 40;

struct ScanArgs {
  // A five-pointed star drawn in one stroke: its centre has winding 2.
  std::vector<float> polygon = {10, 1, 16.5f, 14, 2, 8.5f, 18, 8.5f, 3.5f, 14};
};

// Appends `word` after a space (GCC 12 warns falsely on "" + string, -Wrestrict).
void append_word(std::string& text, const std::string& word) {
  if (!text.empty()) text.push_back(' ');
  text.append(word);
}

raster::PixelRect grid_rect(std::span<const Vec2> polygon) {
  float min_x = polygon[0].x, max_x = min_x, min_y = polygon[0].y, max_y = min_y;
  for (Vec2 p : polygon) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  return {static_cast<int>(std::floor(min_x)) - 1, static_cast<int>(std::floor(min_y)) - 1,
          static_cast<int>(std::ceil(max_x)) + 1, static_cast<int>(std::ceil(max_y)) + 1};
}

void draw_fill(Canvas& canvas, const GridView& grid, std::span<const Vec2> polygon,
               const raster::PolygonFillTrace& trace, Rgba8 fill) {
  for (const raster::ScanlineStep& line : trace.scanlines)
    for (const raster::Span& span : line.spans)
      for (int x = span.x_begin; x < span.x_end; ++x) fill_cell(canvas, grid, x, span.y, fill, 0);
  draw_grid(canvas, grid, 2);
  for (size_t i = 0; i < polygon.size(); ++i)
    canvas.line(grid.to_canvas(polygon[i]), grid.to_canvas(polygon[(i + 1) % polygon.size()]),
                colors::kInk, 2);
  for (const raster::ScanlineStep& line : trace.scanlines)
    for (const raster::Crossing& crossing : line.crossings)
      canvas.disc(
          grid.to_canvas({static_cast<float>(crossing.x), static_cast<float>(line.y) + 0.5f}), 2.5f,
          colors::kRed);
  for (size_t i = 0; i < polygon.size(); ++i) {
    Vec2 at = grid.to_canvas(polygon[i]);
    // Built by append: GCC 12 warns falsely (-Wrestrict) on "v" + string.
    std::string label("v");
    label.append(std::to_string(i));
    draw_label(canvas, static_cast<int>(at.x) + 5, static_cast<int>(at.y) - 12, label, colors::kInk,
               colors::kWhite);
  }
}

Table edge_table(const raster::PolygonFillTrace& trace, size_t vertex_count) {
  Table table;
  table.headers = {"edge", "bucket y", "y_max", "x at y_min", "1/m", "wind"};
  for (const raster::ScanEdge& edge : trace.edge_table)
    table.rows.push_back({"v" + std::to_string(edge.vertex) + "-v" +
                              std::to_string((static_cast<size_t>(edge.vertex) + 1) % vertex_count),
                          std::to_string(edge.first_row), format_number(edge.y_max),
                          format_number(edge.x_at_y_min), format_number(edge.inverse_slope),
                          edge.winding > 0 ? "+1" : "-1"});
  return table;
}

std::string spans_text(const raster::ScanlineStep& line) {
  std::string text;
  for (const raster::Span& span : line.spans)
    append_word(text, std::to_string(span.x_begin) + ".." + std::to_string(span.x_end - 1));
  return text.empty() ? "-" : text;
}

// Per scanline: crossings with the winding after each, and both rules' spans.
Table scanline_table(const raster::PolygonFillTrace& even_odd,
                     const raster::PolygonFillTrace& non_zero) {
  Table table;
  table.headers = {"y", "crossings x (winding after)", "even-odd spans", "non-zero spans"};
  for (size_t i = even_odd.scanlines.size(); i-- > 0;) {  // top row first, as drawn
    const raster::ScanlineStep& line = even_odd.scanlines[i];
    std::string crossings;
    for (const raster::Crossing& c : line.crossings)
      append_word(crossings, format_number(c.x, 1) + "(" + std::to_string(c.winding_after) + ")");
    const raster::ScanlineStep* other = nullptr;
    for (const raster::ScanlineStep& candidate : non_zero.scanlines)
      if (candidate.y == line.y) other = &candidate;
    table.rows.push_back(
        {std::to_string(line.y), crossings, spans_text(line), other ? spans_text(*other) : "-"});
    bool differs = other && spans_text(line) != spans_text(*other);
    table.row_colors.push_back(differs ? colors::kPurple : colors::kInk);
  }
  return table;
}

Result<ImageRgba8> draw_scan_conversion(const ScanArgs& args) {
  if (args.polygon.size() < 6 || args.polygon.size() % 2 != 0)
    return Error{"--polygon needs at least three x,y pairs"};
  std::vector<Vec2> polygon;
  for (size_t i = 0; i + 1 < args.polygon.size(); i += 2) {
    Vec2 p{args.polygon[i], args.polygon[i + 1]};
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::fabs(p.x) > 1e4f ||
        std::fabs(p.y) > 1e4f)
      return Error{"--polygon values must be finite numbers within +-1e4"};
    polygon.push_back(p);
  }
  raster::PixelRect rect = grid_rect(polygon);
  if (rect.x_end - rect.x_begin > kMaxGrid || rect.y_end - rect.y_begin > kMaxGrid)
    return Error{"the diagram shows polygons up to " + std::to_string(kMaxGrid - 2) +
                 " pixels across"};
  std::vector<raster::Contour> contours = {polygon};
  raster::PolygonFillTrace even_odd =
      raster::trace_polygon_fill(contours, raster::FillRule::kEvenOdd, rect);
  raster::PolygonFillTrace non_zero =
      raster::trace_polygon_fill(contours, raster::FillRule::kNonZero, rect);

  GridView grid;
  grid.columns = rect.x_end - rect.x_begin;
  grid.rows = rect.y_end - rect.y_begin;
  grid.first_x = rect.x_begin;
  grid.first_y = rect.y_begin;
  grid.cell = std::clamp(400 / std::max(grid.columns, grid.rows), 8, 24);
  Table edges = edge_table(even_odd, polygon.size());
  Table lines = scanline_table(even_odd, non_zero);
  TableSize edges_size = measure_table(edges), lines_size = measure_table(lines);

  int grids_width = 2 * grid.width() + 3 * kPageMargin + 24;
  int width =
      std::max(grids_width + edges_size.width + kPageMargin, lines_size.width + 2 * kPageMargin);
  width = std::max(width, 900);
  int body_top = 100;
  int grids_bottom = body_top + 24 + grid.height() + 30;
  int height = std::max(grids_bottom, body_top + 24 + edges_size.height) + 40 + lines_size.height +
               kPageMargin;
  Canvas canvas(width, height, colors::kWhite);
  draw_title(canvas, "Polygon scan conversion: edge table and active edge table",
             "Edges enter the AET at their bucket scanline. At each pixel-centre line y + 0.5 the "
             "crossings (red) are sorted by x;\nspans lie between them where the rule says inside: "
             "even-odd = odd crossing count, non-zero = winding sum not 0.");
  grid.left = kPageMargin + 20;
  grid.top = body_top + 24;
  canvas.text(grid.left, body_top, "even-odd rule", colors::kInk, 2);
  draw_fill(canvas, grid, polygon, even_odd, colors::kLightBlue);
  GridView right = grid;
  right.left = grid.left + grid.width() + kPageMargin + 20;
  canvas.text(right.left, body_top, "non-zero winding rule", colors::kInk, 2);
  draw_fill(canvas, right, polygon, non_zero, colors::kLightGreen);

  int table_x = right.left + right.width() + kPageMargin;
  canvas.text(table_x, body_top, "edge table (ET)", colors::kInk, 2);
  draw_table(canvas, table_x, body_top + 24, edges);
  int lines_y = std::max(grids_bottom, body_top + 24 + edges_size.height + 10);
  canvas.text(kPageMargin, lines_y, "scanlines (purple: the rules differ)", colors::kInk, 2);
  draw_table(canvas, kPageMargin, lines_y + 24, lines);
  return canvas.take_image();
}

}  // namespace

DrawPage declare_scan_conversion(CLI::App& command) {
  auto args = std::make_shared<ScanArgs>();
  command.add_option("--polygon", args->polygon, "polygon vertices X,Y,X,Y,... (at least 3)")
      ->delimiter(',')
      ->check(cli::number_in(-1e4, 1e4))
      ->capture_default_str();
  return [args] { return draw_scan_conversion(*args); };
}

}  // namespace candela::explain
