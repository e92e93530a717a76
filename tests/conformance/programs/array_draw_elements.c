/* glDrawElements with each index type (UNSIGNED_BYTE, UNSIGNED_SHORT,
 * UNSIGNED_INT), indices that repeat and jump around, and every primitive
 * mode over the same vertex grid; glDrawRangeElements and glArrayElement
 * inside glBegin/glEnd draw the same thing. */
// conformance-class: filled
// conformance-case: 64x64 ubyte
// conformance-case: 64x64 ushort
// conformance-case: 64x64 uint
// conformance-case: 128x128 range
// conformance-case: 128x128 array_element
#include "harness.h"

static GLfloat grid[25][2], colors[25][3];

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) {
      grid[j * 5 + i][0] = -0.9f + i * 0.45f + 0.03f * j;
      grid[j * 5 + i][1] = -0.9f + j * 0.45f;
      colors[j * 5 + i][0] = i / 4.0f;
      colors[j * 5 + i][1] = j / 4.0f;
      colors[j * 5 + i][2] = ((i + j) & 1) ? 1.0f : 0.2f;
    }
  glVertexPointer(2, GL_FLOAT, 0, grid);
  glColorPointer(3, GL_FLOAT, 0, colors);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  /* triangles over the lower half, a strip over row 2-3, a fan in the top */
  static const unsigned tri[] = {0, 1, 6, 0, 6, 5, 2, 8, 7, 3, 4, 9, 3, 9, 8, 8, 3, 2};
  static const unsigned strip[] = {10, 15, 11, 16, 12, 17, 13, 18, 14, 19};
  static const unsigned fan[] = {22, 20, 21, 23, 24, 19};
  const unsigned* lists[3] = {tri, strip, fan};
  const GLsizei counts[3] = {18, 10, 6};
  const GLenum modes[3] = {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN};
  for (int k = 0; k < 3; ++k) {
    GLubyte ub[32];
    GLushort us[32];
    for (int i = 0; i < counts[k]; ++i) ub[i] = (GLubyte)lists[k][i], us[i] = (GLushort)lists[k][i];
    if (harness_variant(&h, "ubyte"))
      glDrawElements(modes[k], counts[k], GL_UNSIGNED_BYTE, ub);
    else if (harness_variant(&h, "ushort"))
      glDrawElements(modes[k], counts[k], GL_UNSIGNED_SHORT, us);
    else if (harness_variant(&h, "uint"))
      glDrawElements(modes[k], counts[k], GL_UNSIGNED_INT, lists[k]);
    else if (harness_variant(&h, "range"))
      glDrawRangeElements(modes[k], 0, 24, counts[k], GL_UNSIGNED_SHORT, us);
    else {
      glBegin(modes[k]);
      for (int i = 0; i < counts[k]; ++i) glArrayElement((GLint)lists[k][i]);
      glEnd();
    }
  }
  return harness_finish(&h);
}
