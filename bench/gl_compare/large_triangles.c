/* Workload 2: few large triangles. N (default 60) full-screen quads (two
 * triangles each), smooth colour, depth test; each quad is nearer than the
 * previous one, so every fragment passes and writes colour and depth.
 * Metric: pixels/s (N * 512 * 512).
 * Usage: large_triangles [quad_count] */
#include "workload_common.h"

typedef struct {
  long count;
} LargeTriangles;

static void setup(void* user) {
  (void)user;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void frame(void* user) {
  const LargeTriangles* s = (const LargeTriangles*)user;
  for (long q = 0; q < s->count; ++q) {
    /* Depth from 0.9 towards -0.9: strictly nearer each time. */
    float z = 0.9f - 1.8f * (float)q / (float)s->count;
    float shade = (float)(q % 7) / 6.0f;
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, shade, 0.0f);
    glVertex3f(-1.0f, -1.0f, z);
    glColor3f(0.0f, 1.0f, shade);
    glVertex3f(1.0f, -1.0f, z);
    glColor3f(shade, 0.0f, 1.0f);
    glVertex3f(1.0f, 1.0f, z);
    glColor3f(1.0f, shade, 0.0f);
    glVertex3f(-1.0f, -1.0f, z);
    glColor3f(shade, 0.0f, 1.0f);
    glVertex3f(1.0f, 1.0f, z);
    glColor3f(0.5f, 0.5f, shade);
    glVertex3f(-1.0f, 1.0f, z);
    glEnd();
  }
}

int main(int argc, char** argv) {
  LargeTriangles s;
  s.count = workload_count_arg(argc, argv, 60);
  return workload_run(setup, frame, &s, (double)s.count * kWidth * kHeight, "pixels");
}
