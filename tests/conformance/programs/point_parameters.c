/* glPointParameter (GL 1.4 §3.3, ARB_point_parameters): aliased points of
 * four sizes at six eye distances under quadratic, linear and mixed
 * distance attenuation, clamped by GL_POINT_SIZE_MIN / MAX, compiled into
 * a display list, through the EXT names,
 * with a fade threshold (no fade: the context is single-sampled, §3.3), and
 * as the vertices of polygons in polygon mode GL_POINT.
 *
 * Mesa takes d = |z_eye| where the spec says the distance to the eye; the
 * two agree on the view axis, so every point of the grid lies on it, at
 * (0, 0, -d) in eye space, and a projection of its own moves it to its cell.
 * A distance whose derived size lies within 0.04 of a rounding tie is moved
 * a little (the same on both sides), so float differences in the square
 * root cannot flip a size. The polygon variant's vertices are off the axis
 * by at most 0.04 at depths from 2 to 9 (|z| and the distance differ by
 * under 0.02 % there); its sizes were checked to round alike under both.
 * The spec's off-axis distance is Candela's gl tests' (api_point_parameters_test).
 * Antialiased points are left out: llvmpipe's smooth-point coverage is
 * not Candela's (smooth_coverage.hpp) at any size, which no program here
 * compares; the derived size reaches them by the same path. */
// conformance-class: points
// conformance-case: 192x160
// conformance-case: 192x160 linear
// conformance-case: 192x160 mixed
// conformance-case: 192x160 clamp
// conformance-case: 192x160 list
// conformance-case: 192x160 ext
// conformance-case: 192x160 fade
// conformance-case: 128x128 polygon
#define GL_GLEXT_PROTOTYPES 1
#include <math.h>

#include "harness.h"

enum { kSizes = 4, kDistances = 6 };
static const float kSize[kSizes] = {2.3f, 6.2f, 11.6f, 19.3f};
static const float kDistance[kDistances] = {0.7f, 1.3f, 2.2f, 3.1f, 4.3f, 6.2f};

static float derived(float size, const float* k, float d) {
  return size / sqrtf(fabsf(k[0] + k[1] * d + k[2] * d * d));
}

/* A distance near `d` whose derived size is no rounding tie. */
static float safe_distance(float size, const float* k, float d) {
  for (int tries = 0; tries < 20; ++tries) {
    const float s = derived(size, k, d);
    if (fabsf(s - floorf(s) - 0.5f) > 0.04f) break;
    d += 0.03f;
  }
  return d;
}

/* A projection that puts the eye-axis point into the centre of cell (i, j). */
static void cell_projection(const Harness* h, int i, int j) {
  const float cx = -1 + (2.0f * i + 1) / kDistances, cy = -1 + (2.0f * j + 1) / kSizes;
  const GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0.1f, 0, cx, cy, 0, 1};
  (void)h;
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(m);
  glMatrixMode(GL_MODELVIEW);
}

static void grid(const Harness* h, const float* k) {
  for (int j = 0; j < kSizes; ++j) {
    glPointSize(kSize[j]);
    for (int i = 0; i < kDistances; ++i) {
      cell_projection(h, i, j);
      glColor4f(0.3f + 0.7f * i / (kDistances - 1), 0.4f + 0.2f * j, 1.0f - 0.15f * j, 0.8f);
      glBegin(GL_POINTS);
      glVertex3f(0, 0, -safe_distance(kSize[j], k, kDistance[i]));
      glEnd();
    }
  }
}

static void polygons(void) {
  glMatrixMode(GL_PROJECTION);
  glOrtho(-0.04, 0.04, -0.04, 0.04, 0, 20);
  glMatrixMode(GL_MODELVIEW);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glPointSize(36);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0.3f, 0.2f), glVertex3f(-0.03f, -0.03f, -2.1f);
  glColor3f(0.2f, 1, 0.3f), glVertex3f(0.01f, -0.028f, -3.3f);
  glColor3f(0.3f, 0.4f, 1), glVertex3f(-0.025f, 0.01f, -5.2f);
  glEnd();
  glBegin(GL_QUADS);
  glColor3f(1, 1, 0.3f), glVertex3f(0.005f, 0.006f, -6.8f);
  glColor3f(0.3f, 1, 1), glVertex3f(0.032f, 0.004f, -8.7f);
  glColor3f(1, 0.4f, 1), glVertex3f(0.03f, 0.03f, -4.1f);
  glColor3f(0.8f, 0.8f, 0.8f), glVertex3f(0.008f, 0.031f, -2.7f);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.05f, 0.05f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  float k[3] = {0, 0, 1};
  if (harness_variant(&h, "linear")) k[0] = 0.25f, k[1] = 0.35f, k[2] = 0;
  if (harness_variant(&h, "mixed")) k[0] = 0.6f, k[1] = 0.2f, k[2] = 0.05f;
  if (harness_variant(&h, "polygon")) {
    const GLfloat quadratic[3] = {0, 0, 1};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
    polygons();
    return harness_finish(&h);
  }
  if (harness_variant(&h, "ext")) {
    glPointParameterfvEXT(GL_POINT_DISTANCE_ATTENUATION, k);
    glPointParameterfARB(GL_POINT_SIZE_MIN, 1.7f);
    glPointParameterfEXT(GL_POINT_SIZE_MAX, 15.2f);
  } else if (harness_variant(&h, "list")) {
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, k);
    glPointParameteri(GL_POINT_SIZE_MAX, 14);
    grid(&h, k);
    glEndList();
    glPointParameterf(GL_POINT_SIZE_MAX, 3); /* replaced by the list's */
    glCallList(list);
    return harness_finish(&h);
  } else {
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, k);
  }
  if (harness_variant(&h, "clamp")) {
    const GLint min_size = 3;
    glPointParameteriv(GL_POINT_SIZE_MIN, &min_size);
    glPointParameterf(GL_POINT_SIZE_MAX, 9.3f);
  }
  if (harness_variant(&h, "fade")) {
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 8);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  }
  grid(&h, k);
  return harness_finish(&h);
}
