/* The GL 1.4 vertex-stage state and its errors (§2.7, §2.8, §3.3, §3.9):
 * glPointParameter's four values (initial, set, pushed with GL_POINT_BIT,
 * compiled into lists), the current secondary colour (every type of
 * glSecondaryColor3, GL_CURRENT_BIT, glGetIntegerv's normalised form), the
 * secondary-colour and fog-coordinate arrays (size, type, stride, pointer,
 * enable, glPushClientAttrib), GL_COLOR_SUM, and the errors of
 * glPointParameter, glSecondaryColorPointer, glFogCoordPointer,
 * glMultiDrawArrays and glMultiDrawElements, executed and from lists.
 * Left out where Mesa departs from GL 1.4 (Candela's gl tests check the
 * spec there): glSecondaryColorPointer with size 4 (Mesa takes GL 3's
 * sizes; 1.4 allows 3 only); the array state after a failed pointer call
 * (Mesa 22.3 keeps a rejected negative stride); GL_COLOR_SUM restored by
 * glPopAttrib (table 6.15 puts it in the fog and enable groups; Mesa's pop
 * restores it with neither); GL_POINT_SPRITE_COORD_ORIGIN (GL 2.0). */
// conformance-class: text
// conformance-case: 40x30
#define GL_GLEXT_PROTOTYPES 1

#include "error_report.h"

/* No primitive mode (GL_POLYGON + 1 is GL 3.2's GL_LINES_ADJACENCY to Mesa). */
#define kBadMode 0x1234

static GLfloat data[64];

static void print_floats(const char* name, GLenum pname, int n) {
  GLfloat v[4] = {-7, -7, -7, -7};
  glGetFloatv(pname, v);
  fprintf(out, "%s:", name);
  for (int i = 0; i < n; ++i) fprintf(out, " %.6g", v[i]);
  fprintf(out, "  (error 0x%04x)\n", glGetError());
}

static void print_ints(const char* name, GLenum pname, int n) {
  GLint v[4] = {-7, -7, -7, -7};
  glGetIntegerv(pname, v);
  fprintf(out, "%s:", name);
  for (int i = 0; i < n; ++i) fprintf(out, " %d", v[i]);
  fprintf(out, "  (error 0x%04x)\n", glGetError());
}

static void print_point_state(const char* when) {
  fprintf(out, "-- point state %s\n", when);
  print_floats("GL_POINT_SIZE_MIN", GL_POINT_SIZE_MIN, 1);
  print_floats("GL_POINT_SIZE_MAX", GL_POINT_SIZE_MAX, 1);
  print_floats("GL_POINT_FADE_THRESHOLD_SIZE", GL_POINT_FADE_THRESHOLD_SIZE, 1);
  print_floats("GL_POINT_DISTANCE_ATTENUATION", GL_POINT_DISTANCE_ATTENUATION, 3);
  print_ints("GL_POINT_SIZE_MAX (int)", GL_POINT_SIZE_MAX, 1);
}

static void print_array_state(const char* when) {
  GLvoid* pointer = (GLvoid*)1;
  fprintf(out, "-- array state %s\n", when);
  fprintf(out, "enabled: secondary %d fog %d\n", glIsEnabled(GL_SECONDARY_COLOR_ARRAY),
          glIsEnabled(GL_FOG_COORD_ARRAY));
  print_ints("GL_SECONDARY_COLOR_ARRAY", GL_SECONDARY_COLOR_ARRAY, 1);
  print_ints("GL_SECONDARY_COLOR_ARRAY_SIZE", GL_SECONDARY_COLOR_ARRAY_SIZE, 1);
  print_ints("GL_SECONDARY_COLOR_ARRAY_TYPE", GL_SECONDARY_COLOR_ARRAY_TYPE, 1);
  print_ints("GL_SECONDARY_COLOR_ARRAY_STRIDE", GL_SECONDARY_COLOR_ARRAY_STRIDE, 1);
  glGetPointerv(GL_SECONDARY_COLOR_ARRAY_POINTER, &pointer);
  fprintf(out, "GL_SECONDARY_COLOR_ARRAY_POINTER: data + %ld\n",
          pointer ? (long)((const GLfloat*)pointer - data) : -1L);
  print_ints("GL_FOG_COORD_ARRAY", GL_FOG_COORD_ARRAY, 1);
  print_ints("GL_FOG_COORD_ARRAY_TYPE", GL_FOG_COORD_ARRAY_TYPE, 1);
  print_ints("GL_FOG_COORD_ARRAY_STRIDE", GL_FOG_COORD_ARRAY_STRIDE, 1);
  pointer = (GLvoid*)1;
  glGetPointerv(GL_FOG_COORD_ARRAY_POINTER, &pointer);
  fprintf(out, "GL_FOG_COORD_ARRAY_POINTER: data + %ld  (error 0x%04x)\n",
          pointer ? (long)((const GLfloat*)pointer - data) : -1L, glGetError());
}

static void secondary_colors(void) {
  fprintf(out, "-- secondary colour\n");
  print_floats("initial", GL_CURRENT_SECONDARY_COLOR, 4);
  glSecondaryColor3f(0.5f, 0.25f, 2.0f);
  print_floats("3f (0.5, 0.25, 2)", GL_CURRENT_SECONDARY_COLOR, 4);
  print_ints("3f as integers", GL_CURRENT_SECONDARY_COLOR, 4);
  glSecondaryColor3b(-128, 127, 0);
  print_floats("3b", GL_CURRENT_SECONDARY_COLOR, 3);
  glSecondaryColor3s(-32768, 32767, 100);
  print_floats("3s", GL_CURRENT_SECONDARY_COLOR, 3);
  glSecondaryColor3i(-2147483647 - 1, 2147483647, 0);
  print_floats("3i", GL_CURRENT_SECONDARY_COLOR, 3);
  glSecondaryColor3ub(255, 0, 128);
  print_floats("3ub", GL_CURRENT_SECONDARY_COLOR, 3);
  glSecondaryColor3us(65535, 0, 32768);
  print_floats("3us", GL_CURRENT_SECONDARY_COLOR, 3);
  glSecondaryColor3ui(4294967295u, 0, 2147483648u);
  print_floats("3ui", GL_CURRENT_SECONDARY_COLOR, 3);
  glSecondaryColor3d(-0.5, 0.125, 1.5);
  print_floats("3d", GL_CURRENT_SECONDARY_COLOR, 4);
  const GLubyte ubv[3] = {10, 20, 30};
  glSecondaryColor3ubvEXT(ubv);
  print_floats("3ubvEXT", GL_CURRENT_SECONDARY_COLOR, 3);
  glBegin(GL_POINTS);
  glSecondaryColor3f(0.7f, 0.6f, 0.5f);
  glEnd();
  print_floats("inside glBegin", GL_CURRENT_SECONDARY_COLOR, 4);
  glPushAttrib(GL_CURRENT_BIT);
  glSecondaryColor3f(1, 1, 1);
  glPopAttrib();
  print_floats("after GL_CURRENT_BIT pop", GL_CURRENT_SECONDARY_COLOR, 3);
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glSecondaryColor3f(0.1f, 0.2f, 0.3f);
  glEndList();
  print_floats("after compiling", GL_CURRENT_SECONDARY_COLOR, 3);
  glCallList(list);
  print_floats("after calling", GL_CURRENT_SECONDARY_COLOR, 3);
  fprintf(out, "GL_COLOR_SUM initially %d\n", glIsEnabled(GL_COLOR_SUM));
  glEnable(GL_COLOR_SUM);
  fprintf(out, "GL_COLOR_SUM enabled %d\n", glIsEnabled(GL_COLOR_SUM));
  glDisable(GL_COLOR_SUM);
}

static void point_parameters(void) {
  print_point_state("initial");
  CHECK(glPointParameterf(GL_POINT_SIZE_MIN, -1));
  CHECK(glPointParameterf(GL_POINT_SIZE_MAX, -0.5f));
  CHECK(glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, -2));
  CHECK(glPointParameteri(GL_POINT_SIZE_MIN, -3));
  CHECK(glPointParameterf(GL_POINT_SIZE, 2));
  CHECK(glPointParameterf(GL_POINT_SIZE_MIN + 100, 2));
  CHECK(glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 2));
  print_point_state("after the errors");
  const GLfloat negative[3] = {-1, -2, -3};
  CHECK(glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, negative));
  const GLint integers[3] = {2, 3, 4};
  CHECK(glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, integers));
  CHECK(glPointParameterf(GL_POINT_SIZE_MIN, 4.5f));
  CHECK(glPointParameterf(GL_POINT_SIZE_MAX, 2.25f));
  CHECK(glPointParameteri(GL_POINT_FADE_THRESHOLD_SIZE, 3));
  CHECK_IN_BEGIN(glPointParameterf(GL_POINT_SIZE_MIN, 1));
  print_point_state("set");
  glPushAttrib(GL_POINT_BIT);
  glPointParameterf(GL_POINT_SIZE_MIN, 1);
  glPointParameterfARB(GL_POINT_SIZE_MAX, 100);
  glPointParameterfEXT(GL_POINT_FADE_THRESHOLD_SIZE, 7);
  const GLfloat linear[3] = {0, 1, 0};
  glPointParameterfvARB(GL_POINT_DISTANCE_ATTENUATION, linear);
  print_point_state("changed");
  glPopAttrib();
  print_point_state("after GL_POINT_BIT pop");
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPointParameterf(GL_POINT_SIZE_MIN, 0.5f);
  glPointParameterfvEXT(GL_POINT_DISTANCE_ATTENUATION, linear);
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, -1);
  glEndList();
  report("compiling glPointParameter");
  print_point_state("after compiling");
  glCallList(list);
  report("calling glPointParameter");
  print_point_state("after calling");
}

static void arrays(void) {
  print_array_state("initial");
  CHECK(glSecondaryColorPointer(2, GL_FLOAT, 0, data));
  CHECK(glSecondaryColorPointer(3, GL_FLOAT, -1, data));
  CHECK(glSecondaryColorPointer(3, GL_RGB, 0, data));
  CHECK(glSecondaryColorPointer(1, GL_RGB, 0, data));
  CHECK(glFogCoordPointer(GL_INT, 0, data));
  CHECK(glFogCoordPointer(GL_UNSIGNED_BYTE, 0, data));
  CHECK(glFogCoordPointer(GL_FLOAT, -4, data));
  CHECK_IN_BEGIN(glFogCoordPointer(GL_FLOAT, 0, data));
  CHECK_IN_BEGIN(glSecondaryColorPointer(3, GL_FLOAT, 0, data));
  CHECK(glSecondaryColorPointer(3, GL_UNSIGNED_SHORT, 12, data + 1));
  CHECK(glFogCoordPointer(GL_DOUBLE, 24, data + 2));
  CHECK(glEnableClientState(GL_SECONDARY_COLOR_ARRAY));
  CHECK(glEnableClientState(GL_FOG_COORD_ARRAY));
  print_array_state("set");
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glSecondaryColorPointerEXT(3, GL_BYTE, 0, data + 3);
  glFogCoordPointerEXT(GL_FLOAT, 4, data + 4);
  glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
  glDisableClientState(GL_FOG_COORD_ARRAY);
  print_array_state("changed");
  glPopClientAttrib();
  print_array_state("after the pop");
  /* Compiling a pointer command executes it (client state, §5.4). */
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glFogCoordPointer(GL_FLOAT, 8, data + 5);
  glEndList();
  print_array_state("after compiling glFogCoordPointer");
  /* glInterleavedArrays leaves both arrays as they are (Mesa too). */
  glInterleavedArrays(GL_C3F_V3F, 0, data);
  print_array_state("after glInterleavedArrays");
  glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
  glDisableClientState(GL_FOG_COORD_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

static void multi_draw(void) {
  static GLfloat vertices[8] = {0, 0, 0.5f, 0, 0.5f, 0.5f, 0, 0.5f};
  glVertexPointer(2, GL_FLOAT, 0, vertices);
  glEnableClientState(GL_VERTEX_ARRAY);
  const GLint first[3] = {0, 1, 0};
  const GLsizei count[3] = {3, 2, 4}, negative[3] = {3, -1, 4};
  static const GLubyte elements[4] = {0, 1, 2, 3};
  const GLvoid* const lists[3] = {elements, elements, elements};
  CHECK(glMultiDrawArrays(GL_TRIANGLES, first, count, 3));
  CHECK(glMultiDrawArrays(GL_TRIANGLES, first, count, 0));
  CHECK(glMultiDrawArrays(GL_TRIANGLES, first, count, -1));
  CHECK(glMultiDrawArrays(GL_TRIANGLES, first, negative, 3));
  CHECK(glMultiDrawArrays(kBadMode, first, count, 3));
  CHECK(glMultiDrawArrays(kBadMode, first, negative, 3));
  CHECK(glMultiDrawArrays(kBadMode, first, count, 0));
  CHECK(glMultiDrawArrays(kBadMode, first, count, -1));
  CHECK(glMultiDrawArraysEXT(GL_LINES, first, negative, 3));
  CHECK_IN_BEGIN(glMultiDrawArrays(GL_TRIANGLES, first, count, 3));
  CHECK(glMultiDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_BYTE, lists, 3));
  CHECK(glMultiDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_BYTE, lists, -2));
  CHECK(glMultiDrawElements(GL_TRIANGLES, negative, GL_UNSIGNED_BYTE, lists, 3));
  CHECK(glMultiDrawElements(GL_TRIANGLES, count, GL_FLOAT, lists, 3));
  CHECK(glMultiDrawElements(GL_TRIANGLES, negative, GL_FLOAT, lists, 3));
  CHECK(glMultiDrawElements(kBadMode, count, GL_UNSIGNED_BYTE, lists, 3));
  CHECK(glMultiDrawElements(kBadMode, count, GL_FLOAT, lists, 3));
  CHECK(glMultiDrawElements(kBadMode, negative, GL_UNSIGNED_BYTE, lists, 3));
  CHECK(glMultiDrawElementsEXT(GL_TRIANGLES, count, GL_UNSIGNED_SHORT, lists, -1));
  CHECK_IN_BEGIN(glMultiDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_BYTE, lists, 3));
  /* Compiled: the errors come at playback. */
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glMultiDrawArrays(GL_TRIANGLES, first, count, -1);
  glEndList();
  report("compiling glMultiDrawArrays(primcount -1)");
  glCallList(list);
  report("calling glMultiDrawArrays(primcount -1)");
  glNewList(list, GL_COMPILE);
  glMultiDrawElements(kBadMode, count, GL_UNSIGNED_BYTE, lists, 1);
  glEndList();
  report("compiling glMultiDrawElements(bad mode)");
  glCallList(list);
  report("calling glMultiDrawElements(bad mode)");
  glDisableClientState(GL_VERTEX_ARRAY);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);
  point_parameters();
  secondary_colors();
  arrays();
  multi_draw();
  fclose(out);
  harness_end(&h);
  return 0;
}
