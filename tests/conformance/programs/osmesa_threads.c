/* Contexts are current per thread and render independently (issue 3): two
 * threads each create a context, make it current, and draw a different
 * scene with different state into their own buffer at the same time; the
 * main thread's context draws a third. The PNG shows the three buffers side
 * by side (each read straight from its RGBA memory after glFinish). */
// conformance-class: filled
// conformance-case: 48x48
// conformance-case: 80x64
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

typedef struct {
  int index, width, height;
  unsigned char* buffer;
  int ok;
} Job;

static void draw(int index) {
  glClearColor(0.1f * index, 0.2f, 0.3f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glShadeModel(index == 1 ? GL_FLAT : GL_SMOOTH);
  glRotatef(index * 40.0f, 0, 0, 1);
  for (int k = 0; k < 50; ++k) { /* long enough for the threads to overlap */
    glBegin(GL_TRIANGLES);
    glColor3f(1, index == 2, 0), glVertex2f(-0.8f, -0.8f);
    glColor3f(0, 1, index == 0), glVertex2f(0.8f, -0.7f);
    glColor3f(index == 1, 0, 1), glVertex2f(0, 0.8f);
    glEnd();
  }
  glFinish();
}

static void* run(void* arg) {
  Job* job = arg;
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  job->ok =
      context && OSMesaMakeCurrent(context, job->buffer, GL_UNSIGNED_BYTE, job->width, job->height);
  if (job->ok) draw(job->index);
  if (context) OSMesaDestroyContext(context);
  return NULL;
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  Job jobs[3];
  pthread_t threads[2];
  for (int k = 0; k < 3; ++k) {
    jobs[k] = (Job){k, h.width, h.height, calloc((size_t)h.width * h.height, 4), 1};
  }
  for (int k = 1; k < 3; ++k) pthread_create(&threads[k - 1], NULL, run, &jobs[k]);
  draw(0);
  memcpy(jobs[0].buffer, h.buffer, (size_t)h.width * h.height * 4);
  for (int k = 1; k < 3; ++k) pthread_join(threads[k - 1], NULL);
  int total_width = 3 * h.width;
  unsigned char* image = calloc((size_t)total_width * h.height, 4);
  for (int k = 0; k < 3; ++k)
    for (int y = 0; y < h.height; ++y)
      if (jobs[k].ok)
        memcpy(image + ((size_t)y * total_width + k * h.width) * 4,
               jobs[k].buffer + (size_t)y * h.width * 4, (size_t)h.width * 4);
  int status = harness_write_png(h.output_path, total_width, h.height, image);
  for (int k = 0; k < 3; ++k) free(jobs[k].buffer);
  free(image);
  harness_end(&h);
  return status;
}
