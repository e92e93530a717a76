/* Every filled primitive type lit per vertex (spec 2.1 §2.14: lighting runs
 * on each vertex; then assembly): GL_TRIANGLES, strips, fans, GL_QUADS,
 * quad strips and a GL_POLYGON with a different normal at every vertex, so
 * how a quad is split into triangles shows in the interpolated lit colours
 * (llvmpipe splits a quad along 0–2 when drawn directly and along 1–3 from a
 * display list or through clipping), smooth and flat (the provoking vertex),
 * immediately and from a display list, and with one quad crossing the left
 * frustum plane. */
// conformance-class: filled
// conformance-case: 64x64 smooth
// conformance-case: 128x128 smooth
// conformance-case: 128x96 flat
// conformance-case: 128x128 list
// conformance-case: 96x96 list_flat
// conformance-case: 128x96 clipped
#include <math.h>
#include <string.h>

#include "harness.h"
#include "lit_mesh.h"

static int next_normal = 0;
static void vertex(float x, float y) {
  const int k = next_normal++;
  const float a = 0.9f * (float)k;
  glNormal3f(0.7f * cosf(a), 0.7f * sinf(1.3f * a), 1);
  glVertex3f(x, y, -3);
}

static void scene(float shift) {
  next_normal = 0;
  glBegin(GL_TRIANGLES);
  vertex(-1.4f, 0.1f), vertex(-0.6f, 0.1f), vertex(-1.0f, 0.9f);
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  for (int k = 0; k < 6; ++k) vertex(-0.5f + 0.2f * (float)k, (k & 1) ? 0.9f : 0.1f);
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  vertex(1.0f, 0.5f);
  for (int k = 0; k < 6; ++k) {
    const float a = 1.2f * (float)k;
    vertex(1.0f + 0.4f * cosf(a * 0.8f), 0.5f + 0.4f * sinf(a * 0.8f));
  }
  glEnd();
  glBegin(GL_QUADS);
  vertex(-1.5f + shift, -0.9f), vertex(-0.7f + shift, -0.95f), vertex(-0.6f + shift, -0.1f),
      vertex(-1.4f + shift, -0.2f);
  glEnd();
  glBegin(GL_QUAD_STRIP);
  for (int k = 0; k < 4; ++k)
    vertex(-0.5f + 0.3f * (float)k, -0.9f), vertex(-0.5f + 0.3f * (float)k, -0.1f);
  glEnd();
  glBegin(GL_POLYGON);
  for (int k = 0; k < 6; ++k) {
    const float a = (float)(2 * LIT_PI * k / 6);
    vertex(1.0f + 0.4f * cosf(a), -0.5f + 0.4f * sinf(a));
  }
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_NORMALIZE);
  lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1.5f, 0);
  lit_light4(GL_LIGHT1, GL_POSITION, 0.5f, -0.5f, -1, 1);
  lit_light4(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.4f, 0.9f, 1);
  lit_material4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 12);
  if (strstr(h.variant, "flat")) glShadeModel(GL_FLAT);
  if (strncmp(h.variant, "list", 4) == 0) {
    glNewList(1, GL_COMPILE);
    scene(0);
    glEndList();
    glCallList(1);
  } else {
    scene(harness_variant(&h, "clipped") ? -0.6f : 0.0f);
  }
  return harness_finish(&h);
}
