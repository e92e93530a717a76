/* The secondary colour and the colour sum with lighting off (GL 1.4 §2.7,
 * §3.9, EXT_secondary_color): glSecondaryColor3* per vertex, and
 * glSecondaryColorPointer arrays, added after texturing (GL_MODULATE and
 * GL_REPLACE over a checker) when GL_COLOR_SUM is on; smooth and flat
 * shading; immediate mode, vertex arrays (glDrawArrays, glDrawElements,
 * glArrayElement), display lists; untextured triangles, lines and points
 * with the sum; GL_COLOR_SUM off (no sum); and lighting on, where the
 * secondary colour is the lit one (zero under GL_SINGLE_COLOR) and
 * glSecondaryColor's is unused; and fog over the sum (§3.10 comes after
 * §3.9), from per-vertex fog coordinates, with colours halved so that no
 * sum exceeds 1: §3.9 clamps the sum before fog, and Mesa 22.3 does not
 * (it fogs a sum of 1.5 as 1.5), nor does it clamp a secondary colour over
 * 1 there; the spec's clamp is Candela's pipeline tests'
 * (vertex_stage_color_sum_test). */
// conformance-class: filled
// conformance-case: 96x96
// conformance-case: 96x96 replace
// conformance-case: 96x96 flat
// conformance-case: 96x96 arrays
// conformance-case: 96x96 list
// conformance-case: 96x96 ext
// conformance-case: 96x96 untextured
// conformance-case: 96x96 off
// conformance-case: 96x96 lit
// conformance-case: 96x96 fog
#define GL_GLEXT_PROTOTYPES 1

#include "harness.h"
#include "texture_common.h"

static void checker_texture(void) {
  static const GLubyte dark[3] = {30, 40, 100}, light[3] = {150, 120, 50};
  static GLubyte texels[4 * 16 * 16];
  texture_checker(texels, 16, 16, 4, dark, light);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

/* A 4 x 3 grid of quads as triangle strips, each vertex with its own
 * primary and secondary colour (the secondary ones over 1 in places, and
 * integer forms, so clamping and normalisation show). */
enum { kColumns = 5, kRows = 4, kVertices = kColumns * kRows };
static GLfloat positions[kVertices][2], texcoords[kVertices][2], primaries[kVertices][4];
static GLubyte secondaries[kVertices][3];
static GLushort strip_indices[kRows - 1][2 * kColumns];

static void make_grid(void) {
  for (int j = 0; j < kRows; ++j)
    for (int i = 0; i < kColumns; ++i) {
      const int v = j * kColumns + i;
      positions[v][0] = -0.9f + 1.8f * i / (kColumns - 1);
      positions[v][1] = -0.9f + 1.8f * j / (kRows - 1);
      texcoords[v][0] = (float)i / (kColumns - 1);
      texcoords[v][1] = (float)j / (kRows - 1);
      primaries[v][0] = 0.5f + 0.5f * (i % 2), primaries[v][1] = 0.4f + 0.2f * j;
      primaries[v][2] = 1.0f - 0.2f * i, primaries[v][3] = 1;
      secondaries[v][0] = (GLubyte)(40 * i), secondaries[v][1] = (GLubyte)(200 - 50 * j);
      secondaries[v][2] = (GLubyte)((v * 37) % 256);
    }
  for (int j = 0; j + 1 < kRows; ++j)
    for (int i = 0; i < kColumns; ++i) {
      strip_indices[j][2 * i] = (GLushort)((j + 1) * kColumns + i);
      strip_indices[j][2 * i + 1] = (GLushort)(j * kColumns + i);
    }
}

static int halved; /* the fog variant: every sum at most 1 */

static void immediate_vertex(int v, int ext) {
  glColor4fv(primaries[v]);
  if (halved) {
    glColor4f(0.5f * primaries[v][0], 0.5f * primaries[v][1], 0.5f * primaries[v][2], 1);
    glSecondaryColor3f(secondaries[v][0] / 510.0f, secondaries[v][1] / 510.0f,
                       secondaries[v][2] / 510.0f);
  } else if (ext)
    glSecondaryColor3ubvEXT(secondaries[v]);
  else if (v % 3 == 0)
    glSecondaryColor3ubv(secondaries[v]);
  else if (v % 3 == 1)
    glSecondaryColor3f(secondaries[v][0] / 255.0f, secondaries[v][1] / 255.0f,
                       secondaries[v][2] / 127.5f); /* blue over 1: clamped */
  else
    glSecondaryColor3us((GLushort)(secondaries[v][0] * 257), (GLushort)(secondaries[v][1] * 257),
                        (GLushort)(secondaries[v][2] * 257));
  glTexCoord2fv(texcoords[v]);
  glFogCoordf(0.1f * (float)(v % 7));
  glVertex2fv(positions[v]);
}

static void immediate_grid(int ext) {
  for (int j = 0; j + 1 < kRows; ++j) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 2 * kColumns; ++i) immediate_vertex(strip_indices[j][i], ext);
    glEnd();
  }
}

static void array_grid(void) {
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glTexCoordPointer(2, GL_FLOAT, 0, texcoords);
  glColorPointer(4, GL_FLOAT, 0, primaries);
  glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 0, secondaries);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
  glDrawElements(GL_TRIANGLE_STRIP, 2 * kColumns, GL_UNSIGNED_SHORT, strip_indices[0]);
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < 2 * kColumns; ++i) glArrayElement(strip_indices[1][i]);
  glEnd();
  /* The last row from a second, float array with a stride. */
  static GLfloat float_secondaries[kVertices][4];
  for (int v = 0; v < kVertices; ++v)
    for (int c = 0; c < 3; ++c)
      float_secondaries[v][c] = secondaries[(v + 7) % kVertices][c] / 255.0f;
  glSecondaryColorPointer(3, GL_FLOAT, 4 * sizeof(GLfloat), float_secondaries);
  glDrawElements(GL_TRIANGLE_STRIP, 2 * kColumns, GL_UNSIGNED_SHORT, strip_indices[2]);
  glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
  /* Disabled: the current secondary colour (the last glArrayElement's). */
  glDrawArrays(GL_POINTS, 0, kVertices);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

static void lines_and_points(void) {
  glLineWidth(3);
  glBegin(GL_LINES);
  glColor3f(0.2f, 0.2f, 0.6f), glSecondaryColor3f(0.7f, 0.1f, 0), glVertex2f(-0.95f, 0.95f);
  glColor3f(0.6f, 0.2f, 0.2f), glSecondaryColor3f(0, 0.6f, 0.3f), glVertex2f(0.95f, 0.8f);
  glEnd();
  glPointSize(5);
  glBegin(GL_POINTS);
  for (int k = 0; k < 6; ++k)
    glColor3f(0.1f * k, 0.2f, 0.3f), glSecondaryColor3f(0.5f, 0.1f * k, 0.4f),
        glVertex2f(-0.8f + 0.3f * k, -0.95f);
  glEnd();
}

static void lit(void) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  const GLfloat position[4] = {0.3f, 0.5f, 1, 0}, white[4] = {1, 1, 1, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 8);
  glNormal3f(0, 0, 1);
  immediate_grid(0); /* GL_SINGLE_COLOR: no secondary colour */
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glTranslatef(0.3f, 0.3f, 0);
  glScalef(0.5f, 0.5f, 1);
  immediate_grid(0); /* the specular one, not glSecondaryColor's */
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  make_grid();
  if (!harness_variant(&h, "untextured")) {
    checker_texture();
    glEnable(GL_TEXTURE_2D);
  }
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE,
            harness_variant(&h, "replace") ? GL_REPLACE : GL_MODULATE);
  if (!harness_variant(&h, "off")) glEnable(GL_COLOR_SUM);
  if (harness_variant(&h, "flat")) glShadeModel(GL_FLAT);
  if (harness_variant(&h, "fog")) {
    halved = 1;
    const GLfloat fog_color[4] = {0.2f, 0.3f, 0.5f, 1};
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 0.8f);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  }
  if (harness_variant(&h, "arrays")) {
    array_grid();
  } else if (harness_variant(&h, "list")) {
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    immediate_grid(0);
    lines_and_points();
    glEndList();
    glSecondaryColor3f(1, 1, 1); /* replaced by the list's */
    glCallList(list);
  } else if (harness_variant(&h, "lit")) {
    lit();
  } else {
    immediate_grid(harness_variant(&h, "ext"));
    lines_and_points();
  }
  return harness_finish(&h);
}
