// Triangle rasterizer throughput (raster/triangle*.hpp): many small triangles
// (10–50 px², setup-bound: triangles/s) and large ones (half a 1024×1024
// target, traversal-bound: pixels/s), each with a visitor that writes a
// colour into a 1024×1024 buffer so the work cannot be optimised away.
//   build/bench/triangle_bench --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "json_lines.hpp"
#include "raster/triangle.hpp"

namespace {

using namespace candela;
using namespace candela::raster;

constexpr int kTarget = 1024;
constexpr PixelRect kViewport{0, 0, kTarget, kTarget};
constexpr uint32_t kColour = 0xff336699u;

struct Tri {
  Vec2 a, b, c;
};

// Random triangles of area in [10, 50] pixels² anywhere in the target.
std::vector<Tri> small_triangles(int count) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> position(8.0f, kTarget - 8.0f), angle(0.0f, 6.2831853f);
  std::uniform_real_distribution<float> area(10.0f, 50.0f), aspect(0.5f, 2.0f);
  std::vector<Tri> tris;
  while (static_cast<int>(tris.size()) < count) {
    const Vec2 p{position(rng), position(rng)};
    const float side = std::sqrt(2.0f * area(rng));
    const float u = side * aspect(rng), v = side / aspect(rng);
    const float t0 = angle(rng), t1 = t0 + 1.5707963f;
    const Tri t{p,
                {p.x + u * std::cos(t0), p.y + u * std::sin(t0)},
                {p.x + v * std::cos(t1), p.y + v * std::sin(t1)}};
    tris.push_back(rng() & 1 ? t : Tri{t.a, t.c, t.b});  // both windings
  }
  return tris;
}

// The full pipeline shape: setup, bin by tiles, rasterize each tile.
template <class Draw>
void draw_binned(const Tri& t, Draw&& draw) {
  const std::optional<TriangleSetup> setup = setup_triangle(t.a, t.b, t.c, kViewport);
  if (!setup) return;
  for_each_tile(*setup, [&](TileCoord tile) { draw(*setup, tile); });
}

void BM_SmallTrianglesPixels(benchmark::State& state) {
  const std::vector<Tri> tris = small_triangles(20000);
  std::vector<uint32_t> buffer(kTarget * kTarget, 0);
  int64_t pixels = 0;
  for (auto _ : state) {
    for (const Tri& t : tris)
      draw_binned(t, [&](const TriangleSetup& setup, TileCoord tile) {
        rasterize_tile_pixels(setup, tile, [&](int x, int y) {
          buffer[static_cast<size_t>(y) * kTarget + x] = kColour;
          ++pixels;
        });
      });
    benchmark::DoNotOptimize(buffer.data());
  }
  state.counters["triangles/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * tris.size(), benchmark::Counter::kIsRate);
  state.counters["pixels/tri"] =
      static_cast<double>(pixels) / (static_cast<double>(state.iterations()) * tris.size());
}
BENCHMARK(BM_SmallTrianglesPixels);

void BM_SmallTrianglesSpans(benchmark::State& state) {
  const std::vector<Tri> tris = small_triangles(20000);
  std::vector<uint32_t> buffer(kTarget * kTarget, 0);
  for (auto _ : state) {
    for (const Tri& t : tris)
      draw_binned(t, [&](const TriangleSetup& setup, TileCoord tile) {
        rasterize_tile_spans(setup, tile, [&](int y, int x0, int x1) {
          uint32_t* row = buffer.data() + static_cast<size_t>(y) * kTarget;
          for (int x = x0; x < x1; ++x) row[x] = kColour;
        });
      });
    benchmark::DoNotOptimize(buffer.data());
  }
  state.counters["triangles/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * tris.size(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SmallTrianglesSpans);

void BM_SmallTrianglesSetupOnly(benchmark::State& state) {
  const std::vector<Tri> tris = small_triangles(20000);
  for (auto _ : state) {
    for (const Tri& t : tris) {
      auto setup = setup_triangle(t.a, t.b, t.c, kViewport);
      benchmark::DoNotOptimize(setup);
    }
  }
  state.counters["triangles/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * tris.size(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SmallTrianglesSetupOnly);

// Half of the target: the lower-left triangle below its diagonal, with a
// slanted third vertex so edges cross blocks at all angles.
const Tri kLarge{{0.3f, 0.2f}, {1023.7f, 0.6f}, {0.1f, 1023.9f}};

template <class Body>
void run_large(benchmark::State& state, Body&& body) {
  std::vector<uint32_t> buffer(kTarget * kTarget, 0);
  int64_t pixels = 0;
  for (auto _ : state) {
    draw_binned(kLarge, [&](const TriangleSetup& setup, TileCoord tile) {
      pixels += body(setup, tile, buffer.data());
    });
    benchmark::DoNotOptimize(buffer.data());
  }
  state.counters["pixels/s"] =
      benchmark::Counter(static_cast<double>(pixels), benchmark::Counter::kIsRate);
  state.counters["pixels/tri"] = static_cast<double>(pixels) / state.iterations();
}

void BM_LargeTrianglePixels(benchmark::State& state) {
  run_large(state, [](const TriangleSetup& setup, TileCoord tile, uint32_t* buffer) {
    int64_t n = 0;
    rasterize_tile_pixels(setup, tile, [&](int x, int y) {
      buffer[static_cast<size_t>(y) * kTarget + x] = kColour;
      ++n;
    });
    return n;
  });
}
BENCHMARK(BM_LargeTrianglePixels);

void BM_LargeTriangleSpans(benchmark::State& state) {
  run_large(state, [](const TriangleSetup& setup, TileCoord tile, uint32_t* buffer) {
    int64_t n = 0;
    rasterize_tile_spans(setup, tile, [&](int y, int x0, int x1) {
      uint32_t* row = buffer + static_cast<size_t>(y) * kTarget;
      for (int x = x0; x < x1; ++x) row[x] = kColour;
      n += x1 - x0;
    });
    return n;
  });
}
BENCHMARK(BM_LargeTriangleSpans);

void BM_LargeTriangleBlocks(benchmark::State& state) {
  run_large(state, [](const TriangleSetup& setup, TileCoord tile, uint32_t* buffer) {
    int64_t n = 0;
    rasterize_tile_blocks(setup, tile, [&](const CoverageBlock& block) {
      for (int r = 0; r < kBlockSize; ++r) {
        const uint32_t bits = static_cast<uint32_t>(block.mask >> (8 * r)) & 0xffu;
        uint32_t* row = buffer + static_cast<size_t>(block.y + r) * kTarget + block.x;
        for (int c = 0; c < kBlockSize; ++c)
          if ((bits >> c) & 1u) row[c] = kColour;
      }
      n += std::popcount(block.mask);
    });
    return n;
  });
}
BENCHMARK(BM_LargeTriangleBlocks);

void BM_LargeTrianglePerspective(benchmark::State& state) {
  // Pixels plus perspective-correct barycentrics and depth per pixel: the
  // cost a Gouraud-shading visitor adds on top of coverage.
  const Vec3 inverse_w{1.0f, 0.5f, 0.25f}, depth{0.1f, 0.5f, 0.9f};
  run_large(state, [&](const TriangleSetup& setup, TileCoord tile, uint32_t* buffer) {
    int64_t n = 0;
    rasterize_tile_pixels(setup, tile, [&](int x, int y) {
      const Vec3 l = screen_barycentrics(setup, x, y);
      const Vec3 b = perspective_barycentrics(l, inverse_w);
      const float z = interpolate_depth(l, depth);
      buffer[static_cast<size_t>(y) * kTarget + x] =
          static_cast<uint32_t>(b.x * 255.0f) | static_cast<uint32_t>(z * 255.0f) << 8;
      ++n;
    });
    return n;
  });
}
BENCHMARK(BM_LargeTrianglePerspective);

void BM_LargeTriangleSpanBarycentrics(benchmark::State& state) {
  // The same with barycentrics stepped along spans instead of evaluated.
  const Vec3 inverse_w{1.0f, 0.5f, 0.25f}, depth{0.1f, 0.5f, 0.9f};
  run_large(state, [&](const TriangleSetup& setup, TileCoord tile, uint32_t* buffer) {
    int64_t n = 0;
    rasterize_tile_spans(setup, tile, [&](int y, int x0, int x1) {
      const BarycentricRow row = screen_barycentrics_along_row(setup, x0, y);
      Vec3 l = row.at;
      uint32_t* out = buffer + static_cast<size_t>(y) * kTarget;
      for (int x = x0; x < x1; ++x) {
        const Vec3 b = perspective_barycentrics(l, inverse_w);
        const float z = interpolate_depth(l, depth);
        out[x] = static_cast<uint32_t>(b.x * 255.0f) | static_cast<uint32_t>(z * 255.0f) << 8;
        l = l + row.per_pixel_x;
      }
      n += x1 - x0;
    });
    return n;
  });
}
BENCHMARK(BM_LargeTriangleSpanBarycentrics);

}  // namespace

int main(int argc, char** argv) {
  return candela::bench::run_benchmarks_as_json_lines(argc, argv, "candela");
}
