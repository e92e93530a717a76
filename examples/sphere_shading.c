/* Flat, Gouraud and Phong shading of one lit sphere, side by side.
 *
 * A plain OSMesa + OpenGL 1.x program (it builds unchanged against Mesa's
 * libOSMesa or against libcandela-gl). The sphere is the classic
 * approximation by recursive subdivision of a tetrahedron (Angel,
 * "Interactive Computer Graphics", "Approximating a sphere by recursive
 * subdivision"): every triangle is split at its edge midpoints, which are
 * pushed out onto the unit sphere, `level` times.
 *
 * Columns: GL_FLAT with face normals; GL_SMOOTH (Gouraud: lit per vertex,
 * colours interpolated) with the exact sphere normals (normal = position);
 * GL_PHONG_WIN (Candela's GL_WIN_phong_shading: normals interpolated, lit
 * per pixel) with the same normals. Rows: subdivision levels 1, 2 and 4,
 * top to bottom. One positional white light with a specular highlight.
 *
 * Usage: sphere_shading [OUTPUT.png]   (default sphere_shading.png)
 * Exit status 0 on success, 1 on failure (message on stderr). Without
 * GL_WIN_phong_shading (e.g. under Mesa) the third column falls back to
 * GL_SMOOTH, with a note on stderr.
 */
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { kCell = 200, kColumns = 3, kRows = 3 };
enum { kWidth = kCell * kColumns, kHeight = kCell * kRows };
static const int kLevels[kRows] = {1, 2, 4};

typedef struct {
  float x, y, z;
} Point;

static Point normalized(Point p) {
  const float length = sqrtf(p.x * p.x + p.y * p.y + p.z * p.z);
  if (length > 0.0f) {
    p.x /= length;
    p.y /= length;
    p.z /= length;
  }
  return p;
}

static Point midpoint_on_sphere(Point a, Point b) {
  const Point m = {(a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f, (a.z + b.z) * 0.5f};
  return normalized(m);
}

/* One triangle of the sphere. Flat: the face normal (b − a) × (c − a), turned
 * outward; smooth: each vertex's normal is its position (unit sphere). */
static void emit_triangle(Point a, Point b, Point c, int face_normals) {
  if (face_normals) {
    const Point u = {b.x - a.x, b.y - a.y, b.z - a.z}, v = {c.x - a.x, c.y - a.y, c.z - a.z};
    Point n = {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
    if (n.x * (a.x + b.x + c.x) + n.y * (a.y + b.y + c.y) + n.z * (a.z + b.z + c.z) < 0.0f) {
      n.x = -n.x;
      n.y = -n.y;
      n.z = -n.z;
    }
    n = normalized(n);
    glNormal3f(n.x, n.y, n.z);
    glVertex3f(a.x, a.y, a.z);
    glVertex3f(b.x, b.y, b.z);
    glVertex3f(c.x, c.y, c.z);
    return;
  }
  glNormal3f(a.x, a.y, a.z);
  glVertex3f(a.x, a.y, a.z);
  glNormal3f(b.x, b.y, b.z);
  glVertex3f(b.x, b.y, b.z);
  glNormal3f(c.x, c.y, c.z);
  glVertex3f(c.x, c.y, c.z);
}

/* The divide-triangle recursion: four children per level, midpoints
 * normalised onto the sphere. */
static void divide_triangle(Point a, Point b, Point c, int level, int face_normals) {
  if (level <= 0) {
    emit_triangle(a, b, c, face_normals);
    return;
  }
  const Point ab = midpoint_on_sphere(a, b), ac = midpoint_on_sphere(a, c),
              bc = midpoint_on_sphere(b, c);
  divide_triangle(a, ab, ac, level - 1, face_normals);
  divide_triangle(ab, b, bc, level - 1, face_normals);
  divide_triangle(bc, c, ac, level - 1, face_normals);
  divide_triangle(ab, bc, ac, level - 1, face_normals);
}

static void draw_sphere(int level, int face_normals) {
  /* A regular tetrahedron inscribed in the unit sphere. */
  const Point v[4] = {{0.0f, 0.0f, 1.0f},
                      {0.0f, 0.942809f, -0.333333f},
                      {-0.816497f, -0.471405f, -0.333333f},
                      {0.816497f, -0.471405f, -0.333333f}};
  glBegin(GL_TRIANGLES);
  divide_triangle(v[0], v[1], v[2], level, face_normals);
  divide_triangle(v[3], v[2], v[1], level, face_normals);
  divide_triangle(v[0], v[3], v[1], level, face_normals);
  divide_triangle(v[0], v[2], v[3], level, face_normals);
  glEnd();
}

static int has_extension(const char* name) {
  const char* list = (const char*)glGetString(GL_EXTENSIONS);
  const size_t length = strlen(name);
  for (const char* p = list; p && (p = strstr(p, name)) != NULL; p += length)
    if ((p == list || p[-1] == ' ') && (p[length] == ' ' || p[length] == '\0')) return 1;
  return 0;
}

static void set_up_lighting(void) {
  const GLfloat light_position[] = {-2.0f, 2.5f, 3.0f, 1.0f}; /* eye space: set with identity */
  const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat ambient[] = {0.15f, 0.15f, 0.18f, 1.0f};
  const GLfloat diffuse[] = {0.75f, 0.22f, 0.12f, 1.0f};
  const GLfloat specular[] = {0.9f, 0.9f, 0.9f, 1.0f};
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_AMBIENT, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
}

/* Cell (column, row) with row 0 at the top of the image. */
static void draw_cell(int column, int row, GLenum shade_model) {
  const int x = column * kCell, y = (kRows - 1 - row) * kCell;
  glViewport(x, y, kCell, kCell);
  glScissor(x, y, kCell, kCell);
  glEnable(GL_SCISSOR_TEST);
  const float shade = (column + row) % 2 ? 0.10f : 0.13f; /* a checkerboard of cells */
  glClearColor(shade, shade, shade + 0.03f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.45, 0.45, -0.45, 0.45, 1.5, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -4.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
  glShadeModel(shade_model);
  draw_sphere(kLevels[row], shade_model == GL_FLAT);
}

static int write_png(const char* path, const unsigned char* rgba, int width, int height) {
  FILE* file = fopen(path, "wb");
  if (!file) return 0;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
  png_infop info = png ? png_create_info_struct(png) : NULL;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    fclose(file);
    return 0;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, 8, PNG_COLOR_TYPE_RGBA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int row = 0; row < height; ++row) /* GL rows run bottom-up */
    png_write_row(png, (png_const_bytep)(rgba + (size_t)(height - 1 - row) * (size_t)width * 4));
  png_write_end(png, NULL);
  png_destroy_write_struct(&png, &info);
  return fclose(file) == 0;
}

int main(int argc, char** argv) {
  const char* output = argc > 1 ? argv[1] : "sphere_shading.png";
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  unsigned char* buffer = malloc((size_t)kWidth * kHeight * 4);
  unsigned char* pixels = malloc((size_t)kWidth * kHeight * 4);
  if (!context || !buffer || !pixels ||
      !OSMesaMakeCurrent(context, buffer, GL_UNSIGNED_BYTE, kWidth, kHeight)) {
    fprintf(stderr, "sphere_shading: cannot create an OSMesa context\n");
    return 1;
  }
  GLenum phong = GL_PHONG_WIN;
  if (!has_extension("GL_WIN_phong_shading")) {
    fprintf(stderr, "sphere_shading: no GL_WIN_phong_shading; the Phong column is GL_SMOOTH\n");
    phong = GL_SMOOTH;
  }
  set_up_lighting();
  const GLenum models[kColumns] = {GL_FLAT, GL_SMOOTH, phong};
  for (int row = 0; row < kRows; ++row)
    for (int column = 0; column < kColumns; ++column) draw_cell(column, row, models[column]);
  glFinish();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  const GLenum error = glGetError();
  int ok = error == GL_NO_ERROR;
  if (!ok) fprintf(stderr, "sphere_shading: GL error 0x%04x\n", error);
  if (ok && !write_png(output, pixels, kWidth, kHeight)) {
    fprintf(stderr, "sphere_shading: cannot write %s\n", output);
    ok = 0;
  }
  OSMesaDestroyContext(context);
  free(buffer);
  free(pixels);
  if (ok) printf("%s\n", output);
  return ok ? 0 : 1;
}
