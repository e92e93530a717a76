// Triangle traversal: the second half of Candela's one triangle rasterizer.
//
// Consumes a TriangleSetup (triangle_setup.hpp). Produces (a) the 64×64 tiles
// its bounding box overlaps, for binning, and (b) the covered pixels of the
// triangle restricted to one tile, handed to a visitor that is a template
// parameter (inlined: no std::function, no allocation, no virtual call).
//
// Algorithm: Pineda's edge functions (SIGGRAPH 1988) evaluated exactly in
// int64_t, stepped incrementally, with the hierarchical trivial accept /
// reject of McCool, Wales & Moule, "Incremental and Hierarchical Hilbert Order
// Edge Equation Polygon Rasterization" (Graphics Hardware 2001), as llvmpipe
// does (lp_rast_tri.c): the tile's part of the bounding box is tested against
// each edge at its extreme corners, then each 8×8 block is; blocks entirely
// inside all three edges are accepted without testing pixels, blocks outside
// any edge are skipped, and only blocks an edge crosses test their pixels.
// Narrow triangles (box <= kNarrowTriangleExtent pixels) step in int32_t,
// four pixels per SSE2 operation, and their spans skip the block level: their
// box is only a few blocks wide, so testing rows directly is cheaper.
//
// Three visitor shapes, from the most to the least specialisable:
//   block:  visitor(const CoverageBlock&)        8×8 block + 64-bit mask
//   span:   visitor(int y, int x_begin, int x_end)  covered run [x_begin, x_end) of row y
//   pixel:  visitor(int x, int y)
// Spans and pixels come in increasing y, then increasing x, within a tile; a
// span never crosses a tile boundary. Every covered pixel is reported exactly
// once and every reported pixel lies inside setup.bounds.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "raster/triangle_setup.hpp"

namespace candela::raster {

// Tile (x, y) covers pixels [64x, 64x + 64) × [64y, 64y + 64).
struct TileCoord {
  int x = 0, y = 0;
  friend constexpr bool operator==(TileCoord, TileCoord) = default;
};

// Half-open range of tiles [x0, x1) × [y0, y1).
struct TileRange {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  constexpr bool empty() const { return x0 >= x1 || y0 >= y1; }
  constexpr int count() const { return empty() ? 0 : (x1 - x0) * (y1 - y0); }
};

constexpr PixelRect tile_pixels(TileCoord tile) {
  return {tile.x * kTileSize, tile.y * kTileSize, (tile.x + 1) * kTileSize,
          (tile.y + 1) * kTileSize};
}

// The tiles setup.bounds overlaps (arithmetic shifts floor negative pixels).
constexpr TileRange tiles_overlapped(const TriangleSetup& setup) {
  return {setup.bounds.x_begin >> kTileSizeLog2, setup.bounds.y_begin >> kTileSizeLog2,
          ((setup.bounds.x_end - 1) >> kTileSizeLog2) + 1,
          ((setup.bounds.y_end - 1) >> kTileSizeLog2) + 1};
}

// The part of setup.bounds inside `tile`; empty for any tile outside
// tiles_overlapped(setup), including absurd coordinates (no overflow).
constexpr PixelRect tile_region(const TriangleSetup& setup, TileCoord tile) {
  const TileRange range = tiles_overlapped(setup);
  if (tile.x < range.x0 || tile.x >= range.x1 || tile.y < range.y0 || tile.y >= range.y1) return {};
  return intersect(setup.bounds, tile_pixels(tile));
}

template <class TileVisitor>  // void(TileCoord)
void for_each_tile(const TriangleSetup& setup, TileVisitor&& visitor) {
  const TileRange range = tiles_overlapped(setup);
  for (int ty = range.y0; ty < range.y1; ++ty)
    for (int tx = range.x0; tx < range.x1; ++tx) visitor(TileCoord{tx, ty});
}

// An 8×8 block with at least one covered pixel. Bit 8·r + c of `mask` is
// pixel (x + c, y + r). `trivially_accepted` says the block lies inside all
// three edges (the mask then only reflects clipping to setup.bounds).
struct CoverageBlock {
  int x = 0, y = 0;
  uint64_t mask = 0;
  bool trivially_accepted = false;
};

// How a region (a tile's part of the bounding box, or an 8×8 block) lies
// against the triangle by the corner test: outside some edge, inside all
// three, or crossed by an edge (its pixels are then tested one by one).
enum class RegionTest : uint8_t { kOutside, kPartial, kInside };

// Observer of traversal decisions, for `candela explain` (see
// triangle_trace.hpp): region_tested(rect, result) is called for the tile's
// region, then for each block of it that is tested. The default does
// nothing and compiles away.
struct NoTraversalObserver {
  constexpr void region_tested(PixelRect, RegionTest) const {}
};

namespace detail {

// Mask of the pixels of the block at (bx, by) that lie inside `rect`.
constexpr uint64_t block_rect_mask(PixelRect rect, int bx, int by) {
  const int c0 = std::clamp(rect.x_begin - bx, 0, kBlockSize),
            c1 = std::clamp(rect.x_end - bx, 0, kBlockSize);
  const int r0 = std::clamp(rect.y_begin - by, 0, kBlockSize),
            r1 = std::clamp(rect.y_end - by, 0, kBlockSize);
  const uint64_t row_bits = ((1u << c1) - 1u) & ~((1u << c0) - 1u);
  const uint64_t rows = (r1 == kBlockSize ? ~uint64_t{0} : (uint64_t{1} << (8 * r1)) - 1) &
                        ~((uint64_t{1} << (8 * r0)) - 1);
  return (row_bits * 0x0101010101010101ull) & rows;
}

// Biased edge values at one pixel centre and their per-pixel steps: a pixel
// is covered when all three values are >= 0.
struct EdgeValues {
  std::array<int64_t, 3> value;
  std::array<int64_t, 3> step_x;
  std::array<int64_t, 3> step_y;

  static EdgeValues at(const TriangleSetup& setup, int px, int py) {
    EdgeValues v;
    for (int i = 0; i < 3; ++i) {
      v.value[i] = setup.edges[i].at_pixel_centre(px, py) + setup.edges[i].bias;
      v.step_x[i] = setup.edges[i].step_x();
      v.step_y[i] = setup.edges[i].step_y();
    }
    return v;
  }
  int64_t value_at_offset(int i, int dx, int dy) const {
    return value[i] + dx * step_x[i] + dy * step_y[i];
  }
};

// Tests the width × height pixel centres whose lowest corner has the edge
// values `corner` against the three edges by their extreme corners.
inline RegionTest test_region(const EdgeValues& edges, const std::array<int64_t, 3>& corner,
                              int width, int height) {
  bool inside = true;
  for (int i = 0; i < 3; ++i) {
    const int64_t dx = (width - 1) * edges.step_x[i], dy = (height - 1) * edges.step_y[i];
    const int64_t low = corner[i] + std::min<int64_t>(dx, 0) + std::min<int64_t>(dy, 0);
    const int64_t high = corner[i] + std::max<int64_t>(dx, 0) + std::max<int64_t>(dy, 0);
    if (high < 0) return RegionTest::kOutside;
    inside = inside && low >= 0;
  }
  return inside ? RegionTest::kInside : RegionTest::kPartial;
}

// Per-pixel coverage of the block whose lowest pixel has edge values `corner`,
// restricted to the pixels set in `allowed`: incremental stepping, the sign
// bits of the three values OR-ed so one test decides.
inline uint64_t partial_block_mask(const EdgeValues& edges, const std::array<int64_t, 3>& corner,
                                   uint64_t allowed) {
  uint64_t mask = 0;
  std::array<int64_t, 3> row = corner;
  for (int r = 0; r < kBlockSize; ++r) {
    if ((allowed >> (8 * r)) & 0xff) {
      int64_t e0 = row[0], e1 = row[1], e2 = row[2];
      uint64_t bits = 0;
      for (int c = 0; c < kBlockSize; ++c) {
        bits |= (~static_cast<uint64_t>(e0 | e1 | e2) >> 63) << c;
        e0 += edges.step_x[0];
        e1 += edges.step_x[1];
        e2 += edges.step_x[2];
      }
      mask |= bits << (8 * r);
    }
    for (int i = 0; i < 3; ++i) row[i] += edges.step_y[i];
  }
  return mask & allowed;
}

// The same for narrow triangles (TriangleSetup::narrow): every value met in
// the block fits int32_t, so four columns step at once in an SSE2 register
// (part of x86-64's baseline) and the sign bits come out with one movemask.
inline uint64_t partial_block_mask_narrow(const EdgeValues& edges,
                                          const std::array<int64_t, 3>& corner, uint64_t allowed) {
#if defined(__SSE2__)
  __m128i left[3], right[3], step_y[3];
  for (int i = 0; i < 3; ++i) {
    const auto sx = static_cast<int32_t>(edges.step_x[i]);
    const auto base = static_cast<int32_t>(corner[i]);
    left[i] = _mm_add_epi32(_mm_set1_epi32(base), _mm_setr_epi32(0, sx, 2 * sx, 3 * sx));
    right[i] = _mm_add_epi32(left[i], _mm_set1_epi32(4 * sx));
    step_y[i] = _mm_set1_epi32(static_cast<int32_t>(edges.step_y[i]));
  }
  // Only the rows `allowed` spans (small triangles use few of the 8).
  const int row_begin = std::countr_zero(allowed) / 8, row_end = 8 - std::countl_zero(allowed) / 8;
  for (int i = 0; i < 3; ++i) {
    const __m128i skip = _mm_set1_epi32(static_cast<int32_t>(edges.step_y[i]) * row_begin);
    left[i] = _mm_add_epi32(left[i], skip);
    right[i] = _mm_add_epi32(right[i], skip);
  }
  uint64_t outside = 0;  // bit set: some edge value negative
  for (int r = row_begin; r < row_end; ++r) {
    const __m128i l = _mm_or_si128(_mm_or_si128(left[0], left[1]), left[2]);
    const __m128i h = _mm_or_si128(_mm_or_si128(right[0], right[1]), right[2]);
    const int bits =
        _mm_movemask_ps(_mm_castsi128_ps(l)) | (_mm_movemask_ps(_mm_castsi128_ps(h)) << 4);
    outside |= static_cast<uint64_t>(bits) << (8 * r);
    for (int i = 0; i < 3; ++i) {
      left[i] = _mm_add_epi32(left[i], step_y[i]);
      right[i] = _mm_add_epi32(right[i], step_y[i]);
    }
  }
  return ~outside & allowed;
#else
  return partial_block_mask(edges, corner, allowed);
#endif
}

#if defined(__SSE2__)
// Spans of a narrow triangle within `region` (a part of its bounding box at
// most 64 pixels wide), row by row, with no block hierarchy: a small
// triangle's box is only a few blocks, so testing each row's pixels four at
// a time in int32_t beats classifying blocks. Each row is one run because the
// covered set is an intersection of half-planes, hence convex.
template <class SpanVisitor>
void narrow_region_spans(const TriangleSetup& setup, PixelRect region, SpanVisitor& visitor) {
  const EdgeValues edges = EdgeValues::at(setup, region.x_begin, region.y_begin);
  const int width = region.x_end - region.x_begin;  // 1..64
  const uint64_t in_region = width == 64 ? ~uint64_t{0} : (uint64_t{1} << width) - 1;
  __m128i row_start[3], chunk_step[3], row_step[3];
  for (int i = 0; i < 3; ++i) {
    const auto sx = static_cast<int32_t>(edges.step_x[i]);
    row_start[i] = _mm_add_epi32(_mm_set1_epi32(static_cast<int32_t>(edges.value[i])),
                                 _mm_setr_epi32(0, sx, 2 * sx, 3 * sx));
    chunk_step[i] = _mm_set1_epi32(4 * sx);
    row_step[i] = _mm_set1_epi32(static_cast<int32_t>(edges.step_y[i]));
  }
  for (int y = region.y_begin; y < region.y_end; ++y) {
    uint64_t outside = 0;
    __m128i e0 = row_start[0], e1 = row_start[1], e2 = row_start[2];
    for (int x = 0; x < width; x += 4) {
      const __m128i any = _mm_or_si128(_mm_or_si128(e0, e1), e2);
      outside |= static_cast<uint64_t>(_mm_movemask_ps(_mm_castsi128_ps(any))) << x;
      e0 = _mm_add_epi32(e0, chunk_step[0]);
      e1 = _mm_add_epi32(e1, chunk_step[1]);
      e2 = _mm_add_epi32(e2, chunk_step[2]);
    }
    const uint64_t inside = ~outside & in_region;
    if (inside != 0)
      visitor(y, region.x_begin + std::countr_zero(inside),
              region.x_begin + 64 - std::countl_zero(inside));
    for (int i = 0; i < 3; ++i) row_start[i] = _mm_add_epi32(row_start[i], row_step[i]);
  }
}
#endif

}  // namespace detail

// The corner test of the triangle against its part of `tile`, for binning:
// kOutside tiles can be dropped (long thin triangles cross many of their
// box's tiles without covering them); kInside tiles are covered wholly
// within setup.bounds, so a pipeline can shade them without coverage tests.
inline RegionTest test_tile(const TriangleSetup& setup, TileCoord tile) {
  const PixelRect region = tile_region(setup, tile);
  if (region.empty()) return RegionTest::kOutside;
  const detail::EdgeValues edges = detail::EdgeValues::at(setup, region.x_begin, region.y_begin);
  return detail::test_region(edges, edges.value, region.x_end - region.x_begin,
                             region.y_end - region.y_begin);
}

// Reports the covered 8×8 blocks of the triangle inside `tile`, bottom block
// row first, left to right. Nothing is reported for a tile outside the box.
template <class BlockVisitor, class Observer = NoTraversalObserver>  // void(const CoverageBlock&)
void rasterize_tile_blocks(const TriangleSetup& setup, TileCoord tile, BlockVisitor&& visitor,
                           Observer&& observer = {}) {
  const PixelRect region = tile_region(setup, tile);
  if (region.empty()) return;
  const int bx0 = region.x_begin & ~(kBlockSize - 1), by0 = region.y_begin & ~(kBlockSize - 1);
  const detail::EdgeValues edges = detail::EdgeValues::at(setup, bx0, by0);
  const std::array<int64_t, 3> region_corner = {
      edges.value_at_offset(0, region.x_begin - bx0, region.y_begin - by0),
      edges.value_at_offset(1, region.x_begin - bx0, region.y_begin - by0),
      edges.value_at_offset(2, region.x_begin - bx0, region.y_begin - by0)};
  const RegionTest tile_test = detail::test_region(
      edges, region_corner, region.x_end - region.x_begin, region.y_end - region.y_begin);
  observer.region_tested(region, tile_test);
  if (tile_test == RegionTest::kOutside) return;

  std::array<int64_t, 3> block_row = edges.value;
  const int64_t block_step = kBlockSize;
  for (int by = by0; by < region.y_end; by += kBlockSize) {
    std::array<int64_t, 3> block = block_row;
    for (int bx = bx0; bx < region.x_end; bx += kBlockSize) {
      const uint64_t allowed = detail::block_rect_mask(region, bx, by);
      const RegionTest test = tile_test == RegionTest::kInside
                                  ? RegionTest::kInside
                                  : detail::test_region(edges, block, kBlockSize, kBlockSize);
      observer.region_tested(intersect(region, {bx, by, bx + kBlockSize, by + kBlockSize}), test);
      if (test == RegionTest::kInside) {
        visitor(CoverageBlock{bx, by, allowed, true});
      } else if (test == RegionTest::kPartial) {
        const uint64_t mask = setup.narrow
                                  ? detail::partial_block_mask_narrow(edges, block, allowed)
                                  : detail::partial_block_mask(edges, block, allowed);
        if (mask != 0) visitor(CoverageBlock{bx, by, mask, false});
      }
      for (int i = 0; i < 3; ++i) block[i] += block_step * edges.step_x[i];
    }
    for (int i = 0; i < 3; ++i) block_row[i] += block_step * edges.step_y[i];
  }
}

// Reports covered runs of pixels row by row within `tile`.
template <class SpanVisitor>  // void(int y, int x_begin, int x_end)
void rasterize_tile_spans(const TriangleSetup& setup, TileCoord tile, SpanVisitor&& visitor) {
  const PixelRect region = tile_region(setup, tile);
  if (region.empty()) return;  // also keeps tile.x · 64 below from overflowing
#if defined(__SSE2__)
  if (setup.narrow) {
    detail::narrow_region_spans(setup, region, visitor);
    return;
  }
#endif
  // Gather one block row (up to 8 blocks = 64 pixels per pixel row) into
  // 64-bit row masks, then emit each row's runs. A triangle is convex, so a
  // row holds one run; the loop stays correct for any mask anyway.
  std::array<uint64_t, kBlockSize> rows{};
  int row_y = 0;
  bool pending = false;
  const int tile_x = tile.x * kTileSize;
  auto flush = [&] {
    for (int r = 0; r < kBlockSize; ++r) {
      uint64_t bits = rows[r];
      while (bits != 0) {
        const int begin = std::countr_zero(bits);
        const int length = std::countr_one(bits >> begin);
        visitor(row_y + r, tile_x + begin, tile_x + begin + length);
        bits = length + begin >= 64 ? 0 : bits & ~(((uint64_t{1} << length) - 1) << begin);
      }
      rows[r] = 0;
    }
  };
  rasterize_tile_blocks(setup, tile, [&](const CoverageBlock& block) {
    if (pending && block.y != row_y) flush();
    row_y = block.y;
    pending = true;
    const int shift = block.x - tile_x;
    for (int r = 0; r < kBlockSize; ++r) rows[r] |= ((block.mask >> (8 * r)) & 0xff) << shift;
  });
  if (pending) flush();
}

// Reports each covered pixel of the triangle within `tile`.
template <class PixelVisitor>  // void(int x, int y)
void rasterize_tile_pixels(const TriangleSetup& setup, TileCoord tile, PixelVisitor&& visitor) {
  rasterize_tile_spans(setup, tile, [&](int y, int x_begin, int x_end) {
    for (int x = x_begin; x < x_end; ++x) visitor(x, y);
  });
}

// The whole triangle, tile after tile (bottom row of tiles first): for
// callers that do not bin (the hemicube, tests, explain diagrams).
template <class BlockVisitor>
void rasterize_triangle_blocks(const TriangleSetup& setup, BlockVisitor&& visitor) {
  for_each_tile(setup, [&](TileCoord tile) { rasterize_tile_blocks(setup, tile, visitor); });
}
template <class SpanVisitor>
void rasterize_triangle_spans(const TriangleSetup& setup, SpanVisitor&& visitor) {
  for_each_tile(setup, [&](TileCoord tile) { rasterize_tile_spans(setup, tile, visitor); });
}
template <class PixelVisitor>
void rasterize_triangle_pixels(const TriangleSetup& setup, PixelVisitor&& visitor) {
  for_each_tile(setup, [&](TileCoord tile) { rasterize_tile_pixels(setup, tile, visitor); });
}

}  // namespace candela::raster
