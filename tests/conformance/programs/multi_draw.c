/* glMultiDrawArrays / glMultiDrawElements (GL 1.4 §2.8,
 * EXT_multi_draw_arrays): several triangle strips, fans, line strips and
 * points of one array in a single call, each as the glDrawArrays /
 * glDrawElements it stands for (a zero count among them draws nothing);
 * through the EXT names; and compiled into a display list, which records
 * the vertices (the arrays are changed after compiling, §5.4). */
// conformance-class: filled
// conformance-case: 96x96 arrays
// conformance-case: 96x96 elements
// conformance-case: 96x96 ext
// conformance-case: 96x96 list
// conformance-case: 96x96 mixed
#define GL_GLEXT_PROTOTYPES 1

#include "harness.h"

enum { kStrips = 4, kPerStrip = 10, kVertices = kStrips * kPerStrip };
static GLfloat positions[kVertices][2];
static GLubyte colors[kVertices][4];

static void make_strips(void) {
  for (int s = 0; s < kStrips; ++s)
    for (int k = 0; k < kPerStrip; ++k) {
      const int v = s * kPerStrip + k;
      positions[v][0] = -0.9f + 1.8f * (k / 2) / (kPerStrip / 2 - 1) + 0.05f * s;
      positions[v][1] = -0.9f + 0.45f * s + (k % 2 ? 0.35f : 0.0f) + 0.02f * k;
      colors[v][0] = (GLubyte)(60 * s + 20), colors[v][1] = (GLubyte)(25 * k);
      colors[v][2] = (GLubyte)(255 - 50 * s), colors[v][3] = 255;
    }
}

static void draw_arrays(int ext) {
  /* Strips 0 and 2 whole, strip 1 from its third vertex, strip 3 empty. */
  const GLint first[4] = {0, 2 * kPerStrip, kPerStrip + 2, 3 * kPerStrip};
  const GLsizei count[4] = {kPerStrip, kPerStrip, kPerStrip - 2, 0};
  if (ext)
    glMultiDrawArraysEXT(GL_TRIANGLE_STRIP, first, count, 4);
  else
    glMultiDrawArrays(GL_TRIANGLE_STRIP, first, count, 4);
}

static GLuint indices[kStrips][kPerStrip];
static void draw_elements(int ext) {
  for (int s = 0; s < kStrips; ++s)
    for (int k = 0; k < kPerStrip; ++k) indices[s][k] = (GLuint)(s * kPerStrip + kPerStrip - 1 - k);
  const GLsizei count[3] = {kPerStrip, 6, kPerStrip};
  const GLvoid* const lists[3] = {indices[3], indices[1], indices[0]};
  if (ext)
    glMultiDrawElementsEXT(GL_TRIANGLE_STRIP, count, GL_UNSIGNED_INT, lists, 3);
  else
    glMultiDrawElements(GL_TRIANGLE_STRIP, count, GL_UNSIGNED_INT, lists, 3);
}

static void draw_mixed(void) {
  static const GLubyte fan[2][5] = {{0, 3, 5, 7, 9}, {20, 23, 25, 27, 29}};
  const GLsizei fan_count[2] = {5, 5};
  const GLvoid* const fan_lists[2] = {fan[0], fan[1]};
  glMultiDrawElements(GL_TRIANGLE_FAN, fan_count, GL_UNSIGNED_BYTE, fan_lists, 2);
  const GLint first[3] = {10, 30, 1};
  const GLsizei count[3] = {kPerStrip, kPerStrip, 5};
  glLineWidth(2);
  glMultiDrawArrays(GL_LINE_STRIP, first, count, 2);
  glPointSize(4);
  glMultiDrawArrays(GL_POINTS, first + 2, count + 2, 1);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  make_strips();
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  int ext = harness_variant(&h, "ext");
  if (harness_variant(&h, "list")) {
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    draw_arrays(0);
    glTranslatef(0.05f, -0.05f, 0);
    draw_elements(0);
    glEndList();
    for (int v = 0; v < kVertices; ++v) positions[v][0] = -positions[v][0], colors[v][1] = 0;
    glCallList(list);
  } else if (harness_variant(&h, "mixed")) {
    draw_mixed();
  } else if (harness_variant(&h, "elements")) {
    draw_elements(0);
  } else {
    draw_arrays(ext);
    if (ext) {
      glTranslatef(0.05f, -0.05f, 0);
      draw_elements(1);
    }
  }
  return harness_finish(&h);
}
