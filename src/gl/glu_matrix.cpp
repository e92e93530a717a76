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

GLAPI void GLAPIENTRY gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble z_near,
                                     GLdouble z_far) {
  const double half_angle = fovy / 2.0 * kPi / 180.0;
  const double depth = z_far - z_near;
  const double sine = std::sin(half_angle);
  // Degenerate frusta leave the matrix alone (GLU issues no GL call).
  if (depth == 0.0 || sine == 0.0 || aspect == 0.0) return;
  const double cotangent = std::cos(half_angle) / sine;
  Matrix m = {};
  m[0] = cotangent / aspect;
  m[5] = cotangent;
  m[10] = -(z_far + z_near) / depth;
  m[11] = -1.0;
  m[14] = -2.0 * z_near * z_far / depth;
  glMultMatrixd(m);
}

GLAPI void GLAPIENTRY gluLookAt(GLdouble eye_x, GLdouble eye_y, GLdouble eye_z, GLdouble center_x,
                                GLdouble center_y, GLdouble center_z, GLdouble up_x, GLdouble up_y,
                                GLdouble up_z) {
  float forward[3] = {static_cast<float>(center_x - eye_x), static_cast<float>(center_y - eye_y),
                      static_cast<float>(center_z - eye_z)};
  float up[3] = {static_cast<float>(up_x), static_cast<float>(up_y), static_cast<float>(up_z)};
  normalize(forward);
  float side[3];
  cross(forward, up, side);
  normalize(side);
  cross(side, forward, up);  // the true up, orthogonal to both
  // Rows: side, up, −forward (a rotation taking the view basis to the axes).
  GLfloat m[16] = {side[0], up[0], -forward[0], 0, side[1], up[1], -forward[1], 0,
                   side[2], up[2], -forward[2], 0, 0,       0,     0,           1};
  glMultMatrixf(m);
  glTranslated(-eye_x, -eye_y, -eye_z);
}

GLAPI void GLAPIENTRY gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top) {
  glOrtho(left, right, bottom, top, -1.0, 1.0);
}

GLAPI void GLAPIENTRY gluPickMatrix(GLdouble x, GLdouble y, GLdouble del_x, GLdouble del_y,
                                    GLint* viewport) {
  if (del_x <= 0.0 || del_y <= 0.0 || viewport == nullptr) return;
  // Maps the pick region onto the whole of clip space.
  glTranslatef(static_cast<GLfloat>((viewport[2] - 2.0 * (x - viewport[0])) / del_x),
               static_cast<GLfloat>((viewport[3] - 2.0 * (y - viewport[1])) / del_y), 0.0f);
  glScalef(static_cast<GLfloat>(viewport[2] / del_x), static_cast<GLfloat>(viewport[3] / del_y),
           1.0f);
}

GLAPI GLint GLAPIENTRY gluProject(GLdouble obj_x, GLdouble obj_y, GLdouble obj_z,
                                  const GLdouble* model, const GLdouble* proj, const GLint* view,
                                  GLdouble* win_x, GLdouble* win_y, GLdouble* win_z) {
  if (!model || !proj || !view || !win_x || !win_y || !win_z) return GL_FALSE;
  const double object[4] = {obj_x, obj_y, obj_z, 1.0};
  double eye[4], clip[4];
  multiply_vector(model, object, eye);
  multiply_vector(proj, eye, clip);
  if (clip[3] == 0.0) return GL_FALSE;
  for (int i = 0; i < 3; ++i) clip[i] = clip[i] / clip[3] * 0.5 + 0.5;  // to [0, 1]
  *win_x = clip[0] * view[2] + view[0];
  *win_y = clip[1] * view[3] + view[1];
  *win_z = clip[2];
  return GL_TRUE;
}

GLAPI GLint GLAPIENTRY gluUnProject(GLdouble win_x, GLdouble win_y, GLdouble win_z,
                                    const GLdouble* model, const GLdouble* proj, const GLint* view,
                                    GLdouble* obj_x, GLdouble* obj_y, GLdouble* obj_z) {
  if (!model || !proj || !view || !obj_x || !obj_y || !obj_z) return GL_FALSE;
  double in[4] = {win_x, win_y, win_z, 1.0}, out[4];
  if (!unproject_point(in, model, proj, view, out)) return GL_FALSE;
  *obj_x = out[0] / out[3];
  *obj_y = out[1] / out[3];
  *obj_z = out[2] / out[3];
  return GL_TRUE;
}

GLAPI GLint GLAPIENTRY gluUnProject4(GLdouble win_x, GLdouble win_y, GLdouble win_z,
                                     GLdouble clip_w, const GLdouble* model, const GLdouble* proj,
                                     const GLint* view, GLdouble near_val, GLdouble far_val,
                                     GLdouble* obj_x, GLdouble* obj_y, GLdouble* obj_z,
                                     GLdouble* obj_w) {
  if (!model || !proj || !view || !obj_x || !obj_y || !obj_z || !obj_w) return GL_FALSE;
  // win_z is in the depth range [near_val, far_val]; map it to [0, 1] first.
  double in[4] = {win_x, win_y, (win_z - near_val) / (far_val - near_val), clip_w}, out[4];
  if (!unproject_point(in, model, proj, view, out)) return GL_FALSE;
  *obj_x = out[0];
  *obj_y = out[1];
  *obj_z = out[2];
  *obj_w = out[3];
  return GL_TRUE;
}

}  // extern "C"
