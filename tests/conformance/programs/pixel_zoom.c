/* glPixelZoom with glDrawPixels: image pixel (i, j) covers the window
 * rectangle (x + zx·i, y + zy·j)–(x + zx·(i+1), y + zy·(j+1)). Integer
 * zooms, mirrors (negative factors) and shrinking; fractional factors
 * ("fraction") chosen so that no rectangle edge comes within 0.04 pixel of
 * a pixel centre over these images: where an edge falls exactly on a
 * centre the spec does not say which rectangle gets it, and llvmpipe's
 * choice (texture-coordinate rounding of its textured quad) is not
 * consistent (zoom 1.5 and 0.5 break ties in opposite directions), so the
 * tie cases are left to Candela's gl tests. "clip": zoomed images cut by
 * the window edges. */
// conformance-class: exact
// conformance-case: 64x64
// conformance-case: 96x80 fraction
// conformance-case: 64x48 clip
#define GL_GLEXT_PROTOTYPES 1 /* glWindowPos (GL 1.4) */
#include "pixel_image.h"

static unsigned char image[4 * 12 * 10];

static void draw_zoomed(int x, int y, float zx, float zy) {
  glPixelZoom(zx, zy);
  glWindowPos2i(x, y);
  glDrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, image);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  pixel_window_projection(&h);
  glClearColor(0.1f, 0.1f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  pixel_image_fill(image, 12, 10);
  if (harness_variant(&h, "fraction")) {
    draw_zoomed(2, 2, 1.5716071f, 1.3987674f);
    draw_zoomed(h.width - 2, 3, -2.2012379f, 0.5716054f);
    draw_zoomed(3, h.height - 2, 2.5716088f, -1.2012361f);
    draw_zoomed(h.width - 3, h.height - 3, -0.3987656f, -0.5716054f);
    draw_zoomed(h.width / 2 - 6, h.height / 2 - 4, 1.2012361f, 2.2012379f);
  } else if (harness_variant(&h, "clip")) {
    draw_zoomed(-7, -5, 3, 2);
    draw_zoomed(h.width + 4, h.height / 2, -4, 3);
    draw_zoomed(h.width / 2, h.height + 3, 2, -3);
  } else {
    draw_zoomed(1, 1, 2, 2);
    draw_zoomed(h.width - 1, 2, -1, 3);
    draw_zoomed(2, h.height - 1, 3, -1);
    draw_zoomed(h.width / 2 + 2, h.height / 2 + 14, -2, -1);
    draw_zoomed(h.width / 2 + 6, 30, 1, 1);
  }
  return harness_finish(&h);
}
