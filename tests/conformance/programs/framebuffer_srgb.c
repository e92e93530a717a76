/* Gamma-correct output (EXT_framebuffer_sRGB): with GL_FRAMEBUFFER_SRGB on,
 * an sRGB-capable framebuffer stores R, G and B sRGB-encoded (alpha as is),
 * the clear colour included, and blending decodes the destination, blends
 * in linear and encodes again; with it off, colours are stored as given.
 * Drawn: a clear, Gouraud ramps (interpolated in linear, then encoded),
 * blended triangles over them, and a band drawn with the flag off.
 *
 * How each side gets an sRGB framebuffer: Candela through its OSMesa
 * attribute OSMESA_SRGB_CANDELA (docs/extensions.md). Mesa's OSMesa has no
 * such attribute, so the oracle draws the same commands into a
 * GL_SRGB8_ALPHA8 framebuffer object and copies it, unconverted (the flag
 * off), into the OSMesa buffer with glBlitFramebuffer.
 */
// conformance-class: filled
// conformance-case: 48x32
// conformance-case: 64x64 blend
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "harness.h"
#ifndef CONFORMANCE_ORACLE_IS_MESA
#include <GL/osmesa_candela.h>
#endif

#ifdef CONFORMANCE_ORACLE_IS_MESA
static GLuint framebuffer;

static void begin_srgb(Harness* h) {
  harness_begin(h);
  GLuint renderbuffer;
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glGenRenderbuffers(1, &renderbuffer);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_SRGB8_ALPHA8, h->width, h->height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffer);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    fprintf(stderr, "sRGB framebuffer incomplete\n");
    exit(3);
  }
}

static void copy_out(Harness* h) {
  glDisable(GL_FRAMEBUFFER_SRGB);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, h->width, h->height, 0, 0, h->width, h->height, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}
#else
static void begin_srgb(Harness* h) {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_SRGB_CANDELA, 1, 0};
  harness_begin_attributes(h, attributes);
}

static void copy_out(Harness* h) {
  (void)h;
}
#endif

static void ramp(float y0, float y1, float r, float g, float b) {
  glBegin(GL_QUADS);
  glColor4f(0, 0, 0, 1);
  glVertex2f(0, y0);
  glColor4f(r, g, b, 0.5f);
  glVertex2f(1, y0), glVertex2f(1, y1);
  glColor4f(0, 0, 0, 1);
  glVertex2f(0, y1);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  begin_srgb(&h);
  glViewport(0, 0, h.width, h.height);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 1, 0, 1, -1, 1);
  glEnable(GL_FRAMEBUFFER_SRGB);
  glClearColor(0.5f, 0.25f, 0.1f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  ramp(0.05f, 0.3f, 1, 1, 1);
  ramp(0.35f, 0.55f, 1, 0.4f, 0.1f);
  glDisable(GL_FRAMEBUFFER_SRGB);
  ramp(0.6f, 0.7f, 0.2f, 0.6f, 1);
  glEnable(GL_FRAMEBUFFER_SRGB);
  if (harness_variant(&h, "blend")) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0.1f, 0.1f, 0.5f);
    glVertex2f(0.1f, 0.1f), glVertex2f(0.9f, 0.2f), glVertex2f(0.5f, 0.95f);
    glColor4f(0.1f, 0.3f, 1, 0.25f);
    glVertex2f(0.9f, 0.9f), glVertex2f(0.05f, 0.8f), glVertex2f(0.3f, 0.02f);
    glEnd();
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4f(0.1f, 0.1f, 0.1f, 0.1f);
    glRectf(0.6f, 0.0f, 0.95f, 0.5f);
  }
  copy_out(&h);
  return harness_finish(&h);
}
