// Pipeline::draw throughput: many small triangles (one draw, or one draw per
// triangle as glBegin/glEnd programs do, batched or flushed per draw) and a
// few large ones, at several thread counts. Counters: triangles/s and
// pixels/s (pixels written, as the colour buffer sees them).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "json_lines.hpp"
#include "pipeline/pipeline.hpp"

namespace {

using namespace candela;
using namespace candela::pipeline;

constexpr int kWidth = 512, kHeight = 512;

struct Target {
  std::vector<unsigned char> memory = std::vector<unsigned char>(kWidth * kHeight * 4);
  Framebuffer framebuffer;
  Target() {
    framebuffer.color = {memory.data(), kWidth, kHeight, 0, true, ColorFormat::kRgba8};
    framebuffer.depth = {std::vector<uint32_t>(kWidth * kHeight, 0xFFFFFF), kWidth, kHeight, 24};
  }
};

DrawState window_state() {
  DrawState state;
  state.viewport = {0, 0, kWidth, kHeight, 0.0, 1.0};
  state.projection(0, 0) = 2.0f / kWidth;
  state.projection(1, 1) = 2.0f / kHeight;
  state.projection(0, 3) = -1.0f;
  state.projection(1, 3) = -1.0f;
  state.depth_test_enabled = true;
  state.depth_func = raster::DepthFunc::kAlways;
  return state;
}

// `count` triangles of about `size` pixels on a side, random colours/depths.
std::vector<VertexInput> random_triangles(int count, float size, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> where(0.0f, static_cast<float>(kWidth) - size),
      unit(0.0f, 1.0f);
  std::vector<VertexInput> v;
  for (int i = 0; i < count; ++i) {
    const float x = where(rng), y = where(rng);
    const float corners[3][2] = {{0, 0}, {size, 0}, {0, size}};
    for (const auto& c : corners) {
      VertexInput in;
      in.position = {x + c[0], y + c[1], unit(rng) * 2 - 1, 1};
      in.color = {unit(rng), unit(rng), unit(rng), 1};
      v.push_back(in);
    }
  }
  return v;
}

void report(benchmark::State& state, int64_t triangles, double pixels) {
  state.counters["triangles/s"] =
      benchmark::Counter(static_cast<double>(triangles) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  state.counters["pixels/s"] = benchmark::Counter(pixels * static_cast<double>(state.iterations()),
                                                  benchmark::Counter::kIsRate);
}

// args: triangle size, threads, draws (1 = one draw; 0 = one per triangle), batching
void BM_Triangles(benchmark::State& state) {
  const auto size = static_cast<float>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const bool per_triangle_draws = state.range(2) == 0;
  const bool batching = state.range(3) != 0;
  const int count = size >= 200 ? 8 : 20000;
  const std::vector<VertexInput> vertices = random_triangles(count, size, 3);
  Target target;
  Pipeline pipeline(threads);
  pipeline.set_batching(batching);
  const DrawState draw_state = window_state();
  for (auto _ : state) {
    if (per_triangle_draws) {
      for (size_t i = 0; i + 2 < vertices.size(); i += 3)
        pipeline.draw(draw_state, Primitive::kTriangles,
                      std::span<const VertexInput>(vertices.data() + i, 3), target.framebuffer);
    } else {
      pipeline.draw(draw_state, Primitive::kTriangles, vertices, target.framebuffer);
    }
    pipeline.finish();
    benchmark::ClobberMemory();
  }
  report(state, count, count * size * size * 0.5);
}

void triangle_args(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2})
    b->Args({6, threads, 1, 1})        // small, one draw
        ->Args({6, threads, 0, 1})     // small, a draw per triangle, batched
        ->Args({6, threads, 0, 0})     // small, a draw per triangle, flushed each
        ->Args({400, threads, 1, 1});  // a few large ones
  b->ArgNames({"size", "threads", "one_draw", "batching"});
  b->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_Triangles)->Apply(triangle_args);

}  // namespace

int main(int argc, char** argv) {
  return candela::bench::run_benchmarks_as_json_lines(argc, argv, "candela");
}
