/* The error-checking helpers of the text programs that compare glGetError
 * with Mesa's (errors.c, pixel_errors.c): each check prints the call, the
 * first error it left and, if any, the next. `out` is the program's output,
 * opened with harness_open_text. */
#ifndef CANDELA_CONFORMANCE_ERROR_REPORT_H
#define CANDELA_CONFORMANCE_ERROR_REPORT_H

#include "harness.h"

static FILE* out;

static void report(const char* what) {
  GLenum first = glGetError();
  GLenum second = glGetError();
  fprintf(out, "%-72s 0x%04x", what, first);
  if (second != GL_NO_ERROR) fprintf(out, " then 0x%04x", second);
  fprintf(out, "\n");
}

#define CHECK(call) \
  do {              \
    call;           \
    report(#call);  \
  } while (0)

/* A call made between glBegin and glEnd; the error is read after glEnd. */
#define CHECK_IN_BEGIN(call)        \
  do {                              \
    glBegin(GL_POINTS);             \
    call;                           \
    glEnd();                        \
    report("in Begin/End: " #call); \
  } while (0)

#endif
