#include "explain/layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "explain/font.hpp"

namespace candela::explain {
namespace {

constexpr int kCellPadding = 4;

int visible_rows(const Table& table, int max_rows) {
  int rows = static_cast<int>(table.rows.size());
  return rows > max_rows ? max_rows + 1 : rows;  // + the "... more" row
}

std::vector<int> column_widths(const Table& table, int scale) {
  std::vector<int> widths(table.headers.size(), 0);
  auto widen = [&](size_t column, const std::string& text) {
    if (column >= widths.size()) widths.resize(column + 1, 0);
    widths[column] = std::max(widths[column], Canvas::text_width(text, scale));
  };
  for (size_t c = 0; c < table.headers.size(); ++c) widen(c, table.headers[c]);
  for (const auto& row : table.rows)
    for (size_t c = 0; c < row.size(); ++c) widen(c, row[c]);
  return widths;
}

}  // namespace

int draw_title(Canvas& canvas, std::string_view title, std::string_view subtitle) {
  int y = kPageMargin - 8;
  canvas.text(kPageMargin, y, title, colors::kInk, 3);
  y += Canvas::text_height(title, 3) + 8;
  if (!subtitle.empty()) {
    canvas.text(kPageMargin, y, subtitle, colors::kMuted, 1);
    y += Canvas::text_height(subtitle, 1) + 8;
  }
  canvas.fill_rect(kPageMargin, y, canvas.width() - 2 * kPageMargin, 1, colors::kGridLine);
  return y + 10;
}

int draw_panel(Canvas& canvas, int x, int y, int width, int height, std::string_view caption) {
  canvas.fill_rect(x, y, width, height, colors::kPanel);
  canvas.stroke_rect(x, y, width, height, colors::kGridLine);
  if (caption.empty()) return y + 8;
  canvas.text(x + 8, y + 7, caption, colors::kInk, 1);
  return y + 8 + Canvas::text_height(caption, 1) + 6;
}

TableSize measure_table(const Table& table, int scale, int max_rows) {
  std::vector<int> widths = column_widths(table, scale);
  int width = 0;
  for (int w : widths) width += w + 2 * kCellPadding * scale;
  int row_height = (kLineHeight + 2) * scale;
  return {width, row_height * (1 + visible_rows(table, max_rows))};
}

TableSize draw_table(Canvas& canvas, int x, int y, const Table& table, int scale, int max_rows) {
  std::vector<int> widths = column_widths(table, scale);
  TableSize size = measure_table(table, scale, max_rows);
  int row_height = (kLineHeight + 2) * scale;
  int pad = kCellPadding * scale;
  canvas.fill_rect(x, y, size.width, row_height, colors::kGridLine);
  auto draw_row = [&](int row_y, const std::vector<std::string>& cells, Rgba8 ink) {
    int cell_x = x;
    for (size_t c = 0; c < widths.size(); ++c) {
      if (c < cells.size())
        canvas.text(cell_x + pad + widths[c], row_y + 2 * scale, cells[c], ink, scale,
                    Align::kRight);
      cell_x += widths[c] + 2 * pad;
    }
  };
  draw_row(y, table.headers, colors::kInk);
  int shown = std::min(static_cast<int>(table.rows.size()), max_rows);
  for (int r = 0; r < shown; ++r) {
    int row_y = y + row_height * (r + 1);
    if (r % 2 == 1) canvas.fill_rect(x, row_y, size.width, row_height, colors::kPanel);
    Rgba8 ink = static_cast<size_t>(r) < table.row_colors.size()
                    ? table.row_colors[static_cast<size_t>(r)]
                    : colors::kInk;
    draw_row(row_y, table.rows[static_cast<size_t>(r)], ink);
  }
  if (static_cast<int>(table.rows.size()) > max_rows)
    canvas.text(
        x + pad, y + row_height * (shown + 1) + 2 * scale,
        "... " + std::to_string(table.rows.size() - static_cast<size_t>(max_rows)) + " more",
        colors::kMuted, scale);
  canvas.stroke_rect(x, y, size.width, size.height, colors::kGridLine);
  return size;
}

void draw_label(Canvas& canvas, int x, int y, std::string_view text, Rgba8 ink, Rgba8 background,
                Align align) {
  int width = Canvas::text_width(text, 1), height = Canvas::text_height(text, 1);
  int left = align == Align::kLeft ? x : align == Align::kCenter ? x - width / 2 : x - width;
  canvas.fill_rect(left - 2, y - 2, width + 4, height + 3, background);
  canvas.text(x, y, text, ink, 1, align);
}

int draw_legend(Canvas& canvas, int x, int y, const std::vector<LegendEntry>& entries) {
  int start = x;
  for (const LegendEntry& entry : entries) {
    canvas.fill_rect(x, y, 10, 10, entry.color);
    canvas.stroke_rect(x, y, 10, 10, colors::kMuted);
    x += 14;
    x += canvas.text(x, y + 1, entry.label, colors::kInk, 1) + 16;
  }
  return x - start;
}

std::string format_number(double value, int decimals) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", std::clamp(decimals, 0, 9), value);
  std::string text = buffer;
  if (text.find('.') != std::string::npos) {
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
  }
  if (text == "-0") text = "0";
  return text;
}

}  // namespace candela::explain
