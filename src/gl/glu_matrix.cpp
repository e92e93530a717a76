// GLU 1.3 viewing and projection helpers (GLU 1.3 specification §4.1–4.2):
// gluPerspective, gluLookAt, gluOrtho2D, gluPickMatrix, gluProject,
// gluUnProject, gluUnProject4.
//
// Like every GLU, these sit on top of the GL API: the matrix commands
// multiply the current matrix through glMultMatrix*/glTranslate*/glScale*,
// so they obey the matrix mode, are compiled into display lists and report
// GL errors exactly as the GL commands they issue. The precision of each
// step (double for the projection, float for gluLookAt's basis) follows the
// GLU that programs are written against (SGI's, shipped by Mesa), so the
// same program gets the same matrices to the last bit.
#include <cmath>

#include "gl/gl_headers.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

// 4×4 matrices as GL stores them: column-major, m[column * 4 + row].
using Matrix = double[16];

void multiply_vector(const double m[16], const double in[4], double out[4]) {
  for (int row = 0; row < 4; ++row)
    out[row] = m[row] * in[0] + m[4 + row] * in[1] + m[8 + row] * in[2] + m[12 + row] * in[3];
}

// product = a · b.
void multiply_matrices(const double a[16], const double b[16], double product[16]) {
  for (int column = 0; column < 4; ++column)
    for (int row = 0; row < 4; ++row) {
      double sum = 0.0;
      for (int k = 0; k < 4; ++k) sum += a[k * 4 + row] * b[column * 4 + k];
      product[column * 4 + row] = sum;
    }
}

// Gauss–Jordan elimination with partial pivoting; false when singular.
bool invert_matrix(const double m[16], double inverse[16]) {
  double work[4][8];
  for (int row = 0; row < 4; ++row)
    for (int column = 0; column < 4; ++column) {
      work[row][column] = m[column * 4 + row];
      work[row][column + 4] = row == column ? 1.0 : 0.0;
    }
  for (int pivot = 0; pivot < 4; ++pivot) {
    int best = pivot;
    for (int row = pivot + 1; row < 4; ++row)
      if (std::fabs(work[row][pivot]) > std::fabs(work[best][pivot])) best = row;
    if (work[best][pivot] == 0.0) return false;
    if (best != pivot)
      for (int column = 0; column < 8; ++column) std::swap(work[pivot][column], work[best][column]);
    const double scale = 1.0 / work[pivot][pivot];
    for (int column = 0; column < 8; ++column) work[pivot][column] *= scale;
    for (int row = 0; row < 4; ++row) {
      if (row == pivot) continue;
      const double factor = work[row][pivot];
      for (int column = 0; column < 8; ++column) work[row][column] -= factor * work[pivot][column];
    }
  }
  for (int row = 0; row < 4; ++row)
    for (int column = 0; column < 4; ++column) inverse[column * 4 + row] = work[row][column + 4];
  return true;
}

void normalize(float v[3]) {
  const float length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (length == 0.0f) return;
  for (int i = 0; i < 3; ++i) v[i] /= length;
}

void cross(const float a[3], const float b[3], float out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// Window coordinates → normalised device coordinates, then through the
// inverse of projection · modelview (GLU 1.3 §4.2). `in` holds x, y, z, w.
bool unproject_point(double in[4], const GLdouble model[16], const GLdouble projection[16],
                     const GLint viewport[4], double out[4]) {
  Matrix combined, inverse;
  multiply_matrices(projection, model, combined);
  if (!invert_matrix(combined, inverse)) return false;
  in[0] = (in[0] - viewport[0]) / viewport[2];
  in[1] = (in[1] - viewport[1]) / viewport[3];
  for (int i = 0; i < 3; ++i) in[i] = in[i] * 2.0 - 1.0;
  multiply_vector(inverse, in, out);
  return out[3] != 0.0;
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear,
                                     GLdouble zFar) {
  const double half_angle = fovy / 2.0 * kPi / 180.0;
  const double depth = zFar - zNear;
  const double sine = std::sin(half_angle);
  // Degenerate frusta leave the matrix alone (GLU issues no GL call).
  if (depth == 0.0 || sine == 0.0 || aspect == 0.0) return;
  const double cotangent = std::cos(half_angle) / sine;
  Matrix m = {};
  m[0] = cotangent / aspect;
  m[5] = cotangent;
  m[10] = -(zFar + zNear) / depth;
  m[11] = -1.0;
  m[14] = -2.0 * zNear * zFar / depth;
  glMultMatrixd(m);
}

GLAPI void GLAPIENTRY gluLookAt(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ, GLdouble centerX,
                                GLdouble centerY, GLdouble centerZ, GLdouble upX, GLdouble upY,
                                GLdouble upZ) {
  float forward[3] = {static_cast<float>(centerX - eyeX), static_cast<float>(centerY - eyeY),
                      static_cast<float>(centerZ - eyeZ)};
  float up[3] = {static_cast<float>(upX), static_cast<float>(upY), static_cast<float>(upZ)};
  normalize(forward);
  float side[3];
  cross(forward, up, side);
  normalize(side);
  cross(side, forward, up);  // the true up, orthogonal to both
  // Rows: side, up, −forward (a rotation taking the view basis to the axes).
  GLfloat m[16] = {side[0], up[0], -forward[0], 0, side[1], up[1], -forward[1], 0,
                   side[2], up[2], -forward[2], 0, 0,       0,     0,           1};
  glMultMatrixf(m);
  glTranslated(-eyeX, -eyeY, -eyeZ);
}

GLAPI void GLAPIENTRY gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top) {
  glOrtho(left, right, bottom, top, -1.0, 1.0);
}

GLAPI void GLAPIENTRY gluPickMatrix(GLdouble x, GLdouble y, GLdouble delX, GLdouble delY,
                                    GLint* viewport) {
  if (delX <= 0.0 || delY <= 0.0 || viewport == nullptr) return;
  // Maps the pick region onto the whole of clip space.
  glTranslatef(static_cast<GLfloat>((viewport[2] - 2.0 * (x - viewport[0])) / delX),
               static_cast<GLfloat>((viewport[3] - 2.0 * (y - viewport[1])) / delY), 0.0f);
  glScalef(static_cast<GLfloat>(viewport[2] / delX), static_cast<GLfloat>(viewport[3] / delY),
           1.0f);
}

GLAPI GLint GLAPIENTRY gluProject(GLdouble objX, GLdouble objY, GLdouble objZ,
                                  const GLdouble* model, const GLdouble* proj, const GLint* view,
                                  GLdouble* winX, GLdouble* winY, GLdouble* winZ) {
  if (!model || !proj || !view || !winX || !winY || !winZ) return GL_FALSE;
  const double object[4] = {objX, objY, objZ, 1.0};
  double eye[4], clip[4];
  multiply_vector(model, object, eye);
  multiply_vector(proj, eye, clip);
  if (clip[3] == 0.0) return GL_FALSE;
  for (int i = 0; i < 3; ++i) clip[i] = clip[i] / clip[3] * 0.5 + 0.5;  // to [0, 1]
  *winX = clip[0] * view[2] + view[0];
  *winY = clip[1] * view[3] + view[1];
  *winZ = clip[2];
  return GL_TRUE;
}

GLAPI GLint GLAPIENTRY gluUnProject(GLdouble winX, GLdouble winY, GLdouble winZ,
                                    const GLdouble* model, const GLdouble* proj, const GLint* view,
                                    GLdouble* objX, GLdouble* objY, GLdouble* objZ) {
  if (!model || !proj || !view || !objX || !objY || !objZ) return GL_FALSE;
  double in[4] = {winX, winY, winZ, 1.0}, out[4];
  if (!unproject_point(in, model, proj, view, out)) return GL_FALSE;
  *objX = out[0] / out[3];
  *objY = out[1] / out[3];
  *objZ = out[2] / out[3];
  return GL_TRUE;
}

GLAPI GLint GLAPIENTRY gluUnProject4(GLdouble winX, GLdouble winY, GLdouble winZ, GLdouble clipW,
                                     const GLdouble* model, const GLdouble* proj, const GLint* view,
                                     GLdouble nearVal, GLdouble farVal, GLdouble* objX,
                                     GLdouble* objY, GLdouble* objZ, GLdouble* objW) {
  if (!model || !proj || !view || !objX || !objY || !objZ || !objW) return GL_FALSE;
  // winZ is in the depth range [nearVal, farVal]; map it to [0, 1] first.
  double in[4] = {winX, winY, (winZ - nearVal) / (farVal - nearVal), clipW}, out[4];
  if (!unproject_point(in, model, proj, view, out)) return GL_FALSE;
  *objX = out[0];
  *objY = out[1];
  *objZ = out[2];
  *objW = out[3];
  return GL_TRUE;
}

}  // extern "C"
