/* glInterleavedArrays: every format, with stride 0 (packed) and an explicit
 * stride; the format sets (and disables) the client arrays itself. Each
 * variant draws a colour-ramped triangle fan through the arrays it defines. */
// conformance-class: filled
// conformance-case: 64x64 V2F
// conformance-case: 64x64 V3F
// conformance-case: 64x64 C4UB_V2F
// conformance-case: 64x64 C4UB_V3F
// conformance-case: 64x64 C3F_V3F
// conformance-case: 64x64 N3F_V3F
// conformance-case: 64x64 C4F_N3F_V3F
// conformance-case: 64x64 T2F_V3F
// conformance-case: 64x64 T4F_V4F
// conformance-case: 64x64 T2F_C4UB_V3F
// conformance-case: 64x64 T2F_C3F_V3F
// conformance-case: 64x64 T2F_N3F_V3F
// conformance-case: 64x64 T2F_C4F_N3F_V3F
// conformance-case: 64x64 T4F_C4F_N3F_V4F
// conformance-case: 96x96 C3F_V3F_stride
#include <math.h>
#include <string.h>

#include "harness.h"

typedef struct {
  const char* name;
  GLenum format;
  int t, c, n, v; /* component counts */
  int ub;         /* colour as 4 unsigned bytes */
} Format;

static const Format kFormats[] = {
    {"V2F", GL_V2F, 0, 0, 0, 2, 0},
    {"V3F", GL_V3F, 0, 0, 0, 3, 0},
    {"C4UB_V2F", GL_C4UB_V2F, 0, 4, 0, 2, 1},
    {"C4UB_V3F", GL_C4UB_V3F, 0, 4, 0, 3, 1},
    {"C3F_V3F", GL_C3F_V3F, 0, 3, 0, 3, 0},
    {"N3F_V3F", GL_N3F_V3F, 0, 0, 3, 3, 0},
    {"C4F_N3F_V3F", GL_C4F_N3F_V3F, 0, 4, 3, 3, 0},
    {"T2F_V3F", GL_T2F_V3F, 2, 0, 0, 3, 0},
    {"T4F_V4F", GL_T4F_V4F, 4, 0, 0, 4, 0},
    {"T2F_C4UB_V3F", GL_T2F_C4UB_V3F, 2, 4, 0, 3, 1},
    {"T2F_C3F_V3F", GL_T2F_C3F_V3F, 2, 3, 0, 3, 0},
    {"T2F_N3F_V3F", GL_T2F_N3F_V3F, 2, 0, 3, 3, 0},
    {"T2F_C4F_N3F_V3F", GL_T2F_C4F_N3F_V3F, 2, 4, 3, 3, 0},
    {"T4F_C4F_N3F_V4F", GL_T4F_C4F_N3F_V4F, 4, 4, 3, 4, 0},
};

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  int extra_stride = strstr(h.variant, "_stride") != NULL;
  const Format* f = &kFormats[0];
  for (size_t i = 0; i < sizeof kFormats / sizeof kFormats[0]; ++i)
    if (strncmp(h.variant, kFormats[i].name, strlen(kFormats[i].name)) == 0 &&
        (h.variant[strlen(kFormats[i].name)] == 0 || extra_stride))
      f = &kFormats[i];
  /* A stale colour array must be switched off by formats without colour. */
  static const GLfloat stale[64] = {1};
  glColorPointer(3, GL_FLOAT, 0, stale);
  glEnableClientState(GL_COLOR_ARRAY);
  glColor3f(0.9f, 0.6f, 0.2f);

  enum { kVertices = 10 };
  unsigned char data[kVertices * 96];
  memset(data, 0, sizeof data);
  int ub_bytes = f->ub ? 4 : 0;
  int size = (f->t + (f->ub ? 0 : f->c) + f->n + f->v) * 4 + ub_bytes;
  int stride = extra_stride ? size + 12 : 0;
  int step = stride ? stride : size;
  for (int k = 0; k < kVertices; ++k) {
    unsigned char* p = data + k * step;
    float a = k * 6.2831853f / (kVertices - 2);
    float values[16];
    int n = 0;
    for (int i = 0; i < f->t; ++i) values[n++] = 0.1f * i;
    memcpy(p, values, n * 4);
    p += n * 4;
    float col[4] = {0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), k / 9.0f, 1};
    if (f->ub) {
      for (int i = 0; i < 4; ++i) p[i] = (unsigned char)(col[i] * 255);
      p += 4;
    } else if (f->c) {
      memcpy(p, col, f->c * 4);
      p += f->c * 4;
    }
    float normal[3] = {0, 0, 1};
    if (f->n) memcpy(p, normal, 12), p += 12;
    float r = k == 0 ? 0 : 0.85f;
    float v[4] = {r * cosf(a) * 2, r * sinf(a) * 2, 0, 2}; /* w = 2 for V4F */
    if (f->v < 4) v[0] *= 0.5f, v[1] *= 0.5f;
    memcpy(p, v, f->v * 4);
  }
  glInterleavedArrays(f->format, stride, data);
  glDrawArrays(GL_TRIANGLE_FAN, 0, kVertices);
  return harness_finish(&h);
}
