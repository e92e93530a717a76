/* glGetLight*, glGetMaterial*, glGet* of the light model and colour
 * material, as text (spec 2.1 §6.1.3, tables 6.11–6.13): initial values;
 * positions and spot directions after modelview transforms; integer forms
 * (colours scaled to the integer range, the rest converted); the material
 * while GL_COLOR_MATERIAL tracks and after it stops; the material after
 * glMaterial between glBegin and glEnd; the range errors (shininess and spot
 * exponent beyond 128, cutoff 91, negative attenuation) leave the values
 * unchanged; GL_COLOR_INDEXES; the light-model and colour-material queries. */
// conformance-class: text
// conformance-case: 16x16
#include <math.h>
#include <stdio.h>

#include "harness.h"

static FILE* out;

static void print_floats(const char* what, const GLfloat* v, int n) {
  fprintf(out, "%s:", what);
  for (int i = 0; i < n; ++i) fprintf(out, " %.6g", v[i]);
  fprintf(out, " error=0x%x\n", glGetError());
}
static void print_ints(const char* what, const GLint* v, int n) {
  fprintf(out, "%s:", what);
  for (int i = 0; i < n; ++i) fprintf(out, " %d", v[i]);
  fprintf(out, " error=0x%x\n", glGetError());
}

static void light(const char* what, GLenum l, GLenum pname, int n) {
  GLfloat f[4] = {-7, -7, -7, -7};
  GLint i[4] = {-7, -7, -7, -7};
  char name[96];
  glGetLightfv(l, pname, f);
  snprintf(name, sizeof name, "light %s fv", what);
  print_floats(name, f, n);
  glGetLightiv(l, pname, i);
  snprintf(name, sizeof name, "light %s iv", what);
  print_ints(name, i, n);
}

static void material(const char* what, GLenum face, GLenum pname, int n) {
  GLfloat f[4] = {-7, -7, -7, -7};
  GLint i[4] = {-7, -7, -7, -7};
  char name[96];
  glGetMaterialfv(face, pname, f);
  snprintf(name, sizeof name, "material %s fv", what);
  print_floats(name, f, n);
  glGetMaterialiv(face, pname, i);
  snprintf(name, sizeof name, "material %s iv", what);
  print_ints(name, i, n);
}

static void state(const char* what, GLenum pname, int n) {
  GLfloat f[4] = {-7, -7, -7, -7};
  GLint i[4] = {-7, -7, -7, -7};
  GLboolean b[4] = {7, 7, 7, 7};
  char name[96];
  glGetFloatv(pname, f);
  snprintf(name, sizeof name, "get %s fv", what);
  print_floats(name, f, n);
  glGetIntegerv(pname, i);
  snprintf(name, sizeof name, "get %s iv", what);
  print_ints(name, i, n);
  glGetBooleanv(pname, b);
  fprintf(out, "get %s bv:", what);
  for (int k = 0; k < n; ++k) fprintf(out, " %d", b[k]);
  fprintf(out, " error=0x%x\n", glGetError());
}

static void set4(GLenum l, GLenum pname, float a, float b, float c, float d) {
  const GLfloat v[4] = {a, b, c, d};
  glLightfv(l, pname, v);
}
static void mat4(GLenum face, GLenum pname, float a, float b, float c, float d) {
  const GLfloat v[4] = {a, b, c, d};
  glMaterialfv(face, pname, v);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);

  fprintf(out, "-- initial\n");
  light("0 diffuse", GL_LIGHT0, GL_DIFFUSE, 4);
  light("1 specular", GL_LIGHT1, GL_SPECULAR, 4);
  light("2 position", GL_LIGHT2, GL_POSITION, 4);
  light("3 spot direction", GL_LIGHT3, GL_SPOT_DIRECTION, 3);
  light("4 cutoff", GL_LIGHT4, GL_SPOT_CUTOFF, 1);
  light("5 constant", GL_LIGHT5, GL_CONSTANT_ATTENUATION, 1);
  material("front ambient", GL_FRONT, GL_AMBIENT, 4);
  material("back diffuse", GL_BACK, GL_DIFFUSE, 4);
  material("front shininess", GL_FRONT, GL_SHININESS, 1);
  material("front indexes", GL_FRONT, GL_COLOR_INDEXES, 3);
  state("model ambient", GL_LIGHT_MODEL_AMBIENT, 4);
  state("local viewer", GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
  state("two side", GL_LIGHT_MODEL_TWO_SIDE, 1);
  state("color control", GL_LIGHT_MODEL_COLOR_CONTROL, 1);
  state("color material face", GL_COLOR_MATERIAL_FACE, 1);
  state("color material parameter", GL_COLOR_MATERIAL_PARAMETER, 1);
  state("max lights", GL_MAX_LIGHTS, 1);

  fprintf(out, "-- transformed\n");
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(1, 2, 3);
  glRotatef(90, 0, 0, 1);
  glScalef(2, 0.5f, 4);
  set4(GL_LIGHT1, GL_POSITION, 1, 1, 1, 1);
  set4(GL_LIGHT2, GL_POSITION, 1, 0.5f, -2, 0);
  set4(GL_LIGHT3, GL_SPOT_DIRECTION, 0.3f, -0.7f, 1.1f, 0);
  glLoadIdentity();
  light("1 position", GL_LIGHT1, GL_POSITION, 4);
  light("2 position", GL_LIGHT2, GL_POSITION, 4);
  light("3 spot direction", GL_LIGHT3, GL_SPOT_DIRECTION, 3);

  fprintf(out, "-- set\n");
  set4(GL_LIGHT4, GL_AMBIENT, -0.5f, 0.25f, 1.5f, 0.75f);
  light("4 ambient", GL_LIGHT4, GL_AMBIENT, 4);
  const GLint icolour[4] = {0x7fffffff, 0x40000000, 0, -0x40000000};
  glLightiv(GL_LIGHT5, GL_SPECULAR, icolour);
  light("5 specular from ints", GL_LIGHT5, GL_SPECULAR, 4);
  glLightf(GL_LIGHT6, GL_SPOT_CUTOFF, 45.5f);
  glLightf(GL_LIGHT6, GL_SPOT_EXPONENT, 12.75f);
  glLighti(GL_LIGHT6, GL_LINEAR_ATTENUATION, 3);
  glLightf(GL_LIGHT6, GL_QUADRATIC_ATTENUATION, 0.6f);
  light("6 cutoff", GL_LIGHT6, GL_SPOT_CUTOFF, 1);
  light("6 exponent", GL_LIGHT6, GL_SPOT_EXPONENT, 1);
  light("6 linear", GL_LIGHT6, GL_LINEAR_ATTENUATION, 1);
  light("6 quadratic", GL_LIGHT6, GL_QUADRATIC_ATTENUATION, 1);
  const GLint ipos[4] = {3, -4, 5, 1};
  glLightiv(GL_LIGHT7, GL_POSITION, ipos);
  light("7 position from ints", GL_LIGHT7, GL_POSITION, 4);
  mat4(GL_FRONT, GL_SPECULAR, 0.1f, 0.2f, 0.3f, 0.4f);
  mat4(GL_BACK, GL_EMISSION, -1, 2, 0.5f, 1);
  mat4(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, 0.6f, 0.5f, 0.4f, 0.3f);
  glMaterialf(GL_FRONT, GL_SHININESS, 33.6f);
  glMateriali(GL_BACK, GL_SHININESS, 7);
  material("front specular", GL_FRONT, GL_SPECULAR, 4);
  material("back emission", GL_BACK, GL_EMISSION, 4);
  material("front ambient", GL_FRONT, GL_AMBIENT, 4);
  material("back diffuse", GL_BACK, GL_DIFFUSE, 4);
  material("front shininess", GL_FRONT, GL_SHININESS, 1);
  material("back shininess", GL_BACK, GL_SHININESS, 1);
  const GLfloat indexes[3] = {1.5f, 2.5f, 7};
  glMaterialfv(GL_BACK, GL_COLOR_INDEXES, indexes);
  material("back indexes", GL_BACK, GL_COLOR_INDEXES, 3);
  const GLfloat ambient[4] = {0.1f, 0.3f, 0.5f, 0.7f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 5);
  glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.5f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  state("model ambient", GL_LIGHT_MODEL_AMBIENT, 4);
  state("local viewer", GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
  state("two side", GL_LIGHT_MODEL_TWO_SIDE, 1);
  state("color control", GL_LIGHT_MODEL_COLOR_CONTROL, 1);

  fprintf(out, "-- errors\n");
  glMaterialf(GL_FRONT, GL_SHININESS, 128.5f);
  glMaterialf(GL_FRONT, GL_SHININESS, -0.5f);
  glLightf(GL_LIGHT6, GL_SPOT_EXPONENT, 129);
  glLightf(GL_LIGHT6, GL_SPOT_CUTOFF, 91);
  glLightf(GL_LIGHT6, GL_SPOT_CUTOFF, -1);
  glLightf(GL_LIGHT6, GL_LINEAR_ATTENUATION, -0.1f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FRONT);
  glMaterialf(GL_FRONT_LEFT, GL_SHININESS, 1);
  glLightf(GL_LIGHT0 + 8, GL_SPOT_CUTOFF, 10);
  fprintf(out, "after errors: error=0x%x\n", glGetError());
  material("front shininess", GL_FRONT, GL_SHININESS, 1);
  light("6 exponent", GL_LIGHT6, GL_SPOT_EXPONENT, 1);
  light("6 cutoff", GL_LIGHT6, GL_SPOT_CUTOFF, 1);
  light("6 linear", GL_LIGHT6, GL_LINEAR_ATTENUATION, 1);
  glLightf(GL_LIGHT6, GL_SPOT_CUTOFF, 180);
  glMaterialf(GL_FRONT, GL_SHININESS, 128);
  light("6 cutoff 180", GL_LIGHT6, GL_SPOT_CUTOFF, 1);
  material("front shininess 128", GL_FRONT, GL_SHININESS, 1);

  fprintf(out, "-- color material\n");
  glColor4f(0.25f, 0.5f, 0.75f, 1);
  glColorMaterial(GL_BACK, GL_SPECULAR);
  glEnable(GL_COLOR_MATERIAL);
  material("tracking back specular", GL_BACK, GL_SPECULAR, 4);
  material("tracking front specular", GL_FRONT, GL_SPECULAR, 4);
  glColor4f(1, 0, 0.5f, 0.5f);
  mat4(GL_BACK, GL_SPECULAR, 0, 1, 0, 1); /* ignored: tracked */
  material("tracking back specular after glColor", GL_BACK, GL_SPECULAR, 4);
  glDisable(GL_COLOR_MATERIAL);
  glColor4f(0, 0, 0, 0);
  material("latched back specular", GL_BACK, GL_SPECULAR, 4);
  state("color material face", GL_COLOR_MATERIAL_FACE, 1);
  state("color material parameter", GL_COLOR_MATERIAL_PARAMETER, 1);

  fprintf(out, "-- begin/end\n");
  glBegin(GL_TRIANGLES);
  mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.8f, 0.7f, 0.6f);
  glVertex2f(0, 0);
  mat4(GL_FRONT, GL_DIFFUSE, 0.1f, 0.2f, 0.3f, 0.4f);
  glVertex2f(1, 0);
  glVertex2f(0, 1);
  glEnd();
  material("front diffuse after glEnd", GL_FRONT, GL_DIFFUSE, 4);
  fprintf(out, "error=0x%x\n", glGetError());
  fclose(out);
  harness_end(&h);
  return 0;
}
