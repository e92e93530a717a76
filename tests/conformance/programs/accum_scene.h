/* Shared by the accum_*.c programs: a context with an accumulation buffer,
 * a subpixel-jittered perspective frustum (the Red Book's accFrustum idea:
 * shift the window by a fraction of a pixel, and the eye by an offset that
 * cancels at the focal plane) and a small scene of thin triangles and
 * quads at several depths, whose edges show every pass of the sum. */
#ifndef CANDELA_CONFORMANCE_ACCUM_SCENE_H
#define CANDELA_CONFORMANCE_ACCUM_SCENE_H

#include "harness.h"

/* harness_begin, then the same buffer on a context with 16 accumulation bits. */
static inline void accum_begin(Harness* h) {
  harness_begin(h);
  OSMesaDestroyContext(h->context);
  h->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
  if (!h->context ||
      !OSMesaMakeCurrent(h->context, h->buffer, GL_UNSIGNED_BYTE, h->width, h->height)) {
    fprintf(stderr, "no context with an accumulation buffer\n");
    exit(3);
  }
}

/* Jitter k of n in (-0.5, 0.5)²: a golden-ratio lattice (any fixed set of
 * well spread offsets will do; both implementations get the same ones). */
static inline void accum_jitter(int k, int n, float* dx, float* dy) {
  float g = (float)k * 0.6180340f + 0.5f;
  *dx = ((float)k + 0.5f) / (float)n - 0.5f;
  *dy = g - (float)(int)g - 0.5f;
}

/* glFrustum for a 60° view of aspect w/h, the window shifted by (pixel_dx,
 * pixel_dy) pixels and the eye by (eye_dx, eye_dy) with the focal plane at
 * distance `focus` kept fixed. */
static inline void accum_frustum(const Harness* h, float pixel_dx, float pixel_dy, float eye_dx,
                                 float eye_dy, float focus) {
  const float near_z = 1.0f, far_z = 20.0f;
  const float top = 0.57735f * near_z, right = top * (float)h->width / (float)h->height;
  const float sx = pixel_dx * 2.0f * right / (float)h->width + eye_dx * near_z / focus;
  const float sy = pixel_dy * 2.0f * top / (float)h->height + eye_dy * near_z / focus;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-right - sx, right - sx, -top - sy, top - sy, near_z, far_z);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(-eye_dx, -eye_dy, 0.0f);
}

/* Thin slivers in a fan and three quads at depths 3, 5 and 9, flat colours. */
static inline void accum_draw_scene(float angle) {
  glPushMatrix();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glRotatef(angle, 0.0f, 0.0f, 1.0f);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 12; ++i) {
    const float a = (float)i * 0.5235988f;
    const float c = (float)(i % 3 == 0), g = (float)(i % 3 == 1);
    glColor3f(0.3f + 0.7f * c, 0.3f + 0.7f * g, 1.0f - 0.5f * c);
    glVertex3f(0.0f, 0.0f, 0.0f);
    glVertex3f(2.0f * cosf(a), 2.0f * sinf(a), 0.0f);
    glVertex3f(2.0f * cosf(a + 0.12f), 2.0f * sinf(a + 0.12f), 0.0f);
  }
  glEnd();
  glPopMatrix();
  glBegin(GL_QUADS);
  glColor3f(0.9f, 0.8f, 0.1f);
  glVertex3f(-1.6f, -1.3f, -3.0f);
  glVertex3f(-0.7f, -1.5f, -3.0f);
  glVertex3f(-0.6f, -0.4f, -3.0f);
  glVertex3f(-1.5f, -0.5f, -3.0f);
  glColor3f(0.1f, 0.8f, 0.4f);
  glVertex3f(1.0f, 0.5f, -9.0f);
  glVertex3f(4.0f, 1.0f, -9.0f);
  glVertex3f(3.5f, 3.8f, -9.0f);
  glVertex3f(0.8f, 3.1f, -9.0f);
  glEnd();
}

#endif
