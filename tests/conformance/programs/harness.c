#include "harness.h"

#include <png.h>
#include <stdlib.h>
#include <string.h>

void harness_parse(Harness* h, int argc, char** argv) {
  memset(h, 0, sizeof *h);
  if (argc < 3 || sscanf(argv[2], "%dx%d", &h->width, &h->height) != 2 || h->width <= 0 ||
      h->height <= 0 || h->width > 4096 || h->height > 4096) {
    fprintf(stderr, "usage: %s OUTPUT WIDTHxHEIGHT [VARIANT]\n", argc > 0 ? argv[0] : "prog");
    exit(2);
  }
  h->output_path = argv[1];
  h->variant = argc > 3 ? argv[3] : "default";
}

int harness_variant(const Harness* h, const char* name) {
  return strcmp(h->variant, name) == 0;
}

void harness_begin_format(Harness* h, GLenum format, GLenum type, int depth_bits,
                          int bytes_per_pixel) {
  h->context = OSMesaCreateContextExt(format, depth_bits, 8, 0, NULL);
  if (!h->context) {
    fprintf(stderr, "OSMesaCreateContextExt failed\n");
    exit(3);
  }
  h->buffer = calloc((size_t)h->width * (size_t)h->height, (size_t)bytes_per_pixel);
  if (!h->buffer || !OSMesaMakeCurrent(h->context, h->buffer, type, h->width, h->height)) {
    fprintf(stderr, "OSMesaMakeCurrent failed\n");
    exit(3);
  }
}

void harness_begin_attributes(Harness* h, const int* attributes) {
  h->context = OSMesaCreateContextAttribs(attributes, NULL);
  h->buffer = calloc((size_t)h->width * (size_t)h->height, 4);
  if (!h->context || !h->buffer ||
      !OSMesaMakeCurrent(h->context, h->buffer, GL_UNSIGNED_BYTE, h->width, h->height)) {
    fprintf(stderr, "OSMesaCreateContextAttribs or OSMesaMakeCurrent failed\n");
    exit(3);
  }
}

void harness_begin(Harness* h) {
  harness_begin_format(h, OSMESA_RGBA, GL_UNSIGNED_BYTE, 24, 4);
}

int harness_write_png(const char* path, int width, int height, const unsigned char* rgba) {
  png_image image;
  memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = (png_uint_32)width;
  image.height = (png_uint_32)height;
  image.format = PNG_FORMAT_RGBA;
  /* A negative row stride writes the last row first: GL rows run bottom-up. */
  png_int_32 stride = -(png_int_32)(width * 4);
  if (!png_image_write_to_file(&image, path, 0, rgba, stride, NULL)) {
    fprintf(stderr, "writing %s: %s\n", path, image.message);
    return 1;
  }
  return 0;
}

void harness_end(Harness* h) {
  if (h->context) OSMesaDestroyContext(h->context);
  h->context = NULL;
  free(h->buffer);
  h->buffer = NULL;
}

int harness_finish(Harness* h) {
  size_t size = (size_t)h->width * (size_t)h->height * 4;
  unsigned char* pixels = malloc(size);
  if (!pixels) return 3;
  memset(pixels, 0x7f, size);
  glFinish();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glReadBuffer(GL_FRONT);
  glReadPixels(0, 0, h->width, h->height, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  int status = harness_write_png(h->output_path, h->width, h->height, pixels);
  free(pixels);
  harness_end(h);
  return status;
}

FILE* harness_open_text(const Harness* h) {
  FILE* file = fopen(h->output_path, "w");
  if (!file) {
    fprintf(stderr, "cannot open %s\n", h->output_path);
    exit(3);
  }
  return file;
}
