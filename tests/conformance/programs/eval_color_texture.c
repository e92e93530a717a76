/* Colour and texture-coordinate maps (spec 1.5 §5.1): a flat patch whose
 * colours come from MAP2_COLOR_4 ("color2"); a checker texture mapped by
 * MAP2_TEXTURE_COORD_2 over a curved patch (the Red Book's texturesurf,
 * "texture2"); MAP2_TEXTURE_COORD_1 and _3 enabled together with _2, where
 * only the map of most coordinates, _3, is evaluated ("texture_precedence",
 * r selects a texture row through the texture matrix); MAP1_COLOR_4 and
 * MAP1_TEXTURE_COORD_1 along thick curves ("curve1"); and an evaluated
 * colour feeding
 * GL_COLOR_MATERIAL under lighting ("color_material"). */
// conformance-class: filled
// conformance-case: 96x96 color2
// conformance-case: 128x128 color2
// conformance-case: 128x128 texture2
// conformance-case: 128x128 texture_precedence
// conformance-case: 128x96 curve1
// conformance-case: 128x128 color_material
#include "harness.h"

static const GLfloat kSquare[2][2][3] = {{{-0.9f, -0.9f, 0}, {-0.9f, 0.9f, 0}},
                                         {{0.9f, -0.9f, 0}, {0.9f, 0.9f, 0}}};

/* A 4 × 4 texture of smooth colours, filtered linearly (the curves). */
static void smooth_texture_2d(void) {
  static GLubyte texels[4][4][4];
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      texels[y][x][0] = (GLubyte)(40 + 70 * x);
      texels[y][x][1] = (GLubyte)(40 + 70 * y);
      texels[y][x][2] = (GLubyte)(((x + y) & 1) ? 220 : 60);
      texels[y][x][3] = 255;
    }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
}

/* An 8 × 8 checker, sampled nearest: its edges show the texture
 * coordinates sharply. */
static void checker_texture_2d(void) {
  static GLubyte texels[8][8][4];
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const int on = (x + y) & 1;
      texels[y][x][0] = on ? 250 : 30;
      texels[y][x][1] = on ? 200 : 60;
      texels[y][x][2] = on ? 40 : 160;
      texels[y][x][3] = 255;
    }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
}

static void color2(void) {
  const GLfloat colors[2][3][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}},
                                   {{1, 1, 0, 1}, {0, 1, 1, 1}, {1, 0, 1, 1}}};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &kSquare[0][0][0]);
  glMap2f(GL_MAP2_COLOR_4, 0, 1, 12, 2, 0, 1, 4, 3, &colors[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_COLOR_4);
  glMapGrid2f(24, 0, 1, 24, 0, 1);
  glEvalMesh2(GL_FILL, 0, 24, 0, 24);
}

static void texture2(void) {
  GLfloat points[4][4][3];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      points[i][j][0] = -0.9f + 0.6f * (float)i;
      points[i][j][1] = -0.9f + 0.6f * (float)j;
      points[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 0.8f : -0.2f;
    }
  const GLfloat texcoords[2][2][2] = {{{0, 0}, {0, 2}}, {{2, 0}, {2, 2}}};
  checker_texture_2d();
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, &points[0][0][0]);
  glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 4, 2, 0, 1, 2, 2, &texcoords[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_TEXTURE_COORD_2);
  glMapGrid2f(20, 0, 1, 20, 0, 1);
  glRotatef(-35, 1, 0, 0);
  glEvalMesh2(GL_FILL, 0, 20, 0, 20);
}

static void texture_precedence(void) {
  /* Four rows of one colour each, at t = 0.125, 0.375, 0.625, 0.875; the
   * texture matrix moves r into t, so the rows show which map ran. */
  static GLubyte texels[4][2][4];
  const GLubyte row_colors[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}};
  for (int t = 0; t < 4; ++t)
    for (int s = 0; s < 2; ++s) {
      texels[t][s][0] = row_colors[t][0];
      texels[t][s][1] = row_colors[t][1];
      texels[t][s][2] = row_colors[t][2];
      texels[t][s][3] = 255;
    }
  const GLfloat r_to_t[16] = {1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  glMatrixMode(GL_TEXTURE);
  glLoadMatrixf(r_to_t);
  glMatrixMode(GL_MODELVIEW);
  /* r runs 0.05 → 0.95 along u in TEXTURE_COORD_3 (four bands); the 1- and
   * 2-coordinate maps would give r = 0, the red row, everywhere. */
  const GLfloat tc1[2] = {0.9f, 0.1f};
  const GLfloat tc2[2][2] = {{0.5f, 0.9f}, {0.5f, 0.9f}};
  const GLfloat tc3[2][3] = {{0.5f, 0.5f, 0.05f}, {0.5f, 0.5f, 0.95f}};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &kSquare[0][0][0]);
  glMap2f(GL_MAP2_TEXTURE_COORD_1, 0, 1, 1, 2, 0, 1, 1, 1, tc1);
  glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 2, 2, 0, 1, 2, 1, &tc2[0][0]);
  glMap2f(GL_MAP2_TEXTURE_COORD_3, 0, 1, 3, 2, 0, 1, 3, 1, &tc3[0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_TEXTURE_COORD_1);
  glEnable(GL_MAP2_TEXTURE_COORD_2);
  glEnable(GL_MAP2_TEXTURE_COORD_3);
  glMapGrid2f(16, 0, 1, 4, 0, 1);
  glEvalMesh2(GL_FILL, 0, 16, 0, 4);
}

static void curve1(void) {
  const GLfloat points[3][3] = {{-0.9f, -0.6f, 0}, {0, 1.2f, 0}, {0.9f, -0.6f, 0}};
  const GLfloat colors[2][4] = {{1, 0.2f, 0.2f, 1}, {0.2f, 0.4f, 1, 1}};
  const GLfloat s[2] = {0, 1};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 3, &points[0][0]);
  glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, &colors[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_COLOR_4);
  glMapGrid1f(32, 0, 1);
  glLineWidth(5);
  glEvalMesh1(GL_LINE, 0, 32);
  /* Lower: the texture's s from MAP1_TEXTURE_COORD_1 (t = 0, q = 1). */
  glDisable(GL_MAP1_COLOR_4);
  smooth_texture_2d();
  glMap1f(GL_MAP1_TEXTURE_COORD_1, 0, 1, 1, 2, s);
  glEnable(GL_MAP1_TEXTURE_COORD_1);
  glTranslatef(0, -0.3f, 0);
  glEvalMesh1(GL_LINE, 0, 32);
}

static void color_material(void) {
  const GLfloat colors[2][2][4] = {{{1, 0.1f, 0.1f, 1}, {0.1f, 1, 0.1f, 1}},
                                   {{0.1f, 0.1f, 1, 1}, {1, 1, 0.1f, 1}}};
  const GLfloat position[] = {0.2f, 0.3f, 1, 0};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &kSquare[0][0][0]);
  glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 2, 0, 1, 4, 2, &colors[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_COLOR_4);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glNormal3f(0, 0, 1);
  glMapGrid2f(8, 0, 1, 8, 0, 1);
  glEvalMesh2(GL_FILL, 0, 8, 0, 8);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (harness_variant(&h, "color2"))
    color2();
  else if (harness_variant(&h, "texture2"))
    texture2();
  else if (harness_variant(&h, "texture_precedence"))
    texture_precedence();
  else if (harness_variant(&h, "curve1"))
    curve1();
  else
    color_material();
  return harness_finish(&h);
}
