/* Workload 4: 1-pixel lines. N (default 100000) GL_LINES segments of 8 to
 * 40 pixels in random directions, smooth colour, depth test, width 1, no
 * smoothing, one glBegin/glEnd. Metric: lines/s.
 * Usage: lines [line_count] */
#include "workload_common.h"

typedef struct {
  long count;
  float* xyz; /* 6 floats per line */
  float* rgb; /* 6 floats per line */
} Lines;

static void setup(void* user) {
  Lines* s = (Lines*)user;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, kWidth, 0.0, kHeight, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLineWidth(1.0f);
  for (long l = 0; l < s->count; ++l) {
    float x0 = workload_random01() * (kWidth - 84) + 42.0f;
    float y0 = workload_random01() * (kHeight - 84) + 42.0f;
    float angle = workload_random01() * 6.2831853f;
    float length = 8.0f + 32.0f * workload_random01();
    float z = workload_random01() * 1.8f - 0.9f;
    float* p = s->xyz + 6 * l;
    p[0] = x0;
    p[1] = y0;
    p[2] = z;
    p[3] = x0 + length * cosf(angle);
    p[4] = y0 + length * sinf(angle);
    p[5] = z;
    for (int c = 0; c < 6; ++c) s->rgb[6 * l + c] = workload_random01();
  }
}

static void frame(void* user) {
  const Lines* s = (const Lines*)user;
  glBegin(GL_LINES);
  for (long i = 0; i < 2 * s->count; ++i) {
    glColor3fv(s->rgb + 3 * i);
    glVertex3fv(s->xyz + 3 * i);
  }
  glEnd();
}

int main(int argc, char** argv) {
  Lines s;
  s.count = workload_count_arg(argc, argv, 100000);
  s.xyz = (float*)malloc(sizeof(float) * 6 * (size_t)s.count);
  s.rgb = (float*)malloc(sizeof(float) * 6 * (size_t)s.count);
  if (s.xyz == NULL || s.rgb == NULL) return 1;
  int status = workload_run(setup, frame, &s, (double)s.count, "lines");
  free(s.xyz);
  free(s.rgb);
  return status;
}
