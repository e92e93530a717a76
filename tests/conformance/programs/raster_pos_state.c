/* The current raster position's state (spec §2.13, table 6.5) after
 * glRasterPos in every form (2/3/4 components, integer and float, vector
 * forms), under a perspective projection, a viewport and a depth range,
 * with lighting (the raster colour is lit), when clipped by the view volume
 * or a user clip plane (invalid, the rest unchanged), after glBitmap's move,
 * after glWindowPos (depth range mapped and clamped), through a display
 * list, across glPushAttrib(GL_CURRENT_BIT); and the errors of glBitmap and
 * glRasterPos. A text program. */
// conformance-class: text
// conformance-case: 64x48
#define GL_GLEXT_PROTOTYPES 1 /* glWindowPos (GL 1.4) */
#include "harness.h"

static FILE* out;
static const GLubyte kDot[1] = {0x80};

static void print_state(const char* label) {
  GLfloat position[4], color[4], distance, texcoords[4];
  GLboolean valid;
  glGetFloatv(GL_CURRENT_RASTER_POSITION, position);
  glGetFloatv(GL_CURRENT_RASTER_COLOR, color);
  glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &distance);
  glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, texcoords);
  glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  fprintf(out, "%-22s valid %d pos %.4f %.4f %.6f %.4f color %.4f %.4f %.4f %.4f", label, valid,
          position[0], position[1], position[2], position[3], color[0], color[1], color[2],
          color[3]);
  fprintf(out, " dist %.4f tex %.3f %.3f %.3f %.3f error 0x%x\n", distance, texcoords[0],
          texcoords[1], texcoords[2], texcoords[3], glGetError());
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);
  print_state("initial");
  glColor4f(0.25f, 0.5f, 0.75f, 1);
  glTexCoord4f(1, 2, 3, 4);
  glRasterPos2i(0, 0);
  print_state("2i origin");
  glRasterPos2f(0.5f, -0.25f);
  print_state("2f");
  const GLdouble v3[3] = {-0.75, 0.5, 0.5};
  glRasterPos3dv(v3);
  print_state("3dv");
  glRasterPos4f(0.5f, 0.5f, 0.5f, 2);
  print_state("4f w=2");
  const GLshort s2[2] = {1, 1};
  glRasterPos2sv(s2);
  print_state("2sv corner");

  glViewport(8, 4, 40, 30);
  glDepthRange(0.2, 0.7);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.5f, 0, -3);
  glColor3f(1, 1, 1);
  glRasterPos3f(0.25f, 0.5f, 0);
  print_state("perspective");
  glRasterPos3f(0, 0, 4);
  print_state("clipped near");
  glRasterPos3f(0, 0, 0);
  print_state("valid again");
  GLdouble plane[4] = {-1, 0, 0, 0.25};
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  glRasterPos3f(-0.5f, 0, 0);
  print_state("clip plane kept");
  glRasterPos3f(0.5f, 0, 0);
  print_state("clip plane cut");
  glBitmap(0, 0, 0, 0, 5, 5, NULL);
  print_state("bitmap while invalid");
  glDisable(GL_CLIP_PLANE0);

  GLfloat light[4] = {0, 1, 1, 0}, diffuse[4] = {0.8f, 0.4f, 0.2f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glNormal3f(0, 0, 1);
  glRasterPos3f(0, 0.25f, 0);
  print_state("lit");
  glDisable(GL_LIGHTING);
  glBitmap(0, 0, 0, 0, 2.5f, -1.25f, NULL);
  print_state("bitmap move");

  glWindowPos2i(3, 7);
  print_state("window 2i");
  glWindowPos3f(10.5f, -4.25f, 0.5f);
  print_state("window 3f");
  glWindowPos3f(1, 2, 3);
  print_state("window z clamped");
  glWindowPos3d(1e6, 2, -1);
  print_state("window far");

  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glRasterPos2f(0.1f, 0.2f);
  glBitmap(1, 1, 0, 0, 1, 1, kDot);
  glEndList();
  print_state("after compile");
  glCallList(list);
  print_state("after call");
  glPushAttrib(GL_CURRENT_BIT);
  glWindowPos2i(20, 20);
  glPopAttrib();
  print_state("after pop");

  glBitmap(-1, 2, 0, 0, 0, 0, NULL);
  print_state("negative width");
  glBegin(GL_POINTS);
  glRasterPos2f(0, 0);
  glBitmap(0, 0, 0, 0, 1, 1, NULL);
  glEnd();
  print_state("inside begin");
  fclose(out);
  harness_end(&h);
  return 0;
}
