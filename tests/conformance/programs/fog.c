/* Fog (spec §3.10): a perspective floor, walls and posts receding into
 * the fog with GL_LINEAR, GL_EXP and GL_EXP2, smooth and flat shaded, lit,
 * with lines and points in the same fog; glFogCoord as the fog coordinate
 * (GL_FOG_COORD_SRC). Depth cueing as the seed describes it is linear fog towards
 * the background colour. Left out, where Mesa departs from the spec (the
 * spec's behaviour is checked by Candela's gl tests): bitmaps, which Mesa
 * does not fog with the raster distance, and negative fog coordinates,
 * whose absolute value Mesa uses; and GL_LINEAR with start = end, where
 * the spec's factor is undefined (both fog nearly everything, Mesa leaving
 * a few far edge pixels clear). */
// conformance-class: filled
// conformance-case: 96x96 linear
// conformance-case: 96x96 exp
// conformance-case: 96x96 exp2
// conformance-case: 80x64 flat
// conformance-case: 80x64 lit
// conformance-case: 80x64 coord
#define GL_GLEXT_PROTOTYPES 1
#include "harness.h"

static void scene(void) {
  glBegin(GL_QUADS); /* the floor, z from -1.5 to -12 */
  glColor3f(0.9f, 0.8f, 0.3f), glVertex3f(-2, -1, -1.5f);
  glColor3f(0.3f, 0.9f, 0.8f), glVertex3f(2, -1, -1.5f);
  glColor3f(0.8f, 0.3f, 0.9f), glVertex3f(2, -1, -12);
  glColor3f(0.9f, 0.9f, 0.9f), glVertex3f(-2, -1, -12);
  glColor3f(0.8f, 0.2f, 0.2f), glVertex3f(-2, -1, -1.5f); /* left wall */
  glVertex3f(-2, -1, -12), glVertex3f(-2, 1.5f, -12), glVertex3f(-2, 1.5f, -1.5f);
  glEnd();
  for (int k = 0; k < 6; ++k) { /* posts */
    const float z = -2.0f - 1.8f * k;
    glColor3f(0.2f, 0.4f + 0.1f * k, 1);
    glBegin(GL_QUADS);
    glVertex3f(0.6f, -1, z), glVertex3f(0.9f, -1, z), glVertex3f(0.9f, 1, z),
        glVertex3f(0.6f, 1, z);
    glEnd();
  }
  glColor3f(1, 1, 1);
  glBegin(GL_LINES);
  for (int k = 0; k < 8; ++k)
    glVertex3f(-1.8f, 1.2f, -1.5f - 1.3f * k), glVertex3f(1.8f, 1.3f, -1.5f - 1.3f * k);
  glEnd();
  glPointSize(3);
  glBegin(GL_POINTS);
  for (int k = 0; k < 10; ++k) glVertex3f(-1.2f + 0.1f * k, 0.2f, -1.6f - 1.1f * k);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  const GLfloat fog_color[4] = {0.5f, 0.55f, 0.6f, 1};
  glClearColor(fog_color[0], fog_color[1], fog_color[2], 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-0.6, 0.6, -0.45, 0.45, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_FOG);
  glFogfv(GL_FOG_COLOR, fog_color);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 2);
  glFogf(GL_FOG_END, 11);
  if (harness_variant(&h, "exp")) {
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.18f);
  }
  if (harness_variant(&h, "exp2")) {
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.15f);
  }
  if (harness_variant(&h, "flat")) glShadeModel(GL_FLAT);
  if (harness_variant(&h, "lit")) {
    const GLfloat position[4] = {0.3f, 1, 0.5f, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glNormal3f(0, 1, 0);
  }
  if (harness_variant(&h, "coord")) {
    /* Explicit fog coordinates: strong on the left, none on the right. */
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 10);
    glBegin(GL_QUADS);
    glColor3f(1, 0.2f, 0.2f);
    glFogCoordf(9), glVertex3f(-2, -1, -3);
    glFogCoordf(0), glVertex3f(2, -1, -3);
    glFogCoordf(0.5f), glVertex3f(2, 1, -3);
    glFogCoordf(12), glVertex3f(-2, 1, -3);
    glEnd();
    return harness_finish(&h);
  }
  scene();
  return harness_finish(&h);
}
