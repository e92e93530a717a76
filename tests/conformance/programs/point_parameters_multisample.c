/* glPointParameter under multisampling (GL 1.4 §3.3 with §3.2.1): attenuated
 * points of several sizes and distances, some thinner than the fade
 * threshold, in a 4-sample framebuffer, blended. §3.3 lets an
 * implementation fade such points (alpha × (size / threshold)²); llvmpipe
 * does not, nor does Candela, so both draw them at their derived size.
 *
 * The samples: Candela's through OSMESA_SAMPLES_CANDELA, the oracle's
 * through a 4-sample framebuffer object resolved into the OSMesa buffer
 * (as multisample.c). Points lie on the eye axis, each moved to its cell by
 * its own projection (Mesa's |z_eye| is the distance there; see
 * point_parameters.c). GL_POINT_SMOOTH is left out: under multisampling
 * llvmpipe draws smooth points as squares, Candela as the disc of §3.3.3,
 * whatever their size. */
// conformance-class: filled
// conformance-case: 96x64
#define GL_GLEXT_PROTOTYPES 1
#include <math.h>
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
  GLuint renderbuffer;
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glGenRenderbuffers(1, &renderbuffer);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_RGBA8, h->width, h->height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffer);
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
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_SAMPLES_CANDELA, kSamples, 0};
  harness_begin_attributes(h, attributes);
}

static void resolve(Harness* h) {
  (void)h;
}
#endif

enum { kColumns = 6, kRows = 3 };
static const float kSize[kRows] = {3.1f, 7.3f, 12.6f};
static const float kDistance[kColumns] = {0.8f, 1.4f, 2.3f, 3.3f, 4.6f, 6.1f};

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  begin_multisampled(&h);
  glViewport(0, 0, h.width, h.height);
  glClearColor(0.05f, 0.05f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const GLfloat quadratic[3] = {0.1f, 0, 1};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 6);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (int j = 0; j < kRows; ++j) {
    glPointSize(kSize[j]);
    for (int i = 0; i < kColumns; ++i) {
      /* Cell centres off the pixel grid by a quarter pixel. */
      const float cx = -1 + (2.0f * i + 1) / kColumns + 0.5f / h.width;
      const float cy = -1 + (2.0f * j + 1) / kRows + 0.5f / h.height;
      const GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0.1f, 0, cx, cy, 0, 1};
      glMatrixMode(GL_PROJECTION);
      glLoadMatrixf(m);
      glMatrixMode(GL_MODELVIEW);
      glColor4f(1, 0.5f + 0.1f * i, 0.3f + 0.3f * j, 0.9f);
      glBegin(GL_POINTS);
      glVertex3f(0, 0, -kDistance[i]);
      glEnd();
    }
  }
  resolve(&h);
  return harness_finish(&h);
}
