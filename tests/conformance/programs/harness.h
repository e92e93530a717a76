/* The shared part of every conformance program: argument parsing, OSMesa
 * context creation, read-back and PNG output. Written against GL/osmesa.h and
 * GL/gl.h only, so the same source builds against Mesa's libOSMesa and
 * against libcandela-gl.
 *
 * Command line of every program:   NAME OUTPUT WIDTHxHEIGHT [VARIANT]
 * OUTPUT is a .png (image programs) or a .txt (text programs). VARIANT is a
 * free word that selects the state the program exercises ("flat", "cw", …);
 * "default" when absent.
 */
#ifndef CANDELA_CONFORMANCE_HARNESS_H
#define CANDELA_CONFORMANCE_HARNESS_H

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>

typedef struct Harness {
  const char* output_path;
  const char* variant;
  int width, height;
  OSMesaContext context;
  void* buffer; /* the colour memory handed to OSMesaMakeCurrent */
} Harness;

/* Parses the command line; exits with status 2 on a bad one. */
void harness_parse(Harness* h, int argc, char** argv);

/* Non-zero when the variant is `name`. */
int harness_variant(const Harness* h, const char* name);

/* Creates an OSMESA_RGBA context with a 24-bit depth buffer and 8-bit
 * stencil, allocates a width × height RGBA/UNSIGNED_BYTE buffer and makes it
 * current. Exits with status 3 on failure. */
void harness_begin(Harness* h);

/* As harness_begin with an explicit format, type and depth bits. The buffer
 * holds row_length (>= width, 0 = width) pixels per row of `bytes_per_pixel`. */
void harness_begin_format(Harness* h, GLenum format, GLenum type, int depth_bits,
                          int bytes_per_pixel);

/* As harness_begin with a context from OSMesaCreateContextAttribs(attributes)
 * (a zero-terminated list) on an RGBA/UNSIGNED_BYTE buffer. */
void harness_begin_attributes(Harness* h, const int* attributes);

/* glFinish, glReadPixels(RGBA, UNSIGNED_BYTE), writes the PNG (top row
 * first), destroys the context. Returns the process exit status. */
int harness_finish(Harness* h);

/* Destroys the context without writing anything (text programs). */
void harness_end(Harness* h);

/* Writes width × height RGBA8 pixels whose first row is the *bottom* row
 * (GL order) as a PNG. Returns 0 on success. */
int harness_write_png(const char* path, int width, int height, const unsigned char* rgba);

/* Opens the output for a text program; exits with status 3 on failure. */
FILE* harness_open_text(const Harness* h);

#endif
