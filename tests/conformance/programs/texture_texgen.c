/* Texture coordinate generation (spec §2.11.4): GL_OBJECT_LINEAR and
 * GL_EYE_LINEAR planes for s and t (the eye planes given under one
 * modelview and used under another, so their transformation by the inverse
 * modelview at glTexGen shows), GL_SPHERE_MAP on a lit sphere's normals,
 * and q generated too ("q": object-linear s, t and q, a projective
 * texture). The sphere is a UV mesh with exact normals; the texture a
 * checker with GL_REPEAT. */
// conformance-class: filled
// conformance-case: 64x64 object
// conformance-case: 64x64 eye
// conformance-case: 64x64 sphere
// conformance-case: 64x64 q
#define GL_GLEXT_PROTOTYPES 1
#include <math.h>

#include "texture_common.h"

static void sphere(float radius, int slices, int stacks) {
  const float pi = 3.14159265f;
  for (int i = 0; i < stacks; ++i) {
    const float a0 = pi * i / stacks - pi / 2, a1 = pi * (i + 1) / stacks - pi / 2;
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      const float b = 2 * pi * j / slices;
      const float x0 = cosf(a0) * cosf(b), y0 = sinf(a0), z0 = cosf(a0) * sinf(b);
      const float x1 = cosf(a1) * cosf(b), y1 = sinf(a1), z1 = cosf(a1) * sinf(b);
      glNormal3f(x1, y1, z1), glVertex3f(radius * x1, radius * y1, radius * z1);
      glNormal3f(x0, y0, z0), glVertex3f(radius * x0, radius * y0, radius * z0);
    }
    glEnd();
  }
}

static void camera(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -3.2f);
  glRotatef(25, 1, 0.3f, 0);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.1f, 0.15f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  GLubyte texels[4 * 16 * 16];
  const GLubyte a[3] = {240, 200, 40}, b[3] = {40, 60, 200};
  texture_checker(texels, 16, 16, 4, a, b);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  const GLfloat s_plane[4] = {0.8f, 0.1f, 0.3f, 0.5f}, t_plane[4] = {0.0f, 0.9f, -0.4f, 0.25f};
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat light[4] = {0.5f, 1, 1, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  if (harness_variant(&h, "object")) {
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, s_plane);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, t_plane);
  }
  if (harness_variant(&h, "eye")) {
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(30, 0, 0, 1);
    glTranslatef(0.3f, 0, 0);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, s_plane);
    glTexGenfv(GL_T, GL_EYE_PLANE, t_plane);
  }
  if (harness_variant(&h, "sphere")) {
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  }
  if (harness_variant(&h, "q")) {
    const GLfloat q_plane[4] = {0.2f, 0.3f, 0.1f, 1.2f};
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, s_plane);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, t_plane);
    glTexGenfv(GL_Q, GL_OBJECT_PLANE, q_plane);
    glEnable(GL_TEXTURE_GEN_Q);
  }
  camera();
  sphere(1, 24, 16);
  return harness_finish(&h);
}
