/* Workload 1: many small triangles in immediate mode.
 * N (default 100000) triangles of about 20 pixels each (legs of ~6 px) at
 * random places and depths in 512x512, smooth colour, depth test, one
 * glBegin(GL_TRIANGLES)/glEnd around them. Metric: triangles/s.
 * Usage: small_triangles [triangle_count] */
#include "workload_common.h"

typedef struct {
  long count;
  float* xyz; /* 9 floats per triangle */
  float* rgb; /* 9 floats per triangle */
} SmallTriangles;

static void setup(void* user) {
  SmallTriangles* s = (SmallTriangles*)user;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, kWidth, 0.0, kHeight, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  for (long t = 0; t < s->count; ++t) {
    float cx = workload_random01() * (kWidth - 8) + 1.0f;
    float cy = workload_random01() * (kHeight - 8) + 1.0f;
    float z = workload_random01() * 1.8f - 0.9f;
    const float offsets[6] = {0.0f, 0.0f, 6.3f, 0.4f, 0.7f, 6.1f};
    for (int v = 0; v < 3; ++v) {
      s->xyz[9 * t + 3 * v + 0] = cx + offsets[2 * v];
      s->xyz[9 * t + 3 * v + 1] = cy + offsets[2 * v + 1];
      s->xyz[9 * t + 3 * v + 2] = z;
      for (int c = 0; c < 3; ++c) s->rgb[9 * t + 3 * v + c] = workload_random01();
    }
  }
}

static void frame(void* user) {
  const SmallTriangles* s = (const SmallTriangles*)user;
  glBegin(GL_TRIANGLES);
  for (long i = 0; i < 3 * s->count; ++i) {
    glColor3fv(s->rgb + 3 * i);
    glVertex3fv(s->xyz + 3 * i);
  }
  glEnd();
}

int main(int argc, char** argv) {
  SmallTriangles s;
  s.count = workload_count_arg(argc, argv, 100000);
  s.xyz = (float*)malloc(sizeof(float) * 9 * (size_t)s.count);
  s.rgb = (float*)malloc(sizeof(float) * 9 * (size_t)s.count);
  if (s.xyz == NULL || s.rgb == NULL) return 1;
  int status = workload_run(setup, frame, &s, (double)s.count, "triangles");
  free(s.xyz);
  free(s.rgb);
  return status;
}
