/* Workload 6: pixel rectangles. N (default 16) glDrawPixels of a 256x256
 * RGBA8 image with a distinct colour in every pixel, at positions spread
 * over the 512x512 buffer (glRasterPos through an orthographic projection),
 * depth test on at the raster position's depth. Metric: pixels/s. Candela
 * draws each run of equal pixels as a window-space quad
 * (gl/api_draw_pixels.cpp); llvmpipe uploads a texture and draws one quad.
 * Usage: pixel_rectangles [image_count] */
#include "workload_common.h"

enum { kImage = 256 };

typedef struct {
  long count;
  unsigned char* rgba;
} DrawPixels;

static void setup(void* user) {
  DrawPixels* d = (DrawPixels*)user;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, kWidth, 0.0, kHeight, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDepthFunc(GL_ALWAYS);
  for (long i = 0; i < 4L * kImage * kImage; ++i)
    d->rgba[i] = (unsigned char)(workload_random01() * 255.0f);
}

static void frame(void* user) {
  const DrawPixels* d = (const DrawPixels*)user;
  for (long i = 0; i < d->count; ++i) {
    glRasterPos3f((float)((i * 97) % (kWidth - kImage)), (float)((i * 61) % (kHeight - kImage)),
                  0.5f);
    glDrawPixels(kImage, kImage, GL_RGBA, GL_UNSIGNED_BYTE, d->rgba);
  }
}

int main(int argc, char** argv) {
  DrawPixels d;
  d.count = workload_count_arg(argc, argv, 16);
  d.rgba = (unsigned char*)malloc(4 * (size_t)kImage * kImage);
  if (d.rgba == NULL) return 1;
  int status = workload_run(setup, frame, &d, (double)d.count * kImage * kImage, "pixels");
  free(d.rgba);
  return status;
}
