/* Workload 8: textured triangles, the texturing route of the fragment
 * stage (src/pipeline/fragment_texture.hpp). N (default 20000) triangles
 * of about 400 pixels each at random places in 512x512, each mapping a
 * random 1/4 of a 64x64 RGBA texture with its full mipmap chain, trilinear
 * filtering (GL_LINEAR_MIPMAP_LINEAR), GL_MODULATE with a smooth colour,
 * no depth test. Metric: triangles/s.
 * Usage: textured_triangles [triangle_count] */
#include "workload_common.h"

typedef struct {
  long count;
  float* xy;  /* 6 floats per triangle */
  float* st;  /* 6 floats per triangle */
  float* rgb; /* 9 floats per triangle */
} TexturedTriangles;

/* A 64x64 checker of coloured tiles and its mipmaps, box-filtered. */
static void load_texture(void) {
  static unsigned char level[64 * 64 * 4], next[32 * 32 * 4];
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      unsigned char* p = level + 4 * (j * 64 + i);
      const int tile = ((i / 8) + (j / 8)) & 1;
      p[0] = (unsigned char)(tile ? 240 : i * 4);
      p[1] = (unsigned char)(tile ? j * 4 : 60);
      p[2] = (unsigned char)(tile ? 30 : 200);
      p[3] = 255;
    }
  GLuint name;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  for (int size = 64, lod = 0; size >= 1; size /= 2, ++lod) {
    glTexImage2D(GL_TEXTURE_2D, lod, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, level);
    const int half = size / 2;
    for (int j = 0; j < half; ++j)
      for (int i = 0; i < half; ++i)
        for (int c = 0; c < 4; ++c) {
          const int sum = level[4 * ((2 * j) * size + 2 * i) + c] +
                          level[4 * ((2 * j) * size + 2 * i + 1) + c] +
                          level[4 * ((2 * j + 1) * size + 2 * i) + c] +
                          level[4 * ((2 * j + 1) * size + 2 * i + 1) + c];
          next[4 * (j * half + i) + c] = (unsigned char)((sum + 2) / 4);
        }
    for (int k = 0; k < half * half * 4; ++k) level[k] = next[k];
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
}

static void setup(void* user) {
  TexturedTriangles* s = (TexturedTriangles*)user;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, kWidth, 0.0, kHeight, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  load_texture();
  for (long t = 0; t < s->count; ++t) {
    float cx = workload_random01() * (kWidth - 32) + 1.0f;
    float cy = workload_random01() * (kHeight - 32) + 1.0f;
    float s0 = workload_random01(), t0 = workload_random01();
    const float offsets[6] = {0.0f, 0.0f, 28.3f, 1.4f, 2.7f, 27.9f};
    const float st[6] = {0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.5f};
    for (int v = 0; v < 3; ++v) {
      s->xy[6 * t + 2 * v + 0] = cx + offsets[2 * v];
      s->xy[6 * t + 2 * v + 1] = cy + offsets[2 * v + 1];
      s->st[6 * t + 2 * v + 0] = s0 + st[2 * v];
      s->st[6 * t + 2 * v + 1] = t0 + st[2 * v + 1];
      for (int c = 0; c < 3; ++c) s->rgb[9 * t + 3 * v + c] = 0.5f + 0.5f * workload_random01();
    }
  }
}

static void frame(void* user) {
  const TexturedTriangles* s = (const TexturedTriangles*)user;
  glBegin(GL_TRIANGLES);
  for (long i = 0; i < 3 * s->count; ++i) {
    glColor3fv(s->rgb + 3 * i);
    glTexCoord2fv(s->st + 2 * i);
    glVertex2fv(s->xy + 2 * i);
  }
  glEnd();
}

int main(int argc, char** argv) {
  TexturedTriangles s;
  s.count = workload_count_arg(argc, argv, 20000);
  s.xy = (float*)malloc(sizeof(float) * 6 * (size_t)s.count);
  s.st = (float*)malloc(sizeof(float) * 6 * (size_t)s.count);
  s.rgb = (float*)malloc(sizeof(float) * 9 * (size_t)s.count);
  if (s.xy == NULL || s.st == NULL || s.rgb == NULL) return 1;
  int status = workload_run(setup, frame, &s, (double)s.count, "triangles");
  free(s.xy);
  free(s.st);
  free(s.rgb);
  return status;
}
