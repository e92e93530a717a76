/* Changing 3D textures (OpenGL 1.5 spec §3.8.2, §3.6.4, §5.4): each case
 * builds an 8 x 8 x 4 volume, changes it, and draws its four images side
 * by side (r at each image's centre, GL_NEAREST) plus a slanted slice.
 * "subimage": glTexSubImage3D of a 3 x 4 x 2 block at (2, 3, 1);
 * "unpack": glTexImage3D and glTexSubImage3D from a larger client array
 * with GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES, GL_UNPACK_ROW_LENGTH,
 * GL_UNPACK_SKIP_ROWS / _PIXELS and GL_UNPACK_ALIGNMENT; "luminance": a
 * GL_LUMINANCE_ALPHA internal format from RGB data, GL_MODULATE; "copy":
 * glCopyTexSubImage3D of a drawn framebuffer rectangle into image 2;
 * "transfer": glTexImage3D under GL_RED_SCALE / GL_GREEN_BIAS (the pixel
 * transfer of §3.6.5, as 2D uploads); "list": glTexImage3D and
 * glTexSubImage3D compiled into a display list under one GL_RED_SCALE and
 * called under another (the list applies the transfer of its execution);
 * "null": glTexImage3D with NULL data, then glTexSubImage3D of the whole
 * volume. */
// conformance-class: filled
// conformance-case: 96x64 subimage
// conformance-case: 96x64 unpack
// conformance-case: 96x64 luminance
// conformance-case: 96x64 copy
// conformance-case: 96x64 transfer
// conformance-case: 96x64 list
// conformance-case: 96x64 null
#define GL_GLEXT_PROTOTYPES 1
#include <stdlib.h>

#include "texture_common.h"

enum { kW = 8, kH = 8, kD = 4 };

static void fill(GLubyte* texels, int w, int h, int d, int seed) {
  for (int k = 0; k < d; ++k)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        GLubyte* t = texels + 4 * (((size_t)k * h + j) * w + i);
        t[0] = (GLubyte)(seed + 28 * i);
        t[1] = (GLubyte)(seed * 3 + 29 * j + ((i ^ j) & 1) * 40);
        t[2] = (GLubyte)(40 + 60 * k + seed);
        t[3] = 255;
      }
}

static void base_volume(void) {
  GLubyte texels[kW * kH * kD * 4];
  fill(texels, kW, kH, kD, 10);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, kW, kH, kD, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
}

static void draw_volume(void) {
  glEnable(GL_TEXTURE_3D);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  for (int k = 0; k < kD; ++k) {
    const float x = -0.98f + 0.49f * (float)k, r = ((float)k + 0.5f) / kD;
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, r), glVertex2f(x, 0.02f);
    glTexCoord3f(1, 0, r), glVertex2f(x + 0.46f, 0.02f);
    glTexCoord3f(1, 1, r), glVertex2f(x + 0.46f, 0.97f);
    glTexCoord3f(0, 1, r), glVertex2f(x, 0.97f);
    glEnd();
  }
  glBegin(GL_QUADS);
  glTexCoord3f(0, 0, 0.01f), glVertex2f(-0.97f, -0.95f);
  glTexCoord3f(1, 0, 0.99f), glVertex2f(0.97f, -0.95f);
  glTexCoord3f(1, 1, 0.99f), glVertex2f(0.97f, -0.05f);
  glTexCoord3f(0, 1, 0.01f), glVertex2f(-0.97f, -0.05f);
  glEnd();
  glDisable(GL_TEXTURE_3D);
}

static void sub_block(void) {
  GLubyte block[3 * 4 * 2 * 4];
  fill(block, 3, 4, 2, 150);
  glTexSubImage3D(GL_TEXTURE_3D, 0, 2, 3, 1, 3, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, block);
}

/* The volume inside a 11-wide, 10-row-per-image, 6-image RGB array. */
static void unpack(void) {
  enum { kRow = 11, kImageRows = 10, kImages = 6 };
  GLubyte* big = malloc((size_t)kRow * 3 * kImageRows * kImages + 64);
  for (int i = 0; i < kRow * 3 * kImageRows * kImages + 64; ++i) big[i] = (GLubyte)(i * 7 + i / 5);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, kRow);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, kImageRows);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, kW, kH, kD, 0, GL_RGB, GL_UNSIGNED_BYTE, big);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexSubImage3D(GL_TEXTURE_3D, 0, 5, 0, 2, 3, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, big + 100);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  free(big);
}

static void luminance(void) {
  GLubyte texels[kW * kH * kD * 4];
  fill(texels, kW, kH, kD, 30);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_LUMINANCE_ALPHA, kW, kH, kD, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               texels);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glColor4f(0.9f, 0.6f, 0.3f, 1);
}

static void copy(void) {
  base_volume();
  glBegin(GL_TRIANGLES); /* a picture to copy, then cleared */
  glColor3f(1, 0.2f, 0.1f), glVertex2f(-1, -1);
  glColor3f(0.1f, 1, 0.3f), glVertex2f(-0.6f, -1);
  glColor3f(0.2f, 0.3f, 1), glVertex2f(-1, -0.6f);
  glEnd();
  glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 1, 2, 2, 0, 0, 6, 5);
  glColor3f(1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
}

static void transfer(void) {
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_GREEN_BIAS, 0.25f);
  base_volume();
  glPixelTransferf(GL_RED_SCALE, 1);
  glPixelTransferf(GL_GREEN_BIAS, 0);
}

static void list(void) {
  const GLuint list = glGenLists(1);
  glPixelTransferf(GL_RED_SCALE, 0.2f);
  glNewList(list, GL_COMPILE);
  base_volume();
  sub_block();
  glEndList();
  glPixelTransferf(GL_RED_SCALE, 0.6f);
  glCallList(list);
  glPixelTransferf(GL_RED_SCALE, 1);
}

static void null_data(void) {
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, kW, kH, kD, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  GLubyte texels[kW * kH * kD * 4];
  fill(texels, kW, kH, kD, 70);
  glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, kW, kH, kD, GL_RGBA, GL_UNSIGNED_BYTE, texels);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.15f, 0.1f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  if (harness_variant(&h, "subimage")) base_volume(), sub_block();
  if (harness_variant(&h, "unpack")) unpack();
  if (harness_variant(&h, "luminance")) luminance();
  if (harness_variant(&h, "copy")) copy();
  if (harness_variant(&h, "transfer")) transfer();
  if (harness_variant(&h, "list")) list();
  if (harness_variant(&h, "null")) null_data();
  draw_volume();
  return harness_finish(&h);
}
