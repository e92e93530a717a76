/* Cube-map textures (GL 1.3, spec §3.8.6): six 16 x 16 faces in distinct
 * colours (a checker of the face colour and a darker one, a white texel at
 * each face's (0, 0) so the orientation of every face shows), sampled by
 * direction: the face is the major axis of (s, t, r) and the face
 * coordinates sc / |ma|, tc / |ma| of table 3.19.
 * - "reflect_nearest", "reflect_linear": a sphere with GL_REFLECTION_MAP
 *   texgen on s, t and r, under a rotated modelview;
 * - "reflect_mipmap": the same, LINEAR_MIPMAP_LINEAR over explicit levels,
 *   each level of each face a darker shade, so the λ of cube maps shows;
 *   "reflect_mipmap_nearest" (LINEAR_MIPMAP_NEAREST) and
 *   "reflect_nearest_mipmap_linear" (NEAREST_MIPMAP_LINEAR, NEAREST
 *   magnification) the other level selections;
 * - "normal_linear": a sphere with GL_NORMAL_MAP texgen;
 * - "skybox", "skybox_mipmap": the inside of a cube with explicit (s, t, r)
 *   at its corners, seen through a perspective camera;
 * - "boundary": points whose (s, t, r) lie on face edges and corners
 *   (ties of the major axis) and just inside them;
 * - "copy": glCopyTexImage2D of a drawn pattern into the +Z face, then the
 *   sphere; "generate": GL_GENERATE_MIPMAP on every face, then the
 *   mipmapped skybox.
 * Left out: a NEAREST_MIPMAP_* minification filter with LINEAR
 * magnification. §3.8.9 switches between them at λ = c = 0.5 there; for
 * cube maps (whose λ it takes per fragment) llvmpipe switches at λ = 0, so
 * the fragments with 0 < λ ≤ 0.5 differ (about 1 % of a mipmapped sphere).
 * Candela follows the spec, as it does (and llvmpipe does) for 2D
 * textures; pipeline/texture_cube_test.cpp checks c for a cube face. */
// conformance-class: filled
// conformance-case: 64x64 reflect_nearest
// conformance-case: 64x64 reflect_linear
// conformance-case: 64x64 reflect_mipmap
// conformance-case: 160x120 reflect_mipmap
// conformance-case: 96x96 reflect_mipmap_nearest
// conformance-case: 96x96 reflect_nearest_mipmap_linear
// conformance-case: 64x64 normal_linear
// conformance-case: 64x64 skybox
// conformance-case: 64x64 skybox_mipmap
// conformance-case: 160x120 skybox_mipmap
// conformance-case: 64x64 boundary
// conformance-case: 64x64 copy
// conformance-case: 64x64 generate
#define GL_GLEXT_PROTOTYPES 1
#include <math.h>

#include "texture_common.h"

static const GLubyte kFaceColors[6][3] = {{230, 40, 40},  {40, 200, 200}, {60, 220, 60},
                                          {210, 60, 210}, {60, 80, 240},  {230, 210, 50}};

/* Face `face`, level `level` of a `size` x `size` chain: a checker of 4 x 4
 * cells at level 0 (cells halving with the level), darker with each level. */
static void face_image(GLubyte* rgba, int face, int size, int level) {
  const int cell = size >= 4 ? size / 4 : 1;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      GLubyte* p = rgba + 4 * (y * size + x);
      const int dark = ((x / cell + y / cell) & 1) != 0;
      for (int k = 0; k < 3; ++k) {
        int v = kFaceColors[face][k] * (dark ? 5 : 8) / 8;
        v = v * (6 - level) / 6;
        p[k] = (GLubyte)v;
      }
      p[3] = 255;
      if (x == 0 && y == 0 && level == 0) p[0] = p[1] = p[2] = 255;
    }
}

static void load_faces(int mipmapped) {
  GLubyte rgba[16 * 16 * 4];
  for (int face = 0; face < 6; ++face)
    for (int level = 0, size = 16; size >= 1; ++level, size /= 2) {
      face_image(rgba, face, size, level);
      glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, level, GL_RGBA, size, size, 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, rgba);
      if (!mipmapped) break;
    }
}

static void filters(GLenum min, GLenum mag) {
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, (GLint)min);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, (GLint)mag);
}

static void sphere(float radius, int slices, int stacks) {
  const float pi = 3.14159265f;
  for (int i = 0; i < stacks; ++i) {
    const float a0 = pi * i / stacks - pi / 2, a1 = pi * (i + 1) / stacks - pi / 2;
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      const float b = 2 * pi * j / slices;
      const float x0 = cosf(a0) * cosf(b), y0 = sinf(a0), z0 = cosf(a0) * sinf(b);
      const float x1 = cosf(a1) * cosf(b), y1 = sinf(a1), z1 = cosf(a1) * sinf(b);
      glNormal3f(x1, y1, z1), glVertex3f(radius * x1, radius * y1, radius * z1);
      glNormal3f(x0, y0, z0), glVertex3f(radius * x0, radius * y0, radius * z0);
    }
    glEnd();
  }
}

static void texgen(GLint mode) {
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode);
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, mode);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glEnable(GL_TEXTURE_GEN_R);
}

static void sphere_scene(GLint mode) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -3.0f);
  glRotatef(35, 1, 0.4f, 0.2f);
  texgen(mode);
  sphere(1.2f, 40, 24);
}

/* The inside of the cube [-1, 1]^3, each corner's (s, t, r) its position. */
static void skybox(void) {
  static const int faces[6][4][3] = {{{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}},
                                     {{-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}, {-1, -1, -1}},
                                     {{-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}, {1, 1, -1}},
                                     {{-1, -1, 1}, {-1, -1, -1}, {1, -1, -1}, {1, -1, 1}},
                                     {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
                                     {{1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}}};
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6, 0.6, 0.5, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRotatef(30, 1, 0, 0);
  glRotatef(-40, 0, 1, 0);
  glScalef(4, 4, 4);
  glBegin(GL_QUADS);
  for (int f = 0; f < 6; ++f)
    for (int v = 0; v < 4; ++v) {
      const int* p = faces[f][v];
      glTexCoord3f((float)p[0], (float)p[1], (float)p[2]);
      glVertex3f((float)p[0], (float)p[1], (float)p[2]);
    }
  glEnd();
}

/* A 6 x 6 grid of 8-pixel points with (s, t, r) on face edges, corners and
 * just inside them. */
static void boundary_points(void) {
  static const float coords[][3] = {
      {1, 1, 0},         {1, -1, 0},      {-1, 1, 0},       {-1, -1, 0},        {1, 0, 1},
      {1, 0, -1},        {-1, 0, 1},      {-1, 0, -1},      {0, 1, 1},          {0, 1, -1},
      {0, -1, 1},        {0, -1, -1},     {1, 1, 1},        {-1, -1, -1},       {1, -1, 1},
      {-1, 1, -1},       {1, 0.999f, 0},  {0.999f, 1, 0},   {1, 0, 0.999f},     {0.999f, 0, 1},
      {0, 1, 0.999f},    {0, 0.999f, 1},  {1, 1, 0.999f},   {0.999f, 1, 1},     {1, 0.999f, 1},
      {-0.f, -1, 0.5f},  {0.5f, 0, -0.f}, {1, 0.5f, 0.25f}, {-1, -0.5f, -0.7f}, {0.2f, -1, 0.9f},
      {0.9f, 0.2f, -1},  {0, 0, 2},       {0, 0, -2},       {3, 0, 0},          {0, -3, 0},
      {0.5f, 0.5f, 0.5f}};
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 6, 0, 6, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glPointSize(8);
  glBegin(GL_POINTS);
  for (int i = 0; i < 36; ++i) {
    glTexCoord3fv(coords[i]);
    glVertex2f(0.5f + (float)(i % 6), 0.5f + (float)(i / 6));
  }
  glEnd();
}

/* A pattern drawn at the window's lower left, copied into the +Z face (as
 * GL_RGBA, the other faces' format: else the cube is not cube complete). */
static void copy_into_face(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 64, 0, 64, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_TRIANGLES);
  glColor3f(1, 1, 1), glVertex2f(0, 0);
  glColor3f(0, 0.3f, 1), glVertex2f(16, 0);
  glColor3f(1, 0.5f, 0), glVertex2f(0, 16);
  glColor3f(0.2f, 0.9f, 0.2f), glVertex2f(16, 16);
  glColor3f(0.2f, 0.9f, 0.2f), glVertex2f(16, 0);
  glColor3f(0.2f, 0.9f, 0.2f), glVertex2f(0, 16);
  glEnd();
  glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 0, GL_RGBA, 0, 0, 16, 16, 0);
  glColor3f(1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.1f, 0.1f, 0.12f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_CUBE_MAP, texture);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  const int mipmapped =
      harness_variant(&h, "reflect_mipmap") || harness_variant(&h, "reflect_mipmap_nearest") ||
      harness_variant(&h, "reflect_nearest_mipmap_linear") || harness_variant(&h, "skybox_mipmap");
  if (harness_variant(&h, "generate")) {
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_GENERATE_MIPMAP, GL_TRUE);
    load_faces(0);
  } else {
    load_faces(mipmapped);
  }
  if (harness_variant(&h, "copy")) copy_into_face();
  glEnable(GL_TEXTURE_CUBE_MAP);
  if (harness_variant(&h, "reflect_nearest") || harness_variant(&h, "copy")) {
    filters(GL_NEAREST, GL_NEAREST);
    sphere_scene(GL_REFLECTION_MAP);
  } else if (harness_variant(&h, "reflect_linear")) {
    filters(GL_LINEAR, GL_LINEAR);
    sphere_scene(GL_REFLECTION_MAP);
  } else if (harness_variant(&h, "reflect_mipmap")) {
    filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    sphere_scene(GL_REFLECTION_MAP);
  } else if (harness_variant(&h, "reflect_mipmap_nearest")) {
    filters(GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR);
    sphere_scene(GL_REFLECTION_MAP);
  } else if (harness_variant(&h, "reflect_nearest_mipmap_linear")) {
    filters(GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST);
    sphere_scene(GL_REFLECTION_MAP);
  } else if (harness_variant(&h, "normal_linear")) {
    filters(GL_LINEAR, GL_LINEAR);
    sphere_scene(GL_NORMAL_MAP);
  } else if (harness_variant(&h, "skybox")) {
    filters(GL_LINEAR, GL_NEAREST);
    skybox();
  } else if (harness_variant(&h, "skybox_mipmap") || harness_variant(&h, "generate")) {
    filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    skybox();
  } else if (harness_variant(&h, "boundary")) {
    filters(GL_NEAREST, GL_NEAREST);
    boundary_points();
  }
  return harness_finish(&h);
}
