/* Shared by the gl_compare workloads: each one is a plain OSMesa C program,
 * compiled twice (against Mesa's libOSMesa and against libcandela-gl), so
 * this header uses only the OSMesa/GL 1.x API and libc.
 *
 * Consumes: the workload's render callback and its work count.
 * Produces on stdout, and nothing else, three lines the driver parses:
 *   seconds <elapsed render time: clock_gettime around the timed frame,
 *            glFinish included, context creation and a warm-up frame excluded>
 *   work <items rendered in the timed frame> <unit: triangles|pixels|lines>
 *   grid <n> <n*n*3 block means of R,G,B, 0..255>   (a coarse image signature)
 * The warm-up frame runs the same calls once untimed, so llvmpipe's shader
 * JIT (and Candela's first-use allocations) are not charged to the render. */
#ifndef CANDELA_BENCH_GL_COMPARE_WORKLOAD_COMMON_H
#define CANDELA_BENCH_GL_COMPARE_WORKLOAD_COMMON_H

/* clock_gettime is POSIX: ask for it even under a strict -std=c11. */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 199309L
#endif

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

enum { kWidth = 512, kHeight = 512, kGridBlocks = 16 };

typedef void (*RenderFrame)(void* user);

/* A fixed-seed LCG so both builds draw exactly the same geometry. */
static unsigned int workload_rng_state = 12345u;
static inline float workload_random01(void) {
  workload_rng_state = workload_rng_state * 1664525u + 1013904223u;
  return (float)(workload_rng_state >> 8) / 16777216.0f;
}

static inline double workload_now_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static inline long workload_count_arg(int argc, char** argv, long fallback) {
  if (argc < 2) return fallback;
  long value = strtol(argv[1], NULL, 10);
  return value > 0 ? value : fallback;
}

/* Block means of the colour buffer: a coarse signature that tolerates the
 * rasterizers' differing edge pixels but shows a wrong or empty image. */
static inline void workload_print_grid(const unsigned char* rgba) {
  const int bw = kWidth / kGridBlocks, bh = kHeight / kGridBlocks;
  printf("grid %d", kGridBlocks);
  for (int by = 0; by < kGridBlocks; ++by) {
    for (int bx = 0; bx < kGridBlocks; ++bx) {
      unsigned long sum[3] = {0, 0, 0};
      for (int y = by * bh; y < (by + 1) * bh; ++y) {
        for (int x = bx * bw; x < (bx + 1) * bw; ++x) {
          const unsigned char* p = rgba + 4 * ((size_t)y * kWidth + (size_t)x);
          for (int c = 0; c < 3; ++c) sum[c] += p[c];
        }
      }
      for (int c = 0; c < 3; ++c) printf(" %lu", sum[c] / (unsigned long)(bw * bh));
    }
  }
  printf("\n");
}

static inline void workload_clear(void) {
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* Creates the context, runs `setup`, one untimed warm-up frame and one timed
 * frame, and prints the three result lines. Returns the exit status. */
static inline int workload_run(void (*setup)(void* user), RenderFrame frame, void* user,
                               double work, const char* unit) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  unsigned char* buffer = (unsigned char*)calloc((size_t)kWidth * kHeight, 4);
  if (ctx == NULL || buffer == NULL) {
    fprintf(stderr, "context creation failed\n");
    return 1;
  }
  if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, kWidth, kHeight)) {
    fprintf(stderr, "OSMesaMakeCurrent failed\n");
    return 1;
  }
  glViewport(0, 0, kWidth, kHeight);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glShadeModel(GL_SMOOTH);
  if (setup != NULL) setup(user);

  workload_clear();
  frame(user);
  glFinish();

  workload_clear();
  glFinish();
  double start = workload_now_seconds();
  frame(user);
  glFinish();
  double elapsed = workload_now_seconds() - start;

  if (glGetError() != GL_NO_ERROR) fprintf(stderr, "GL error during the frame\n");
  printf("seconds %.9f\n", elapsed);
  printf("work %.0f %s\n", work, unit);
  workload_print_grid(buffer);
  OSMesaDestroyContext(ctx);
  free(buffer);
  return 0;
}

#endif
