/* The implementation limits glGet reports (spec table 6.3x): stack depths
 * (the issue: "depths as Mesa reports them"), list nesting, clip planes,
 * viewport dimensions, point and line ranges, subpixel bits, elements
 * hints. Where the spec leaves these free Candela is asked to report what
 * Mesa reports; a difference here is for the lead to weigh. Text. */
// conformance-class: text
// conformance-case: 16x16
#include "harness.h"

typedef struct {
  const char* name;
  GLenum pname;
  int count;
} Query;

#define Q(pname, count) \
  { #pname, pname, count }

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  FILE* out = harness_open_text(&h);
  static const Query kLimits[] = {
      Q(GL_MAX_MODELVIEW_STACK_DEPTH, 1),
      Q(GL_MAX_PROJECTION_STACK_DEPTH, 1),
      Q(GL_MAX_TEXTURE_STACK_DEPTH, 1),
      Q(GL_MAX_ATTRIB_STACK_DEPTH, 1),
      Q(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, 1),
      Q(GL_MAX_LIST_NESTING, 1),
      Q(GL_MAX_CLIP_PLANES, 1),
      Q(GL_MAX_VIEWPORT_DIMS, 2),
      Q(GL_SUBPIXEL_BITS, 1),
      Q(GL_POINT_SIZE_RANGE, 2),
      Q(GL_POINT_SIZE_GRANULARITY, 1),
      Q(GL_LINE_WIDTH_RANGE, 2),
      Q(GL_LINE_WIDTH_GRANULARITY, 1),
      Q(GL_ALIASED_POINT_SIZE_RANGE, 2),
      Q(GL_ALIASED_LINE_WIDTH_RANGE, 2),
      Q(GL_MAX_ELEMENTS_VERTICES, 1),
      Q(GL_MAX_ELEMENTS_INDICES, 1),
      Q(GL_MAX_EVAL_ORDER, 1),
      Q(GL_MAX_NAME_STACK_DEPTH, 1),
      Q(GL_MAX_PIXEL_MAP_TABLE, 1),
  };
  for (size_t q = 0; q < sizeof kLimits / sizeof kLimits[0]; ++q) {
    GLint iv[4] = {-1, -1, -1, -1};
    GLfloat fv[4] = {-1, -1, -1, -1};
    glGetIntegerv(kLimits[q].pname, iv);
    glGetFloatv(kLimits[q].pname, fv);
    fprintf(out, "%s:", kLimits[q].name);
    for (int k = 0; k < kLimits[q].count; ++k) fprintf(out, " %d", iv[k]);
    fprintf(out, " |");
    for (int k = 0; k < kLimits[q].count; ++k) fprintf(out, " %.5g", fv[k]);
    fprintf(out, "  err 0x%04x\n", glGetError());
  }
  fclose(out);
  harness_end(&h);
  return 0;
}
