/* A GLUT program as users build it against freeglut and Mesa
 * (`cc freeglut_scene.c -lglut -lGLU -lGL -lpng`), never against Candela:
 * a lit GLU sphere, a smooth-shaded quad strip and a line of bitmap text
 * (the font handle is a data symbol of the GLUT library).
 *
 * tests/install/check_dropin.sh runs it twice: on Xvfb with the real
 * freeglut and Mesa's llvmpipe, where FREEGLUT_SCENE_READBACK=PATH makes it
 * read its back buffer before the swap, write it as PNG and exit (the
 * reference); and headless on Candela through the drop-in folder, where
 * Candela's GLUT writes the window itself (CANDELA_GLUT_OUTPUT). */
#include <GL/glu.h>
#include <GL/glut.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>

enum { kWidth = 160, kHeight = 120 };

static int write_png(const char* path, const unsigned char* rgba) {
  png_image image = {0};
  image.version = PNG_IMAGE_VERSION;
  image.width = kWidth;
  image.height = kHeight;
  image.format = PNG_FORMAT_RGBA;
  /* A negative stride: GL rows run bottom-up, PNG rows top-down. */
  return png_image_write_to_file(&image, path, 0, rgba, -(png_int_32)(kWidth * 4), NULL) ? 0 : 1;
}

static void reshape(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)width / height, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

static void draw_scene(void) {
  static const GLfloat position[] = {2, 3, 4, 1}, diffuse[] = {1, 0.9f, 0.8f, 1};
  static const GLfloat white[] = {1, 1, 1, 1}, ambient[] = {0.2f, 0.1f, 0.1f, 1};
  static const GLfloat red[] = {0.8f, 0.3f, 0.2f, 1}, grey[] = {0.6f, 0.6f, 0.6f, 1};
  GLUquadric* quadric = gluNewQuadric();
  int i;
  glClearColor(0.1f, 0.12f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glLoadIdentity();
  gluLookAt(0, 1, 6, 0, 0, 0, 0, 1, 0);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
  glMaterialfv(GL_FRONT, GL_SPECULAR, grey);
  glMaterialf(GL_FRONT, GL_SHININESS, 32);
  glPushMatrix();
  glTranslatef(-0.8f, 0, 0);
  gluSphere(quadric, 1.0, 32, 16);
  glPopMatrix();
  gluDeleteQuadric(quadric);
  glDisable(GL_LIGHTING);
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i < 5; ++i) {
    float y = -1.0f + 0.5f * i;
    glColor3f(0.2f * i, 1.0f - 0.2f * i, 0.5f);
    glVertex3f(1.0f, y, 0.5f);
    glColor3f(1.0f, 0.25f * i, 0.2f);
    glVertex3f(2.2f, y, -0.5f);
  }
  glEnd();
  glDisable(GL_DEPTH_TEST);
  glColor3f(1, 1, 0);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRasterPos2f(-0.9f, -0.85f);
  {
    const char* text = "GLUT";
    for (; *text; ++text) glutBitmapCharacter(GLUT_BITMAP_8_BY_13, *text);
  }
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
}

static void display(void) {
  const char* readback = getenv("FREEGLUT_SCENE_READBACK");
  draw_scene();
  if (readback) {
    static unsigned char pixels[kWidth * kHeight * 4];
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    exit(write_png(readback, pixels));
  }
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(kWidth, kHeight);
  glutCreateWindow("freeglut_scene");
  printf("%s\n", (const char*)glGetString(GL_RENDERER));
  fflush(stdout);
  glutReshapeFunc(reshape);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
