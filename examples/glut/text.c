/* Text as GLUT programs draw it: every bitmap font at glRasterPos (a HUD
 * over a 3-D scene, in an orthographic overlay), glutBitmapString with a
 * newline, and the stroke fonts scaled, rotated and line-widened in the
 * scene; the 'f' key toggles a frame counter drawn with
 * glutBitmapCharacter. */
// conformance-class: lines
// glut-case: hud 1
// glut-case: counter 3 f,n,n
#include <GL/freeglut.h>
#include <stdio.h>

static int frame = 0, show_counter = 0;

static void* const kFonts[] = {GLUT_BITMAP_9_BY_15,        GLUT_BITMAP_8_BY_13,
                               GLUT_BITMAP_TIMES_ROMAN_10, GLUT_BITMAP_TIMES_ROMAN_24,
                               GLUT_BITMAP_HELVETICA_10,   GLUT_BITMAP_HELVETICA_12,
                               GLUT_BITMAP_HELVETICA_18};

static void stroke_text(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40, (double)glutGet(GLUT_WINDOW_WIDTH) / glutGet(GLUT_WINDOW_HEIGHT), 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0, -1, 8, 0, 0, 0, 0, 1, 0);
  glColor3f(1, 0.8f, 0.2f);
  glPushMatrix();
  glTranslatef(-2.8f, -0.4f, 0);
  glRotatef(-15, 0, 1, 0);
  glScalef(0.006f, 0.006f, 0.006f);
  glutStrokeString(GLUT_STROKE_ROMAN, (const unsigned char*)"Candela 1.x\nglut!");
  glPopMatrix();
  glColor3f(0.3f, 0.9f, 1);
  glLineWidth(2);
  glPushMatrix();
  glTranslatef(-2.2f, -2.4f, 0);
  glRotatef(20, 1, 0, 0);
  glScalef(0.005f, 0.005f, 0.005f);
  for (const char* c = "Mono 0123"; *c; ++c) glutStrokeCharacter(GLUT_STROKE_MONO_ROMAN, *c);
  glPopMatrix();
  glLineWidth(1);
}

static void hud(void) {
  const int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0, w, 0, h);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  int y = h - 4;
  for (unsigned i = 0; i < sizeof kFonts / sizeof kFonts[0]; ++i) {
    y -= glutBitmapHeight(kFonts[i]);
    glColor3f(1, 1, 1);
    glRasterPos2i(4, y);
    glutBitmapString(kFonts[i], (const unsigned char*)"The quick brown fox, 0-9 {}!");
  }
  glColor3f(0.5f, 1, 0.5f);
  glRasterPos2f(w / 2.0f, 30.5f);
  glutBitmapString(GLUT_BITMAP_HELVETICA_12, (const unsigned char*)"two\nlines \xe9\xe8\xfc");
  if (show_counter) {
    char text[32];
    snprintf(text, sizeof text, "frame %d", frame);
    glColor3f(1, 0.3f, 0.3f);
    glRasterPos2i(w - 4 - glutBitmapLength(GLUT_BITMAP_9_BY_15, (const unsigned char*)text), 6);
    for (const char* c = text; *c; ++c) glutBitmapCharacter(GLUT_BITMAP_9_BY_15, *c);
  }
}

static void display(void) {
  glClearColor(0.08f, 0.08f, 0.12f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  stroke_text();
  hud();
  glutSwapBuffers();
  ++frame;
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x, (void)y;
  if (key == 'f') show_counter = !show_counter;
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
  glutInitWindowSize(320, 240);
  glutCreateWindow("text");
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
