// The GL front end's hot paths (gl/api_vertex.cpp, gl/api_lists.cpp,
// gl/api_arrays.cpp): glVertex3f between glBegin/glEnd, glCallList playback
// of the same commands, and glDrawArrays gathering. The pipeline stage
// after them is whatever Pipeline::draw is in the tree; the primitive is
// drawn outside the viewport (all vertices at x = 1e6 … clipped) so the
// figures are the front end's.
// BM_SmallTrianglesEndToEnd adds the pipeline behind them (OSMesa buffer).
//   build/bench/gl_immediate_bench --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <vector>

#include "gl/context.hpp"
#include "gl/dispatch.hpp"
#include "gl/gl_headers.hpp"

namespace {

using namespace candela;

constexpr int kVertices = 3000;  // per glBegin/glEnd

struct CurrentContext {
  CurrentContext() { gl::set_current_context(&context); }
  ~CurrentContext() { gl::set_current_context(nullptr); }
  gl::Context context{gl::ContextConfig{}};
};

void emit_triangles() {
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < kVertices; ++i) glVertex3f(1e6f + static_cast<float>(i), 0.0f, 0.0f);
  glEnd();
}

void emit_coloured_triangles() {
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < kVertices; ++i) {
    glColor3f(0.5f, static_cast<float>(i & 255) / 255.0f, 0.25f);
    glVertex3f(1e6f + static_cast<float>(i), 0.0f, 0.0f);
  }
  glEnd();
}

void BM_Vertex3f(benchmark::State& state) {
  CurrentContext current;
  for (auto _ : state) emit_triangles();
  state.SetItemsProcessed(state.iterations() * kVertices);  // glVertex3f calls
}
BENCHMARK(BM_Vertex3f);

void BM_Color3fVertex3f(benchmark::State& state) {
  CurrentContext current;
  for (auto _ : state) emit_coloured_triangles();
  state.SetItemsProcessed(state.iterations() * kVertices * 2);  // calls
}
BENCHMARK(BM_Color3fVertex3f);

void BM_CallListPlayback(benchmark::State& state) {
  CurrentContext current;
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  emit_coloured_triangles();
  glEndList();
  for (auto _ : state) glCallList(list);
  state.SetItemsProcessed(state.iterations() * (kVertices * 2 + 2));  // recorded commands
}
BENCHMARK(BM_CallListPlayback);

void BM_CompileList(benchmark::State& state) {
  CurrentContext current;
  for (auto _ : state) {
    glNewList(1, GL_COMPILE);
    emit_coloured_triangles();
    glEndList();
  }
  state.SetItemsProcessed(state.iterations() * (kVertices * 2 + 2));
}
BENCHMARK(BM_CompileList);

void BM_DrawArrays(benchmark::State& state) {
  CurrentContext current;
  std::vector<float> positions(3 * kVertices, 1e6f), colors(4 * kVertices, 0.5f);
  glVertexPointer(3, GL_FLOAT, 0, positions.data());
  glColorPointer(4, GL_FLOAT, 0, colors.data());
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  for (auto _ : state) glDrawArrays(GL_TRIANGLES, 0, kVertices);
  state.SetItemsProcessed(state.iterations() * kVertices);  // vertices
}
BENCHMARK(BM_DrawArrays);

// End to end through OSMesa: 1000 small coloured triangles (about 8 px²
// each) per glBegin/glEnd into a 512×512 RGBA buffer, then glFinish.
void BM_SmallTrianglesEndToEnd(benchmark::State& state) {
  constexpr int kSize = 512, kTriangles = 1000;
  std::vector<unsigned char> buffer(kSize * kSize * 4);
  OSMesaContext osmesa = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  OSMesaMakeCurrent(osmesa, buffer.data(), GL_UNSIGNED_BYTE, kSize, kSize);
  std::vector<float> corners;
  for (int i = 0; i < kTriangles; ++i) {
    const float x = -0.95f + 1.9f * static_cast<float>((i * 37) % 101) / 101.0f;
    const float y = -0.95f + 1.9f * static_cast<float>((i * 53) % 97) / 97.0f;
    const float d = 4.0f / kSize;  // 2 px
    corners.insert(corners.end(), {x, y, x + 2 * d, y, x, y + 2 * d});
  }
  for (auto _ : state) {
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < kTriangles * 3; ++i) {
      glColor3f(static_cast<float>(i % 3) * 0.5f, 0.5f, 1.0f);
      glVertex2f(corners[2 * i], corners[2 * i + 1]);
    }
    glEnd();
    glFinish();
  }
  state.SetItemsProcessed(state.iterations() * kTriangles);  // triangles
  OSMesaDestroyContext(osmesa);
}
BENCHMARK(BM_SmallTrianglesEndToEnd)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
