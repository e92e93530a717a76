/* Workload 7: alpha-blended triangles, the per-fragment operations' general
 * route (src/pipeline/fragment_ops.hpp). N (default 20000) triangles of
 * about 400 pixels each (legs of ~28 px) at random places in 512x512,
 * smooth colour with alpha, GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA blending
 * and linear fog, no depth test. Metric: triangles/s.
 * Usage: blended_triangles [triangle_count] */
#include "workload_common.h"

typedef struct {
  long count;
  float* xy;   /* 6 floats per triangle */
  float* rgba; /* 12 floats per triangle */
} BlendedTriangles;

static void setup(void* user) {
  BlendedTriangles* s = (BlendedTriangles*)user;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, kWidth, 0.0, kHeight, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, -1.0f);
  glFogf(GL_FOG_END, 2.0f);
  for (long t = 0; t < s->count; ++t) {
    float cx = workload_random01() * (kWidth - 32) + 1.0f;
    float cy = workload_random01() * (kHeight - 32) + 1.0f;
    const float offsets[6] = {0.0f, 0.0f, 28.3f, 1.4f, 2.7f, 27.9f};
    for (int v = 0; v < 3; ++v) {
      s->xy[6 * t + 2 * v + 0] = cx + offsets[2 * v];
      s->xy[6 * t + 2 * v + 1] = cy + offsets[2 * v + 1];
      for (int c = 0; c < 4; ++c) s->rgba[12 * t + 4 * v + c] = workload_random01();
    }
  }
}

static void frame(void* user) {
  const BlendedTriangles* s = (const BlendedTriangles*)user;
  glBegin(GL_TRIANGLES);
  for (long i = 0; i < 3 * s->count; ++i) {
    glColor4fv(s->rgba + 4 * i);
    glVertex2fv(s->xy + 2 * i);
  }
  glEnd();
}

int main(int argc, char** argv) {
  BlendedTriangles s;
  s.count = workload_count_arg(argc, argv, 20000);
  s.xy = (float*)malloc(sizeof(float) * 6 * (size_t)s.count);
  s.rgba = (float*)malloc(sizeof(float) * 12 * (size_t)s.count);
  if (s.xy == NULL || s.rgba == NULL) return 1;
  int status = workload_run(setup, frame, &s, (double)s.count, "triangles");
  free(s.xy);
  free(s.rgba);
  return status;
}
