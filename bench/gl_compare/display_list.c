/* Workload 5: display-list playback of a mesh. An N x N vertex grid
 * (default 128) as one GL_TRIANGLE_STRIP per row with glColor3f/glVertex3f,
 * compiled once into a display list in setup (untimed), then glCallList
 * 16 times per frame under a small rotation so each pass transforms the
 * vertices anew. Metric: triangles/s.
 * Usage: display_list [grid_size] */
#include "workload_common.h"

enum { kCallsPerFrame = 16 };

typedef struct {
  long n;
  GLuint list;
} DisplayList;

static void compile_mesh(const DisplayList* s) {
  long n = s->n;
  glNewList(s->list, GL_COMPILE);
  for (long j = 0; j + 1 < n; ++j) {
    glBegin(GL_TRIANGLE_STRIP);
    for (long i = 0; i < n; ++i) {
      for (long r = j + 1; r >= j; --r) {
        float u = (float)i / (float)(n - 1), w = (float)r / (float)(n - 1);
        glColor3f(u, w, 0.5f + 0.5f * sinf(9.0f * u * w));
        glVertex3f(1.8f * u - 0.9f, 1.8f * w - 0.9f, 0.4f * sinf(5.0f * u) * cosf(4.0f * w));
      }
    }
    glEnd();
  }
  glEndList();
}

static void setup(void* user) {
  DisplayList* s = (DisplayList*)user;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  s->list = glGenLists(1);
  compile_mesh(s);
}

static void frame(void* user) {
  const DisplayList* s = (const DisplayList*)user;
  for (int c = 0; c < kCallsPerFrame; ++c) {
    glLoadIdentity();
    glRotatef(2.0f * (float)c, 0.0f, 0.0f, 1.0f);
    glCallList(s->list);
  }
}

int main(int argc, char** argv) {
  DisplayList s;
  s.n = workload_count_arg(argc, argv, 128);
  if (s.n < 2) s.n = 2;
  double triangles = 2.0 * (double)(s.n - 1) * (double)(s.n - 1) * kCallsPerFrame;
  return workload_run(setup, frame, &s, triangles, "triangles");
}
