#include "raster/polygon_fill.hpp"

#include <algorithm>
#include <cmath>

namespace candela::raster {
namespace {

// A double (possibly huge) clamped to [low, high] before it becomes an int,
// so no out-of-range conversion can happen.
int clamp_to_int(double value, int low, int high) {
  if (!(value > low)) return low;  // also catches NaN
  if (value >= high) return high;
  return static_cast<int>(value);
}

// First scanline whose centre y + 0.5 is >= y: the bottom-inclusive rule.
int row_at_or_above(double y, PixelRect rect) {
  return clamp_to_int(std::ceil(y - 0.5), rect.y_begin, rect.y_end);
}

// First pixel whose centre x + 0.5 is >= x: the left-inclusive rule.
int column_at_or_right_of(double x, PixelRect rect) {
  return clamp_to_int(std::ceil(x - 0.5), rect.x_begin, rect.x_end);
}

bool all_finite(std::span<const Vec2> contour) {
  return std::all_of(contour.begin(), contour.end(),
                     [](Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); });
}

}  // namespace

PolygonScanner::PolygonScanner(std::span<const Contour> contours, FillRule rule, PixelRect rect)
    : rule_(rule), rect_(rect) {
  for (const Contour& contour : contours) {
    if (!all_finite(contour)) {
      rejection_ = FillRejection::kNonFiniteVertex;
      return;
    }
  }
  if (rect.empty()) return;
  for (size_t i = 0; i < contours.size(); ++i) build_edges(contours[i], static_cast<int>(i));
  finish_edge_table();
}

PolygonScanner::PolygonScanner(std::span<const Vec2> contour, FillRule rule, PixelRect rect)
    : rule_(rule), rect_(rect) {
  if (!all_finite(contour)) {
    rejection_ = FillRejection::kNonFiniteVertex;
    return;
  }
  if (rect.empty()) return;
  build_edges(contour, 0);
  finish_edge_table();
}

void PolygonScanner::build_edges(std::span<const Vec2> contour, int contour_index) {
  const size_t count = contour.size();
  if (count < 2) return;
  for (size_t i = 0; i < count; ++i) {
    const Vec2 from = contour[i];
    const Vec2 to = contour[(i + 1) % count];
    if (from.y == to.y) continue;  // horizontal: meets no scanline centre line
    const bool downward = from.y > to.y;
    const Vec2 low = downward ? to : from;
    const Vec2 high = downward ? from : to;
    ScanEdge edge;
    edge.contour = contour_index;
    edge.vertex = static_cast<int>(i);
    edge.y_min = low.y;
    edge.y_max = high.y;
    edge.x_at_y_min = low.x;
    edge.dx = static_cast<double>(high.x) - static_cast<double>(low.x);
    edge.dy = static_cast<double>(high.y) - static_cast<double>(low.y);
    edge.inverse_slope = edge.dx / edge.dy;
    edge.winding = downward ? 1 : -1;
    edge.first_row = row_at_or_above(edge.y_min, rect_);
    edge.end_row = row_at_or_above(edge.y_max, rect_);
    if (edge.first_row < edge.end_row) edges_.push_back(edge);
  }
}

void PolygonScanner::finish_edge_table() {
  std::stable_sort(edges_.begin(), edges_.end(),
                   [](const ScanEdge& a, const ScanEdge& b) { return a.first_row < b.first_row; });
  active_.reserve(edges_.size());
  crossings_.reserve(edges_.size());
  spans_.reserve(edges_.size() / 2 + 1);
}

bool PolygonScanner::next_scanline() {
  if (!started_) {
    started_ = true;
    if (edges_.empty()) return false;
    y_ = edges_.front().first_row;
  } else {
    ++y_;  // y_ < rect_.y_end here, so this cannot overflow
  }
  for (;;) {
    update_active_edges();
    if (!active_.empty()) break;
    if (next_edge_ == edges_.size()) return false;
    y_ = edges_[next_edge_].first_row;  // skip rows the polygon does not touch
  }
  compute_crossings();
  compute_spans();
  return true;
}

void PolygonScanner::update_active_edges() {
  std::erase_if(active_, [this](int e) { return edges_[static_cast<size_t>(e)].end_row <= y_; });
  while (next_edge_ < edges_.size() && edges_[next_edge_].first_row <= y_) {
    if (edges_[next_edge_].end_row > y_) active_.push_back(static_cast<int>(next_edge_));
    ++next_edge_;
  }
}

void PolygonScanner::compute_crossings() {
  const double centre_y = y_ + 0.5;
  crossings_.clear();
  for (int e : active_) {
    const ScanEdge& edge = edges_[static_cast<size_t>(e)];
    double x = edge.x_at_y_min + ((centre_y - edge.y_min) * edge.dx) / edge.dy;
    // Keep rounding from pushing x beyond the edge's own x-range.
    const double x_other = edge.x_at_y_min + edge.dx;
    x = std::clamp(x, std::min(edge.x_at_y_min, x_other), std::max(edge.x_at_y_min, x_other));
    crossings_.push_back({e, x, edge.winding, 0, false});
  }
  // Insertion sort: the AET is nearly sorted from the previous scanline
  // (Foley §3.6); crossings of self-intersecting edges swap places.
  for (size_t i = 1; i < crossings_.size(); ++i) {
    const Crossing moving = crossings_[i];
    size_t j = i;
    for (; j > 0; --j) {
      const Crossing& prev = crossings_[j - 1];
      if (prev.x < moving.x || (prev.x == moving.x && prev.edge < moving.edge)) break;
      crossings_[j] = prev;
    }
    crossings_[j] = moving;
  }
  int winding = 0;
  for (size_t i = 0; i < crossings_.size(); ++i) {
    Crossing& crossing = crossings_[i];
    active_[i] = crossing.edge;
    winding += crossing.winding;
    crossing.winding_after = winding;
    crossing.inside_after = rule_ == FillRule::kEvenOdd ? (i % 2 == 0) : winding != 0;
  }
}

void PolygonScanner::compute_spans() {
  spans_.clear();
  bool inside = false;
  int begin = 0;
  auto emit = [this](int x_begin, int x_end) {
    if (x_end <= x_begin) return;
    if (!spans_.empty() && spans_.back().x_end >= x_begin) {
      spans_.back().x_end = std::max(spans_.back().x_end, x_end);
    } else {
      spans_.push_back({y_, x_begin, x_end});
    }
  };
  for (const Crossing& crossing : crossings_) {
    if (!inside && crossing.inside_after) begin = column_at_or_right_of(crossing.x, rect_);
    if (inside && !crossing.inside_after) emit(begin, column_at_or_right_of(crossing.x, rect_));
    inside = crossing.inside_after;
  }
  // Closed contours always end a row outside; this only guards the invariant.
  if (inside) emit(begin, rect_.x_end);
}

std::vector<Span> polygon_spans(std::span<const Contour> contours, FillRule rule, PixelRect rect) {
  std::vector<Span> spans;
  fill_polygon(contours, rule, rect, [&spans](int y, int x_begin, int x_end) {
    spans.push_back({y, x_begin, x_end});
  });
  return spans;
}

PolygonFillTrace trace_polygon_fill(std::span<const Contour> contours, FillRule rule,
                                    PixelRect rect) {
  PolygonScanner scanner(contours, rule, rect);
  PolygonFillTrace trace;
  trace.rule = rule;
  trace.rect = rect;
  trace.rejection = scanner.rejection();
  trace.edge_table.assign(scanner.edge_table().begin(), scanner.edge_table().end());
  while (scanner.next_scanline()) {
    ScanlineStep step;
    step.y = scanner.y();
    step.active_edges.assign(scanner.active_edges().begin(), scanner.active_edges().end());
    step.crossings.assign(scanner.crossings().begin(), scanner.crossings().end());
    step.spans.assign(scanner.spans().begin(), scanner.spans().end());
    trace.scanlines.push_back(std::move(step));
  }
  return trace;
}

std::string to_string(FillRule rule) {
  return rule == FillRule::kEvenOdd ? "even-odd" : "non-zero";
}

}  // namespace candela::raster
