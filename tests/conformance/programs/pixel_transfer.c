/* The pixel transfer operations (spec 1.5 §3.6.5) where the spec applies
 * them: glDrawPixels of RGBA images (unsigned and float types, luminance)
 * with scale and bias ("default"), GL_MAP_COLOR lookups through maps of
 * several sizes in glReadPixels and glTexImage2D ("map"), GL_COLOR_INDEX
 * images (short, ubyte, ushort, float, bitmap) through the I_TO_R/G/B/A
 * maps, drawn and as a texture with index shift and offset ("index"), a
 * depth image with depth scale and bias, shown by flat quads tested
 * against it and read back ("depth"), glCopyPixels of colour with scale
 * and bias applied once ("copy"), glReadPixels with the transfer, the
 * values drawn back without it ("read"), texture images (glTexImage2D,
 * glTexSubImage2D) ("texture"), and display lists whose glDrawPixels and
 * glTexImage2D run under the transfer state of their execution ("list").
 *
 * Left out where llvmpipe departs from the spec (Candela follows the spec;
 * its gl tests check these): glDrawPixels and glCopyPixels with
 * GL_MAP_COLOR (llvmpipe looks the maps up through a 256 × 256 texture,
 * not at round(c · (size − 1)), and keeps a stale map), index shift and
 * offset of glDrawPixels colour indices (ignored), the transfer of
 * glCopyPixels of depth and stencil (ignored), glCopyTexImage2D and
 * glCopyTexSubImage2D with a transfer (blocks of wrong texels), and depth
 * or colour-index images after the first of their type (llvmpipe keeps
 * the transfer state or maps of that first one). */
// conformance-class: exact
// conformance-case: 96x96
// conformance-case: 96x96 map
// conformance-case: 96x96 index
// conformance-case: 96x96 depth
// conformance-case: 96x96 copy
// conformance-case: 96x96 read
// conformance-case: 96x96 texture
// conformance-case: 96x96 list
#define GL_GLEXT_PROTOTYPES 1 /* glWindowPos (GL 1.4) */
#include <string.h>

#include "pixel_image.h"

enum { kSize = 16 };

static unsigned char image[kSize * kSize * 4];

static void reset_transfer(void) {
  static const GLenum kScales[] = {GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE,
                                   GL_DEPTH_SCALE};
  static const GLenum kBiases[] = {GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS,
                                   GL_DEPTH_BIAS};
  for (int i = 0; i < 5; ++i) {
    glPixelTransferf(kScales[i], 1.0f);
    glPixelTransferf(kBiases[i], 0.0f);
  }
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
  glPixelTransferi(GL_INDEX_SHIFT, 0);
  glPixelTransferi(GL_INDEX_OFFSET, 0);
}

static void set_scale_bias(float r, float g, float b, float a, float br, float bg, float bb,
                           float ba) {
  glPixelTransferf(GL_RED_SCALE, r);
  glPixelTransferf(GL_GREEN_SCALE, g);
  glPixelTransferf(GL_BLUE_SCALE, b);
  glPixelTransferf(GL_ALPHA_SCALE, a);
  glPixelTransferf(GL_RED_BIAS, br);
  glPixelTransferf(GL_GREEN_BIAS, bg);
  glPixelTransferf(GL_BLUE_BIAS, bb);
  glPixelTransferf(GL_ALPHA_BIAS, ba);
}

/* Colour maps: a ramp down, a step, a two-entry and a 256-entry curve. */
static void set_color_maps(void) {
  GLfloat down[8], step[3] = {0.1f, 0.9f, 0.4f}, two[2] = {0.8f, 0.2f}, curve[256];
  for (int i = 0; i < 8; ++i) down[i] = 1.0f - (float)i / 7.0f;
  for (int i = 0; i < 256; ++i) curve[i] = (float)((i * i) % 256) / 255.0f;
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 8, down);
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 3, step);
  glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 256, curve);
  glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, two);
}

/* Index maps: 16 distinct colours in R, G, B and 4 alphas. */
static void set_index_maps(void) {
  GLfloat r[16], g[16], b[16], a[4] = {1.0f, 0.5f, 1.0f, 0.25f};
  for (int i = 0; i < 16; ++i) {
    r[i] = (float)(i % 4) / 3.0f;
    g[i] = (float)(i / 4) / 3.0f;
    b[i] = (float)((i * 7) % 16) / 15.0f;
  }
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 16, r);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 16, g);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 16, b);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 4, a);
}

static void draw_rgba(int x, int y) {
  glWindowPos2i(x, y);
  glDrawPixels(kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, image);
}

/* A float image reaching outside [0, 1], and a luminance one. */
static void draw_float_and_luminance(int x, int y) {
  static GLfloat f[kSize * kSize * 4];
  static GLushort lum[kSize * kSize];
  for (int i = 0; i < kSize * kSize; ++i) {
    f[4 * i + 0] = -0.5f + 2.0f * (float)(i % kSize) / kSize;
    f[4 * i + 1] = 1.5f - 2.0f * (float)(i / kSize) / kSize;
    f[4 * i + 2] = (float)((i * 13) % 32) / 16.0f - 0.5f;
    f[4 * i + 3] = 1.0f;
    lum[i] = (GLushort)(i * 257);
  }
  glWindowPos2i(x, y);
  glDrawPixels(kSize, kSize, GL_RGBA, GL_FLOAT, f);
  glWindowPos2i(x + kSize + 2, y);
  glDrawPixels(kSize, kSize, GL_LUMINANCE, GL_UNSIGNED_SHORT, lum);
}

static void scene_scale_bias(const Harness* h) {
  draw_rgba(2, 2);
  set_scale_bias(0.5f, 1.0f, 2.0f, 1.0f, 0.25f, -0.25f, 0.0f, 0.0f);
  draw_rgba(20, 2);
  draw_float_and_luminance(38, 2);
  set_scale_bias(-1.0f, 0.25f, 1.0f, 0.5f, 1.0f, 0.5f, 0.1f, 0.5f);
  draw_rgba(2, 20);
  draw_float_and_luminance(38, 20);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  draw_rgba(20, 20);
  glDisable(GL_BLEND);
  reset_transfer();
  draw_float_and_luminance(38, 40);
  (void)h;
}

/* GL_MAP_COLOR through glReadPixels and glTexImage2D (their lookups are
 * the spec's in Mesa too; its glDrawPixels and glCopyPixels ones are not,
 * header): maps of 8, 3, 256 and 2 entries, then one of a single entry. */
static void scene_map(const Harness* h) {
  static GLubyte back[kSize * kSize * 4];
  static GLfloat fback[kSize * kSize * 3];
  draw_rgba(2, 2);
  draw_float_and_luminance(20, 2);
  set_color_maps();
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glReadPixels(2, 2, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, back);
  glReadPixels(20, 2, kSize, kSize, GL_RGB, GL_FLOAT, fback);
  reset_transfer();
  glWindowPos2i(2, 20);
  glDrawPixels(kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, back);
  glWindowPos2i(20, 20);
  glDrawPixels(kSize, kSize, GL_RGB, GL_FLOAT, fback);
  set_scale_bias(2.0f, 0.5f, 1.0f, 1.0f, -0.5f, 0.25f, 0.0f, 0.0f);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glReadPixels(38, 2, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, back);
  GLfloat one = 0.6f;
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, &one);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, kSize, kSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
  reset_transfer();
  glWindowPos2i(38, 20);
  glDrawPixels(kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, back);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(2, 40);
  glTexCoord2f(1, 0);
  glVertex2f(34, 40);
  glTexCoord2f(1, 1);
  glVertex2f(34, 72);
  glTexCoord2f(0, 1);
  glVertex2f(2, 72);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  (void)h;
}

static void scene_index(const Harness* h) {
  static GLubyte ub[kSize * kSize];
  static GLushort us[kSize * kSize];
  static GLfloat f[kSize * kSize];
  static GLubyte bits[kSize * kSize / 8];
  for (int i = 0; i < kSize * kSize; ++i) {
    ub[i] = (GLubyte)((i % kSize) + 3 * (i / kSize));
    us[i] = (GLushort)(1000 + i * 3);
    f[i] = (float)(i % 37) * 0.75f;
  }
  for (int i = 0; i < kSize * kSize / 8; ++i) bits[i] = (GLubyte)(0x5A ^ (i * 37));
  /* The initial maps: one entry of 0, every index black and transparent
   * (GL_SHORT: llvmpipe keeps the maps of a type's first image, header). */
  static GLshort s16[kSize * kSize];
  for (int i = 0; i < kSize * kSize; ++i) s16[i] = (GLshort)i;
  glWindowPos2i(2, 2);
  glDrawPixels(kSize, kSize, GL_COLOR_INDEX, GL_SHORT, s16);
  glClearColor(0.3f, 0.3f, 0.3f, 1);
  set_index_maps();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glWindowPos2i(20, 2);
  glDrawPixels(kSize, kSize, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, ub);
  glWindowPos2i(38, 2);
  glDrawPixels(kSize, kSize, GL_COLOR_INDEX, GL_UNSIGNED_SHORT, us);
  glWindowPos2i(56, 2);
  glDrawPixels(kSize, kSize, GL_COLOR_INDEX, GL_FLOAT, f);
  glWindowPos2i(74, 2);
  glDrawPixels(kSize, kSize, GL_COLOR_INDEX, GL_BITMAP, bits);
  /* RGBA scale and bias do not apply to indices. */
  set_scale_bias(0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 0.0f, 1.0f);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glWindowPos2i(56, 20);
  glDrawPixels(kSize, kSize, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, ub);
  reset_transfer();
  /* A GL_COLOR_INDEX texture through the same maps, with index shift and
   * offset, and a sub-image of ushort indices shifted right. */
  glPixelTransferi(GL_INDEX_SHIFT, 1);
  glPixelTransferi(GL_INDEX_OFFSET, 3);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, kSize, kSize, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, ub);
  glPixelTransferi(GL_INDEX_SHIFT, -2);
  glPixelTransferi(GL_INDEX_OFFSET, -1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 8, GL_COLOR_INDEX, GL_UNSIGNED_SHORT, us);
  reset_transfer();
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(2, 40);
  glTexCoord2f(1, 0);
  glVertex2f(34, 40);
  glTexCoord2f(1, 1);
  glVertex2f(34, 72);
  glTexCoord2f(0, 1);
  glVertex2f(2, 72);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  (void)h;
}

/* A depth image drawn (test ALWAYS), then flat quads at depths 0.2 … 0.8
 * drawn with GL_LESS show where its depths lie. */
static void draw_depth_and_probe(int x, int y) {
  static GLushort depth[kSize * kSize];
  static GLfloat fdepth[kSize * kSize];
  for (int i = 0; i < kSize * kSize; ++i) {
    depth[i] = (GLushort)((i % kSize) * 4096 + (i / kSize) * 16);
    fdepth[i] = -0.5f + 2.0f * (float)(i / kSize) / kSize;
  }
  glDepthFunc(GL_ALWAYS);
  glColor3f(0.2f, 0.2f, 0.7f);
  glWindowPos2i(x, y);
  glDrawPixels(kSize, kSize, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, depth);
  glWindowPos2i(x + kSize + 2, y);
  glDrawPixels(kSize, kSize, GL_DEPTH_COMPONENT, GL_FLOAT, fdepth);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_FALSE); /* each quad shows where the image's depth lies beyond its own */
  for (int k = 1; k <= 4; ++k) {
    const float z = 0.2f * (float)k; /* window depth: ortho z = 1 − 2·depth */
    glColor3f(0.25f * (float)k, 1.0f - 0.2f * (float)k, 0.1f);
    glBegin(GL_QUADS);
    glVertex3f((float)x, (float)y, 1.0f - 2.0f * z);
    glVertex3f((float)(x + 2 * kSize + 2), (float)y, 1.0f - 2.0f * z);
    glVertex3f((float)(x + 2 * kSize + 2), (float)(y + kSize), 1.0f - 2.0f * z);
    glVertex3f((float)x, (float)(y + kSize), 1.0f - 2.0f * z);
    glEnd();
  }
  glDepthMask(GL_TRUE);
}

/* One depth image only, the context's first: llvmpipe keeps the transfer
 * state of its first depth image for the later ones (header). */
static void scene_depth(const Harness* h) {
  static GLfloat fback[kSize * kSize];
  glEnable(GL_DEPTH_TEST);
  glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
  glPixelTransferf(GL_DEPTH_BIAS, 0.3f);
  /* Colour scale and bias leave depth images alone. */
  set_scale_bias(0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 1.0f);
  draw_depth_and_probe(2, 2);
  reset_transfer();
  glDisable(GL_DEPTH_TEST);
  /* The depths read back as drawn, shown as luminance. */
  glReadPixels(2, 2, kSize, kSize, GL_DEPTH_COMPONENT, GL_FLOAT, fback);
  glWindowPos2i(2, 24);
  glDrawPixels(kSize, kSize, GL_LUMINANCE, GL_FLOAT, fback);
  glReadPixels(20, 2, kSize, kSize, GL_DEPTH_COMPONENT, GL_FLOAT, fback);
  glWindowPos2i(20, 24);
  glDrawPixels(kSize, kSize, GL_LUMINANCE, GL_FLOAT, fback);
  (void)h;
}

static void scene_copy(const Harness* h) {
  draw_rgba(2, 2);
  glWindowPos2i(2, 20);
  set_scale_bias(0.5f, 1.5f, 1.0f, 1.0f, 0.3f, -0.2f, 0.0f, 0.0f);
  glCopyPixels(2, 2, kSize, kSize, GL_COLOR);
  /* Overlapping source and destination, scale and bias on alpha too. */
  set_scale_bias(1.0f, 1.0f, 0.5f, 0.5f, 0.0f, 0.0f, 0.5f, 0.25f);
  glWindowPos2i(10, 10);
  glCopyPixels(2, 2, 2 * kSize, 2 * kSize, GL_COLOR);
  reset_transfer();
  (void)h;
}

static void scene_read(const Harness* h) {
  static GLubyte back[kSize * kSize * 4];
  static GLfloat fback[kSize * kSize * 4];
  draw_rgba(2, 2);
  set_scale_bias(0.5f, 1.5f, -1.0f, 1.0f, 0.3f, -0.2f, 1.0f, 0.0f);
  glReadPixels(2, 2, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, back);
  glReadPixels(2, 2, kSize, kSize, GL_RGBA, GL_FLOAT, fback);
  reset_transfer();
  glWindowPos2i(20, 2);
  glDrawPixels(kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, back);
  glWindowPos2i(38, 2);
  glDrawPixels(kSize, kSize, GL_RGBA, GL_FLOAT, fback);
  set_color_maps();
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glReadPixels(2, 2, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, back);
  glReadPixels(2, 2, kSize, kSize, GL_LUMINANCE_ALPHA, GL_FLOAT, fback);
  reset_transfer();
  glWindowPos2i(20, 20);
  glDrawPixels(kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, back);
  glWindowPos2i(38, 20);
  glDrawPixels(kSize, kSize, GL_LUMINANCE_ALPHA, GL_FLOAT, fback);
  /* Packed and 16-bit types through the transfer. */
  static GLushort packed[kSize * kSize], shorts[kSize * kSize * 3];
  set_scale_bias(0.75f, 0.5f, 1.25f, 1.0f, 0.1f, 0.2f, -0.1f, 0.0f);
  glReadPixels(2, 2, kSize, kSize, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, packed);
  glReadPixels(2, 2, kSize, kSize, GL_RGB, GL_UNSIGNED_SHORT, shorts);
  reset_transfer();
  glWindowPos2i(56, 20);
  glDrawPixels(kSize, kSize, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, packed);
  glWindowPos2i(74, 20);
  glDrawPixels(kSize, kSize, GL_RGB, GL_UNSIGNED_SHORT, shorts);
  /* Depth read with scale and bias, drawn back as luminance. */
  glEnable(GL_DEPTH_TEST);
  draw_depth_and_probe(2, 44);
  glDisable(GL_DEPTH_TEST);
  glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
  glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
  glReadPixels(2, 44, kSize, kSize, GL_DEPTH_COMPONENT, GL_FLOAT, fback);
  reset_transfer();
  glWindowPos2i(56, 44);
  glDrawPixels(kSize, kSize, GL_LUMINANCE, GL_FLOAT, fback);
  (void)h;
}

static void textured_quad(float x, float y, float size) {
  glEnable(GL_TEXTURE_2D);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(x, y);
  glTexCoord2f(1, 0);
  glVertex2f(x + size, y);
  glTexCoord2f(1, 1);
  glVertex2f(x + size, y + size);
  glTexCoord2f(0, 1);
  glVertex2f(x, y + size);
  glEnd();
  glDisable(GL_TEXTURE_2D);
}

static void nearest_texture(void) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

static void scene_texture(const Harness* h) {
  GLuint names[4];
  glGenTextures(4, names);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  nearest_texture();
  set_scale_bias(0.5f, 1.0f, 2.0f, 1.0f, 0.25f, -0.25f, 0.0f, 0.0f);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, kSize, kSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
  /* A sub-image with the colour maps. */
  reset_transfer();
  set_color_maps();
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, image);
  reset_transfer();
  textured_quad(2, 2, 32);
  draw_rgba(40, 2);
  /* A luminance texture from floats beyond [0, 1]. */
  static GLfloat lum[kSize * kSize];
  for (int i = 0; i < kSize * kSize; ++i) lum[i] = -1.0f + 3.0f * (float)i / (kSize * kSize);
  glBindTexture(GL_TEXTURE_2D, names[2]);
  nearest_texture();
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_RED_BIAS, 0.5f);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, kSize, kSize, 0, GL_LUMINANCE, GL_FLOAT, lum);
  reset_transfer();
  textured_quad(2, 58, 32);
  glDeleteTextures(4, names);
  (void)h;
}

static void scene_list(const Harness* h) {
  /* The list's images drawn with MAP_COLOR would meet llvmpipe's lookup
   * (header): its colour maps change only the texture. */
  GLuint lists = glGenLists(2);
  static GLubyte ub[kSize * kSize];
  for (int i = 0; i < kSize * kSize; ++i) ub[i] = (GLubyte)(i % 23);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  set_scale_bias(0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 1.0f); /* not the state that runs */
  glNewList(lists, GL_COMPILE);
  glDrawPixels(kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glDrawPixels(kSize, kSize, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, ub);
  glEndList();
  reset_transfer();
  set_index_maps();
  glNewList(lists + 1, GL_COMPILE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, kSize, kSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glEndList();
  nearest_texture();
  glWindowPos2i(2, 2);
  glCallList(lists);
  set_scale_bias(0.5f, 1.0f, 2.0f, 1.0f, 0.25f, -0.25f, 0.0f, 0.0f);
  glWindowPos2i(20, 2);
  glCallList(lists);
  glCallList(lists + 1);
  textured_quad(40, 2, 32);
  glPixelTransferf(GL_RED_SCALE, 0.25f);
  glPixelTransferf(GL_BLUE_BIAS, 0.5f);
  glWindowPos2i(2, 40);
  glCallList(lists);
  set_color_maps();
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glCallList(lists + 1);
  reset_transfer();
  textured_quad(40, 40, 32);
  glDeleteLists(lists, 2);
  (void)h;
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  pixel_window_projection(&h);
  pixel_image_fill(image, kSize, kSize);
  glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  if (harness_variant(&h, "map"))
    scene_map(&h);
  else if (harness_variant(&h, "index"))
    scene_index(&h);
  else if (harness_variant(&h, "depth"))
    scene_depth(&h);
  else if (harness_variant(&h, "copy"))
    scene_copy(&h);
  else if (harness_variant(&h, "read"))
    scene_read(&h);
  else if (harness_variant(&h, "texture"))
    scene_texture(&h);
  else if (harness_variant(&h, "list"))
    scene_list(&h);
  else
    scene_scale_bias(&h);
  reset_transfer(); /* the read-back of harness_finish goes through it too */
  return harness_finish(&h);
}
