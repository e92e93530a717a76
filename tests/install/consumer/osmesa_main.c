/* An unchanged OSMesa program: it must build with
 * `cc prog.c $(pkg-config --cflags --libs candela-gl)` and draw. It uses
 * GLU too, which libcandela-gl provides. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

int main(void) {
  enum { kWidth = 16, kHeight = 16 };
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  unsigned char* buffer = calloc(kWidth * kHeight * 4, 1);
  if (!context || !buffer || !OSMesaMakeCurrent(context, buffer, GL_UNSIGNED_BYTE, kWidth, kHeight))
    return 1;
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  gluOrtho2D(-1.0, 1.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glColor3f(1, 0, 0);
  glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
  glFinish();
  const unsigned char* centre = buffer + (8 * kWidth + 8) * 4;
  const unsigned char* corner = buffer;
  int ok = centre[0] == 255 && centre[2] == 0 && corner[0] == 0 && corner[2] == 255 &&
           glGetError() == GL_NO_ERROR && gluErrorString(GL_NO_ERROR) != NULL;
  printf("%s: %s\n", (const char*)glGetString(GL_RENDERER), ok ? "drew" : "wrong pixels");
  OSMesaDestroyContext(context);
  free(buffer);
  return ok ? 0 : 1;
}
