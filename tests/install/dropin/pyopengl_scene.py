"""A PyOpenGL program on the osmesa platform, as users write them: an
offscreen OSMesa context, a lit GLU sphere and a smooth-shaded quad strip,
read back with glReadPixels and written as PNG (pypng). The same script
runs on Mesa's libOSMesa and, through Candela's drop-in folder on
LD_LIBRARY_PATH, on Candela; tests/install/check_dropin.sh compares them.

Usage: PYOPENGL_PLATFORM=osmesa python3 pyopengl_scene.py OUT.png
Prints GL_RENDERER on its first line, so the caller knows which ran."""
import os
import sys

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

import png  # noqa: E402  (pypng, Debian python3-png)
from OpenGL import GL, GLU, arrays  # noqa: E402
from OpenGL import osmesa  # noqa: E402

WIDTH, HEIGHT = 160, 120


def draw_scene():
    GL.glViewport(0, 0, WIDTH, HEIGHT)
    GL.glClearColor(0.1, 0.12, 0.2, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40.0, WIDTH / HEIGHT, 1.0, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0.0, 1.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)

    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (2.0, 3.0, 4.0, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (1.0, 0.9, 0.8, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT, (0.2, 0.1, 0.1, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.8, 0.3, 0.2, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 32.0)

    quadric = GLU.gluNewQuadric()
    GL.glPushMatrix()
    GL.glTranslatef(-0.8, 0.0, 0.0)
    GLU.gluSphere(quadric, 1.0, 32, 16)
    GL.glPopMatrix()
    GLU.gluDeleteQuadric(quadric)

    GL.glDisable(GL.GL_LIGHTING)
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glBegin(GL.GL_QUAD_STRIP)
    for i in range(5):
        y = -1.0 + 0.5 * i
        GL.glColor3f(0.2 * i, 1.0 - 0.2 * i, 0.5)
        GL.glVertex3f(1.0, y, 0.5)
        GL.glColor3f(1.0, 0.25 * i, 0.2)
        GL.glVertex3f(2.2, y, -0.5)
    GL.glEnd()
    GL.glFinish()


def main():
    if len(sys.argv) != 2:
        sys.stderr.write("usage: pyopengl_scene.py OUT.png\n")
        return 2
    context = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
    if not context:
        sys.stderr.write("pyopengl_scene: OSMesaCreateContextExt failed\n")
        return 1
    buffer = arrays.GLubyteArray.zeros((HEIGHT, WIDTH, 4))
    if not osmesa.OSMesaMakeCurrent(context, buffer, GL.GL_UNSIGNED_BYTE, WIDTH, HEIGHT):
        sys.stderr.write("pyopengl_scene: OSMesaMakeCurrent failed\n")
        return 1
    print(GL.glGetString(GL.GL_RENDERER).decode())
    draw_scene()
    error = GL.glGetError()
    if error != GL.GL_NO_ERROR:
        sys.stderr.write("pyopengl_scene: glGetError() = 0x%04x\n" % error)
        return 1
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    pixels = GL.glReadPixels(0, 0, WIDTH, HEIGHT, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    stride = WIDTH * 4
    # GL rows run bottom-up; PNG rows top-down.
    rows = [pixels[y * stride:(y + 1) * stride] for y in reversed(range(HEIGHT))]
    with open(sys.argv[1], "wb") as output:
        png.Writer(WIDTH, HEIGHT, greyscale=False, alpha=True).write(output, rows)
    osmesa.OSMesaDestroyContext(context)
    return 0


if __name__ == "__main__":
    sys.exit(main())
