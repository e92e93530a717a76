/* Multisampling with 4 samples (GL 1.3 §3.2.1, §4.1.3): polygon edges at
 * many slopes and interpenetrating triangles (coverage and depth per
 * sample), lines and points (their rectangles and squares at the samples),
 * glSampleCoverage with and without invert, alpha to coverage and alpha to
 * one, blending, and GL_MULTISAMPLE disabled (every sample takes the pixel
 * centre's coverage). The resolved image is compared.
 *
 * How each side gets its samples: Candela through its OSMesa attribute
 * OSMESA_SAMPLES_CANDELA (docs/extensions.md). Mesa's OSMesa has no such
 * attribute, so the oracle draws the same commands into a 4-sample
 * framebuffer object and resolves it into the OSMesa buffer with
 * glBlitFramebuffer (llvmpipe's sample positions are the ones Candela uses;
 * its resolve rounds the average to nearest, as Candela's).
 */
// conformance-class: filled
// conformance-case: 48x48
// conformance-case: 64x64 lines
// conformance-case: 48x48 coverage
// conformance-case: 48x48 alpha
// conformance-case: 48x48 disabled
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "harness.h"
#ifndef CONFORMANCE_ORACLE_IS_MESA
#include <GL/osmesa_candela.h>
#endif

enum { kSamples = 4 };

#ifdef CONFORMANCE_ORACLE_IS_MESA
static GLuint framebuffer;

static void begin_multisampled(Harness* h) {
  harness_begin(h);
  GLuint renderbuffers[2];
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glGenRenderbuffers(2, renderbuffers);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[0]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_RGBA8, h->width, h->height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                            renderbuffers[0]);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[1]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_DEPTH24_STENCIL8, h->width,
                                   h->height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            renderbuffers[1]);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    fprintf(stderr, "multisample framebuffer incomplete\n");
    exit(3);
  }
}

static void resolve(Harness* h) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, h->width, h->height, 0, 0, h->width, h->height, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}
#else
static void begin_multisampled(Harness* h) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_SAMPLES_CANDELA,
                            kSamples,
                            0};
  harness_begin_attributes(h, attributes);
}

static void resolve(Harness* h) {
  (void)h;
}
#endif

static void tri(float ax, float ay, float bx, float by, float cx, float cy) {
  glVertex2f(ax, ay), glVertex2f(bx, by), glVertex2f(cx, cy);
}

/* A fan of thin wedges (edges at every slope) and two triangles that
 * interpenetrate in depth. */
static void draw_triangles(float w, float h) {
  const float cx = 0.5f * w, cy = 0.5f * h;
  glBegin(GL_TRIANGLES);
  for (int k = 0; k < 24; ++k) {
    const float a0 = (float)k * 0.2618f, a1 = a0 + 0.13f;
    glColor3f(k & 1 ? 1.0f : 0.3f, (float)(k % 3) * 0.4f, k & 2 ? 0.9f : 0.2f);
    glVertex2f(cx, cy);
    glVertex2f(cx + 0.45f * w * cosf(a0), cy + 0.45f * h * sinf(a0));
    glVertex2f(cx + 0.45f * w * cosf(a1), cy + 0.45f * h * sinf(a1));
  }
  glEnd();
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_TRIANGLES);
  glColor3f(0.9f, 0.8f, 0.1f);
  glVertex3f(0.1f * w, 0.1f * h, -0.5f), glVertex3f(0.9f * w, 0.2f * h, 0.5f);
  glVertex3f(0.3f * w, 0.35f * h, 0.0f);
  glColor3f(0.1f, 0.8f, 0.9f);
  glVertex3f(0.15f * w, 0.3f * h, 0.5f), glVertex3f(0.85f * w, 0.08f * h, -0.5f);
  glVertex3f(0.7f * w, 0.33f * h, 0.0f);
  glEnd();
  glDisable(GL_DEPTH_TEST);
}

/* Lines of several widths and slopes, and points of several sizes. */
static void draw_lines_points(float w, float h) {
  static const float widths[] = {1.0f, 1.5f, 2.0f, 3.25f};
  for (int i = 0; i < 4; ++i) {
    glLineWidth(widths[i]);
    glBegin(GL_LINES);
    glColor3f(1, 0.5f, 0.2f);
    glVertex2f(2.3f, 3.1f + 6.0f * (float)i), glVertex2f(w - 3.7f, 9.4f + 9.0f * (float)i);
    glColor3f(0.3f, 1, 0.4f);
    glVertex2f(4.2f + 7.0f * (float)i, h - 2.6f), glVertex2f(9.9f + 11.0f * (float)i, 30.4f);
    glEnd();
  }
  static const float sizes[] = {1.0f, 2.0f, 3.0f, 4.5f};
  for (int i = 0; i < 4; ++i) {
    glPointSize(sizes[i]);
    glBegin(GL_POINTS);
    glColor3f(0.6f, 0.6f, 1);
    glVertex2f(8.3f + 12.0f * (float)i, h - 8.7f);
    glVertex2f(8.5f + 12.0f * (float)i, h - 16.5f);
    glEnd();
  }
}

/* glSampleCoverage: half the samples, then the other half over it. */
static void draw_coverage(float w, float h) {
  glEnable(GL_SAMPLE_COVERAGE);
  glSampleCoverage(0.5f, GL_FALSE);
  glColor3f(1, 0.2f, 0.2f);
  glBegin(GL_TRIANGLES);
  tri(2, 2, w - 2, 4, 0.5f * w, h - 3);
  glEnd();
  glSampleCoverage(0.5f, GL_TRUE);
  glColor3f(0.2f, 0.2f, 1);
  glBegin(GL_TRIANGLES);
  tri(w - 3, h - 2, 3, h - 6, 0.4f * w, 3);
  glEnd();
  glSampleCoverage(0.75f, GL_FALSE);
  glColor3f(0.2f, 1, 0.2f);
  glRectf(0.2f * w, 0.4f * h, 0.8f * w, 0.6f * h);
  glDisable(GL_SAMPLE_COVERAGE);
}

/* Alpha to coverage over a ramp of alphas, and alpha to one with blending. */
static void draw_alpha(float w, float h) {
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glBegin(GL_QUADS);
  for (int i = 0; i < 8; ++i) {
    const float x0 = (float)i * w / 8.0f, x1 = x0 + w / 8.0f;
    glColor4f(1, 0.9f, 0.3f, (float)i / 7.0f);
    glVertex2f(x0, 0), glVertex2f(x1, 0), glVertex2f(x1, 0.5f * h), glVertex2f(x0, 0.5f * h);
  }
  glEnd();
  glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(0.2f, 0.4f, 1, 0.5f);
  glBegin(GL_TRIANGLES);
  tri(1, 0.4f * h, w - 1, 0.55f * h, 0.3f * w, h - 1);
  glEnd();
  glEnable(GL_SAMPLE_ALPHA_TO_ONE);
  glColor4f(1, 0.3f, 0.6f, 0.25f);
  glBegin(GL_TRIANGLES);
  tri(w - 2, 0.6f * h, 0.6f * w, h - 2, 0.1f * w, 0.7f * h);
  glEnd();
  glDisable(GL_SAMPLE_ALPHA_TO_ONE);
  glDisable(GL_BLEND);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  begin_multisampled(&h);
  const float w = (float)h.width, ht = (float)h.height;
  glViewport(0, 0, h.width, h.height);
  glClearColor(0.05f, 0.05f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, w, 0, ht, -1, 1);
  if (harness_variant(&h, "lines")) {
    draw_lines_points(w, ht);
  } else if (harness_variant(&h, "coverage")) {
    draw_coverage(w, ht);
  } else if (harness_variant(&h, "alpha")) {
    draw_alpha(w, ht);
  } else {
    if (harness_variant(&h, "disabled")) glDisable(GL_MULTISAMPLE);
    draw_triangles(w, ht);
  }
  resolve(&h);
  return harness_finish(&h);
}
