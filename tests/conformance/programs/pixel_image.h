/* Shared by draw_pixels.c, copy_pixels.c and pixel_zoom.c: a small RGBA8
 * test image with a distinct colour in every pixel (so a misplaced row or
 * column shows) and an orthographic window-coordinate projection. */
#ifndef CANDELA_CONFORMANCE_PIXEL_IMAGE_H
#define CANDELA_CONFORMANCE_PIXEL_IMAGE_H

#include "harness.h"

/* width × height RGBA8 pixels, rows bottom first, tightly packed. */
static inline void pixel_image_fill(unsigned char* rgba, int width, int height) {
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      unsigned char* p = rgba + 4 * (y * width + x);
      p[0] = (unsigned char)(40 + x * 200 / (width > 1 ? width - 1 : 1));
      p[1] = (unsigned char)(30 + y * 210 / (height > 1 ? height - 1 : 1));
      p[2] = (unsigned char)((x * 37 + y * 71) & 0xFF);
      p[3] = (unsigned char)(255 - ((x + y) & 7) * 16);
    }
}

/* glOrtho(0, W, 0, H, -1, 1): object x, y are window coordinates. */
static inline void pixel_window_projection(const Harness* h) {
  glViewport(0, 0, h->width, h->height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, h->width, 0, h->height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

#endif
