/* glDrawArrays with glVertexPointer/glColorPointer in several sizes, types
 * and strides (tightly packed, padded, interleaved in a struct), a non-zero
 * `first`, and client state toggled between draws (a disabled colour array
 * leaves the current colour in force). */
// conformance-class: filled
// conformance-case: 64x64 float
// conformance-case: 64x64 types
// conformance-case: 120x90 stride
// conformance-case: 120x90 disabled
#include "harness.h"

typedef struct {
  GLubyte rgba[4];
  float pad;
  GLshort xy[2];
} PackedVertex;

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  if (harness_variant(&h, "float")) {
    static const GLfloat v[] = {-9,    -9,   0.5f, 0.5f, -0.9f, -0.9f, 0.1f, -0.9f,
                                -0.4f, 0.1f, 0.1f, 0.0f, 0.9f,  0.2f,  0.5f, 0.9f};
    static const GLfloat c[] = {0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0,
                                0, 0, 1, 1, 1, 0, 0, 1, 1, 1, 0, 1};
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColorPointer(3, GL_FLOAT, 0, c);
    glDrawArrays(GL_TRIANGLES, 2, 6); /* first = 2 skips the bogus vertices */
  } else if (harness_variant(&h, "types")) {
    static const GLshort vs[] = {-30, -30, 0, -30, -15, 0};
    static const GLint vi[] = {0, 0, 1, 30, 0, 1, 15, 30, 1};
    static const GLdouble vd[] = {-30, 5, 0, 1, 0, 5, 0, 1, -15, 30, 0, 1};
    static const GLubyte cub[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255};
    static const GLushort cus[] = {65535, 65535, 0, 0, 65535, 65535, 65535, 0, 65535};
    static const GLdouble cd[] = {1, 0.5, 0, 1, 0.5, 1, 0, 1, 0.2, 0.2, 0.2, 1};
    glMatrixMode(GL_PROJECTION);
    glOrtho(-32, 32, -32, 32, -2, 2);
    glVertexPointer(2, GL_SHORT, 0, vs);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, cub);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glVertexPointer(3, GL_INT, 0, vi);
    glColorPointer(3, GL_UNSIGNED_SHORT, 0, cus);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glVertexPointer(4, GL_DOUBLE, 0, vd);
    glColorPointer(4, GL_DOUBLE, 0, cd);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  } else {
    PackedVertex pv[6] = {{{255, 0, 0, 255}, 0, {-90, -90}}, {{0, 255, 0, 255}, 0, {90, -80}},
                          {{0, 0, 255, 255}, 0, {-80, 90}},  {{255, 255, 0, 255}, 0, {90, -60}},
                          {{0, 255, 255, 255}, 0, {85, 90}}, {{255, 0, 255, 255}, 0, {-60, 85}}};
    glMatrixMode(GL_PROJECTION);
    glOrtho(-100, 100, -100, 100, -1, 1);
    glVertexPointer(2, GL_SHORT, sizeof(PackedVertex), pv[0].xy);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(PackedVertex), pv[0].rgba);
    if (harness_variant(&h, "disabled")) {
      glColor3f(0.3f, 0.6f, 0.9f);
      glDisableClientState(GL_COLOR_ARRAY);
    }
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
  }
  return harness_finish(&h);
}
