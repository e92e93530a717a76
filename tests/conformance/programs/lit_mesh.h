/* Tessellated meshes and small helpers for the lighting programs
 * (light_*.c, material_*.c, normal_*.c): a UV sphere, a grid and a torus with
 * exact per-vertex normals, fine enough that Gouraud interpolation of the lit
 * colours shows, and a perspective camera looking down -z. Header-only
 * (static functions), C99, GL/gl.h only, so both builds of a program use the
 * same geometry. No GLU: the meshes are written out here.
 */
#ifndef CANDELA_CONFORMANCE_LIT_MESH_H
#define CANDELA_CONFORMANCE_LIT_MESH_H

#include <GL/gl.h>
#include <math.h>

#define LIT_PI 3.14159265358979323846

/* Projection glFrustum with the viewport's aspect ratio (near 1, far 30),
 * modelview identity, depth test on, colour and depth cleared. */
static inline void lit_camera(int width, int height) {
  const double aspect = (double)width / (double)height;
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
}

/* Vector forms of glLight / glMaterial / glLightModel, for brevity. */
static inline void lit_light4(GLenum light, GLenum pname, float a, float b, float c, float d) {
  const GLfloat v[4] = {a, b, c, d};
  glLightfv(light, pname, v);
}
static inline void lit_material4(GLenum face, GLenum pname, float a, float b, float c, float d) {
  const GLfloat v[4] = {a, b, c, d};
  glMaterialfv(face, pname, v);
}
static inline void lit_model_ambient(float a, float b, float c, float d) {
  const GLfloat v[4] = {a, b, c, d};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
}

/* One sphere vertex at longitude u, latitude v (radians), normal first. */
static inline void lit_sphere_vertex(float cx, float cy, float cz, float r, double u, double v) {
  const float nx = (float)(cos(v) * cos(u)), ny = (float)sin(v), nz = (float)(cos(v) * sin(u));
  glNormal3f(nx, ny, nz);
  glVertex3f(cx + r * nx, cy + r * ny, cz + r * nz);
}

/* A UV sphere of `stacks` quad strips of `slices` quads, counter-clockwise
 * seen from outside, exact sphere normals. */
static inline void lit_sphere(float cx, float cy, float cz, float r, int slices, int stacks) {
  for (int j = 0; j < stacks; ++j) {
    const double v0 = -LIT_PI / 2 + LIT_PI * j / stacks;
    const double v1 = -LIT_PI / 2 + LIT_PI * (j + 1) / stacks;
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= slices; ++i) {
      const double u = -2 * LIT_PI * i / slices;
      lit_sphere_vertex(cx, cy, cz, r, u, v1);
      lit_sphere_vertex(cx, cy, cz, r, u, v0);
    }
    glEnd();
  }
}

/* A grid in the plane z = `z` over [x0, x1] × [y0, y1], n × n quads as
 * triangle strips, normal (0, 0, 1), counter-clockwise seen from +z. */
static inline void lit_grid(float x0, float y0, float x1, float y1, float z, int n) {
  glNormal3f(0, 0, 1);
  for (int j = 0; j < n; ++j) {
    const float ya = y0 + (y1 - y0) * j / n, yb = y0 + (y1 - y0) * (j + 1) / n;
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= n; ++i) {
      const float x = x0 + (x1 - x0) * i / n;
      glVertex3f(x, yb, z);
      glVertex3f(x, ya, z);
    }
    glEnd();
  }
}

/* A torus around the z axis: ring radius R, tube radius r, counter-clockwise
 * seen from outside. */
static inline void lit_torus_vertex(float R, float r, double u, double v) {
  const float nx = (float)(cos(v) * cos(u)), ny = (float)(cos(v) * sin(u)), nz = (float)sin(v);
  glNormal3f(nx, ny, nz);
  glVertex3f((float)((R + r * cos(v)) * cos(u)), (float)((R + r * cos(v)) * sin(u)), r * nz);
}
static inline void lit_torus(float R, float r, int rings, int sides) {
  for (int j = 0; j < sides; ++j) {
    const double v0 = 2 * LIT_PI * j / sides, v1 = 2 * LIT_PI * (j + 1) / sides;
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= rings; ++i) {
      const double u = 2 * LIT_PI * i / rings;
      lit_torus_vertex(R, r, u, v1);
      lit_torus_vertex(R, r, u, v0);
    }
    glEnd();
  }
}

#endif
