/* The six user clip planes (glClipPlane, GL_CLIP_PLANE0..5, §2.12): each
 * plane alone and all six together, planes given under a modelview
 * transform (stored in eye space: a later change of the modelview does not
 * move them), planes through the scene at angles, and a plane that clips
 * everything. Smooth triangles and a line fan. */
// conformance-class: filled
// conformance-case: 64x64 p0
// conformance-case: 64x64 p1
// conformance-case: 64x64 p2
// conformance-case: 64x64 p3
// conformance-case: 64x64 p4
// conformance-case: 64x64 p5
// conformance-case: 128x128 all
// conformance-case: 128x128 eye_space
// conformance-case: 64x64 everything
#include <string.h>

#include "harness.h"

static void scene(void) {
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 1, 1), glVertex3f(0, 0, 0);
  glColor3f(1, 0, 0), glVertex3f(-0.9f, -0.9f, 0.5f);
  glColor3f(0, 1, 0), glVertex3f(0.9f, -0.9f, -0.5f);
  glColor3f(0, 0, 1), glVertex3f(0.9f, 0.9f, 0.5f);
  glColor3f(1, 1, 0), glVertex3f(-0.9f, 0.9f, -0.5f);
  glColor3f(1, 0, 0), glVertex3f(-0.9f, -0.9f, 0.5f);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.1f, 0.1f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLdouble planes[6][4] = {{1, 0, 0, 0.5},  {-1, 0.3, 0, 0.6},  {0.2, 1, 0, 0.4},
                                        {0, -1, 0, 0.7}, {0.3, 0.3, 1, 0.1}, {-0.5, -0.5, -1, 0.3}};
  glMatrixMode(GL_MODELVIEW);
  if (harness_variant(&h, "eye_space")) {
    glRotatef(30, 0, 0, 1);
    glClipPlane(GL_CLIP_PLANE0, planes[0]); /* rotated with the modelview */
    glLoadIdentity();
    glClipPlane(GL_CLIP_PLANE1, planes[2]);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE1);
    glRotatef(-20, 0, 0, 1); /* does not move the planes */
  } else if (harness_variant(&h, "everything")) {
    static const GLdouble away[4] = {0, 0, 0, -1};
    glClipPlane(GL_CLIP_PLANE3, away);
    glEnable(GL_CLIP_PLANE3);
  } else {
    for (int i = 0; i < 6; ++i) {
      char name[4] = {'p', (char)('0' + i), 0, 0};
      if (harness_variant(&h, "all") || strcmp(h.variant, name) == 0) {
        glClipPlane(GL_CLIP_PLANE0 + i, planes[i]);
        glEnable(GL_CLIP_PLANE0 + i);
      }
    }
  }
  scene();
  return harness_finish(&h);
}
