/* Lit vertex arrays (spec 2.1 §2.8): a sphere as normal and vertex arrays
 * drawn with glDrawElements, glDrawArrays and glArrayElement, with a colour
 * array under GL_COLOR_MATERIAL, GL_N3F_V3F interleaved arrays, a normal
 * array of bytes (normalised to [-1, 1]), and the current normal when the
 * normal array is off. */
// conformance-class: filled
// conformance-case: 64x64 elements
// conformance-case: 128x128 elements
// conformance-case: 96x96 arrays
// conformance-case: 128x96 color_material
// conformance-case: 96x96 interleaved
// conformance-case: 128x128 byte_normals
// conformance-case: 96x96 no_normal_array
#include <math.h>

#include "harness.h"
#include "lit_mesh.h"

enum { kSlices = 20, kStacks = 12, kVertices = (kSlices + 1) * (kStacks + 1) };
static GLfloat positions[kVertices][3], normals[kVertices][3], colours[kVertices][4];
static GLfloat interleaved[kVertices][6];
static GLbyte byte_normals[kVertices][3];
static GLushort indices[kStacks][2 * (kSlices + 1)];

static void build(void) {
  for (int j = 0; j <= kStacks; ++j) {
    for (int i = 0; i <= kSlices; ++i) {
      const int k = j * (kSlices + 1) + i;
      const double u = -2 * LIT_PI * i / kSlices, v = -LIT_PI / 2 + LIT_PI * j / kStacks;
      const float n[3] = {(float)(cos(v) * cos(u)), (float)sin(v), (float)(cos(v) * sin(u))};
      for (int c = 0; c < 3; ++c) {
        normals[k][c] = n[c];
        positions[k][c] = 0.7f * n[c];
        interleaved[k][c] = n[c];
        interleaved[k][3 + c] = 0.7f * n[c];
        byte_normals[k][c] = (GLbyte)lrint(n[c] * 127);
      }
      colours[k][0] = 0.5f + 0.5f * n[0], colours[k][1] = 0.5f + 0.5f * n[1];
      colours[k][2] = 0.8f, colours[k][3] = 1;
    }
  }
  for (int j = 0; j < kStacks; ++j) {
    for (int i = 0; i <= kSlices; ++i) {
      indices[j][2 * i] = (GLushort)((j + 1) * (kSlices + 1) + i);
      indices[j][2 * i + 1] = (GLushort)(j * (kSlices + 1) + i);
    }
  }
}

static void draw_sphere_elements(void) {
  for (int j = 0; j < kStacks; ++j)
    glDrawElements(GL_QUAD_STRIP, 2 * (kSlices + 1), GL_UNSIGNED_SHORT, indices[j]);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  build();
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1.5f, 0);
  lit_material4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, positions);
  glNormalPointer(GL_FLOAT, 0, normals);
  glTranslatef(-1, 0, -4);
  if (harness_variant(&h, "arrays")) {
    glDrawArrays(GL_POINTS, 0, 0);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, kSlices + 1); /* a degenerate strip along the pole */
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 2 * (kSlices + 1); ++i) glArrayElement(indices[kStacks / 2][i]);
    glEnd();
    glTranslatef(0, 0.3f, 0);
  } else if (harness_variant(&h, "color_material")) {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, colours);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
  } else if (harness_variant(&h, "interleaved")) {
    glInterleavedArrays(GL_N3F_V3F, 0, interleaved);
  } else if (harness_variant(&h, "byte_normals")) {
    glNormalPointer(GL_BYTE, 0, byte_normals);
  } else if (harness_variant(&h, "no_normal_array")) {
    glDisableClientState(GL_NORMAL_ARRAY);
    glNormal3f(0.3f, 0.5f, 0.8f);
  }
  draw_sphere_elements();
  glTranslatef(2, 0, 0);
  glRotatef(40, 1, 0, 0);
  draw_sphere_elements();
  return harness_finish(&h);
}
