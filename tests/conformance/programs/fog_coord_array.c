/* The fog coordinate array (GL 1.4 §2.8, §3.10, EXT_fog_coord):
 * glFogCoordPointer of GL_FLOAT and GL_DOUBLE, tight and strided, with
 * GL_FOG_COORD_SRC = GL_FOG_COORD under GL_LINEAR and GL_EXP fog, drawn by
 * glDrawArrays, glDrawElements and glArrayElement, compiled into a display
 * list (the array is read at compile time), and disabled again (the current
 * fog coordinate, which glArrayElement set, is used). Fog coordinates are
 * non-negative: Mesa uses |c| where the spec uses c (see fog.c). */
// conformance-class: filled
// conformance-case: 96x96
// conformance-case: 96x96 double
// conformance-case: 96x96 exp
// conformance-case: 96x96 list
// conformance-case: 96x96 elements
#define GL_GLEXT_PROTOTYPES 1

#include "harness.h"

enum { kColumns = 8, kRows = 5, kVertices = kColumns * kRows };
static GLfloat positions[kVertices][2];
static GLubyte colors[kVertices][3];
static GLfloat fog_float[kVertices];
static GLdouble fog_double[kVertices][2]; /* a stride of two doubles */
static GLushort strips[kRows - 1][2 * kColumns];

static void make_grid(void) {
  for (int j = 0; j < kRows; ++j)
    for (int i = 0; i < kColumns; ++i) {
      const int v = j * kColumns + i;
      positions[v][0] = -0.9f + 1.8f * i / (kColumns - 1);
      positions[v][1] = -0.9f + 1.8f * j / (kRows - 1);
      colors[v][0] = (GLubyte)(255 - 20 * i), colors[v][1] = (GLubyte)(60 * j),
      colors[v][2] = (GLubyte)(30 * i);
      fog_float[v] = 0.15f * i + 0.1f * j * (i % 3);
      fog_double[v][0] = 1.2 - 0.13 * i + 0.05 * j;
      fog_double[v][1] = -99; /* never read */
    }
  for (int j = 0; j + 1 < kRows; ++j)
    for (int i = 0; i < kColumns; ++i) {
      strips[j][2 * i] = (GLushort)((j + 1) * kColumns + i);
      strips[j][2 * i + 1] = (GLushort)(j * kColumns + i);
    }
}

static void draw_grid(int elements) {
  for (int j = 0; j + 1 < kRows; ++j) {
    if (elements || j % 2 == 0) {
      glDrawElements(GL_TRIANGLE_STRIP, 2 * kColumns, GL_UNSIGNED_SHORT, strips[j]);
    } else {
      glBegin(GL_TRIANGLE_STRIP);
      for (int i = 0; i < 2 * kColumns; ++i) glArrayElement(strips[j][i]);
      glEnd();
    }
  }
  glPointSize(4);
  glDrawArrays(GL_POINTS, 0, kColumns);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  const GLfloat fog_color[4] = {0.6f, 0.65f, 0.7f, 1};
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  make_grid();
  glEnable(GL_FOG);
  glFogfv(GL_FOG_COLOR, fog_color);
  glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  if (harness_variant(&h, "exp")) {
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 1.3f);
  } else {
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.1f);
    glFogf(GL_FOG_END, 1.4f);
  }
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, colors);
  if (harness_variant(&h, "double"))
    glFogCoordPointer(GL_DOUBLE, 2 * sizeof(GLdouble), fog_double);
  else
    glFogCoordPointerEXT(GL_FLOAT, 0, fog_float);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnableClientState(GL_FOG_COORD_ARRAY);
  if (harness_variant(&h, "list")) {
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    draw_grid(0);
    glEndList();
    for (int v = 0; v < kVertices; ++v) fog_float[v] = 0;
    glCallList(list);
  } else {
    draw_grid(harness_variant(&h, "elements"));
  }
  /* Disabled: the current fog coordinate for a row of points on top. */
  glDisableClientState(GL_FOG_COORD_ARRAY);
  glPointSize(6);
  glDrawArrays(GL_POINTS, kVertices - kColumns, kColumns);
  glFogCoordf(0.2f);
  glDrawArrays(GL_POINTS, 2 * kColumns, kColumns);
  return harness_finish(&h);
}
