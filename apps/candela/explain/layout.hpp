// Page furniture shared by the explain pages: the title block, captioned
// panels, tables of numbers, legends and number formatting. Consumes a
// Canvas and plain strings; produces pixels on the canvas.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "explain/canvas.hpp"

namespace candela::explain {

inline constexpr int kPageMargin = 24;

// Title (scale 3) and a one-line subtitle below it; returns the y just below.
int draw_title(Canvas& canvas, std::string_view title, std::string_view subtitle);

// A light panel with a caption in its top-left corner; returns the y where
// the panel's content starts (below the caption).
int draw_panel(Canvas& canvas, int x, int y, int width, int height, std::string_view caption);

struct Table {
  std::vector<std::string> headers;
  std::vector<std::vector<std::string>> rows;
  std::vector<Rgba8> row_colors;  // optional: ink per row (default kInk)
};

struct TableSize {
  int width = 0, height = 0;
};

// Column widths fit their widest cell; the header row is bold-ish (muted
// background). At most `max_rows` rows are drawn, then a "... N more" row.
TableSize measure_table(const Table& table, int scale = 1, int max_rows = 1 << 20);
TableSize draw_table(Canvas& canvas, int x, int y, const Table& table, int scale = 1,
                     int max_rows = 1 << 20);

// Text on a filled box (for labels over busy diagrams); align as Canvas::text.
void draw_label(Canvas& canvas, int x, int y, std::string_view text, Rgba8 ink, Rgba8 background,
                Align align = Align::kLeft);

struct LegendEntry {
  Rgba8 color;
  std::string label;
};
// Colour swatches with labels in one row; returns the width used.
int draw_legend(Canvas& canvas, int x, int y, const std::vector<LegendEntry>& entries);

// Fixed-point text for diagrams: "1.25", "-0.5", "inf", "nan"; trailing
// zeros trimmed so labels stay short.
std::string format_number(double value, int decimals = 2);

}  // namespace candela::explain
