/* Workload 3: a vertex-array mesh drawn with glDrawElements. An N x N
 * vertex grid (default 256) over the whole window, a gentle wave in depth,
 * per-vertex colours, GL_TRIANGLES with GL_UNSIGNED_INT indices, drawn
 * 3 times per frame. Metric: triangles/s.
 * Usage: mesh_elements [grid_size] */
#include "workload_common.h"

enum { kDrawsPerFrame = 3 };

typedef struct {
  long n;
  float* xyz;
  float* rgb;
  unsigned int* indices;
  long index_count;
} MeshElements;

static void build_grid(MeshElements* s) {
  long n = s->n;
  for (long j = 0; j < n; ++j) {
    for (long i = 0; i < n; ++i) {
      long v = j * n + i;
      float u = (float)i / (float)(n - 1), w = (float)j / (float)(n - 1);
      s->xyz[3 * v + 0] = 2.0f * u - 1.0f;
      s->xyz[3 * v + 1] = 2.0f * w - 1.0f;
      s->xyz[3 * v + 2] = 0.5f * sinf(6.0f * u) * cosf(5.0f * w);
      s->rgb[3 * v + 0] = u;
      s->rgb[3 * v + 1] = w;
      s->rgb[3 * v + 2] = workload_random01();
    }
  }
  long k = 0;
  for (long j = 0; j + 1 < n; ++j) {
    for (long i = 0; i + 1 < n; ++i) {
      unsigned int a = (unsigned int)(j * n + i), b = a + 1, c = a + (unsigned int)n, d = c + 1;
      unsigned int quad[6] = {a, b, d, a, d, c};
      for (int q = 0; q < 6; ++q) s->indices[k++] = quad[q];
    }
  }
  s->index_count = k;
}

static void setup(void* user) {
  MeshElements* s = (MeshElements*)user;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  build_grid(s);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, s->xyz);
  glColorPointer(3, GL_FLOAT, 0, s->rgb);
}

static void frame(void* user) {
  const MeshElements* s = (const MeshElements*)user;
  for (int d = 0; d < kDrawsPerFrame; ++d) {
    /* glDepthFunc(GL_LEQUAL) would let every pass write; GL_LESS keeps the
     * first, so the later passes exercise the depth-reject path too. */
    glDrawElements(GL_TRIANGLES, (GLsizei)s->index_count, GL_UNSIGNED_INT, s->indices);
  }
}

int main(int argc, char** argv) {
  MeshElements s;
  s.n = workload_count_arg(argc, argv, 256);
  if (s.n < 2) s.n = 2;
  size_t vertices = (size_t)(s.n * s.n);
  s.xyz = (float*)malloc(sizeof(float) * 3 * vertices);
  s.rgb = (float*)malloc(sizeof(float) * 3 * vertices);
  s.indices = (unsigned int*)malloc(sizeof(unsigned int) * 6 * vertices);
  if (s.xyz == NULL || s.rgb == NULL || s.indices == NULL) return 1;
  double triangles = 2.0 * (double)(s.n - 1) * (double)(s.n - 1) * kDrawsPerFrame;
  int status = workload_run(setup, frame, &s, triangles, "triangles");
  free(s.xyz);
  free(s.rgb);
  free(s.indices);
  return status;
}
