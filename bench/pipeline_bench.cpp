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

// Lit triangles, Gouraud (lighting per vertex) against Phong (GL_PHONG_WIN:
// lighting per fragment), one positional light with a specular term, one
// thread. args: triangle size, shading (0 Gouraud, 1 Phong).
void BM_LitTriangles(benchmark::State& state) {
  const auto size = static_cast<float>(state.range(0));
  const int count = size >= 200 ? 8 : 20000;
  std::vector<VertexInput> vertices = random_triangles(count, size, 3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> tilt(-0.5f, 0.5f);
  for (VertexInput& v : vertices) v.normal = normalize(Vec3{tilt(rng), tilt(rng), 1.0f});
  Target target;
  Pipeline pipeline(1);
  DrawState draw_state = window_state();
  draw_state.shade_model = state.range(1) != 0 ? ShadeModel::kPhong : ShadeModel::kSmooth;
  shade::LightingParameters lighting;
  lighting.lights[0].enabled = true;
  lighting.lights[0].position = {256.0f, 256.0f, 300.0f, 1.0f};
  lighting.front.specular = {1, 1, 1, 1};
  lighting.front.shininess = 30;
  draw_state.lighting.enabled = true;
  draw_state.lighting.prepared = shade::prepare_lighting(lighting);
  for (auto _ : state) {
    pipeline.draw(draw_state, Primitive::kTriangles, vertices, target.framebuffer);
    pipeline.finish();
    benchmark::ClobberMemory();
  }
  report(state, count, count * size * size * 0.5);
}
BENCHMARK(BM_LitTriangles)
    ->ArgNames({"size", "phong"})
    ->Args({6, 0})
    ->Args({6, 1})
    ->Args({400, 0})
    ->Args({400, 1})
    ->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  return candela::bench::run_benchmarks_as_json_lines(argc, argv, "candela");
}
