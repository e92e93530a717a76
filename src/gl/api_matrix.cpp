// Matrix modes and stacks (spec §2.11.2): glMatrixMode, glLoad*/glMult*,
// glTranslate/glRotate/glScale, glFrustum/glOrtho, glPushMatrix/glPopMatrix.
// The matrices themselves come from core/transform.hpp; stacks are float
// as Mesa's.
#include <array>

#include "core/transform.hpp"
#include "gl/dispatch.hpp"

namespace candela::gl {
namespace {

MatrixStack& current_stack(Context& c) {
  switch (c.state.transform.matrix_mode) {
    case GL_PROJECTION:
      return c.projection;
    case GL_TEXTURE:
      return c.texture_matrices[c.active_texture - GL_TEXTURE0];
    default:
      return c.modelview;
  }
}

void matrix_mode(Context& c, GLenum mode) {
  if (reject_inside_begin_end(c)) return;
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE)
    return record_error(c, GL_INVALID_ENUM);
  c.state.transform.matrix_mode = mode;
}

void load(Context& c, const Mat4& m) {
  if (reject_inside_begin_end(c)) return;
  current_stack(c).top() = m;
}

void multiply(Context& c, const Mat4& m) {
  if (reject_inside_begin_end(c)) return;
  Mat4& top = current_stack(c).top();
  top = top * m;
}

void push_matrix(Context& c) {
  if (reject_inside_begin_end(c)) return;
  MatrixStack& stack = current_stack(c);
  if (static_cast<int>(stack.matrices.size()) >= stack.max_depth)
    return record_error(c, GL_STACK_OVERFLOW);
  stack.matrices.push_back(stack.top());
}

void pop_matrix(Context& c) {
  if (reject_inside_begin_end(c)) return;
  MatrixStack& stack = current_stack(c);
  if (stack.matrices.size() <= 1) return record_error(c, GL_STACK_UNDERFLOW);
  stack.matrices.pop_back();
}

template <class T>
Mat4 to_mat4(const T* values, bool transposed) {
  Mat4 m;
  for (int i = 0; i < 16; ++i) m.elements[static_cast<size_t>(i)] = static_cast<float>(values[i]);
  return transposed ? transpose(m) : m;
}

// glFrustum / glOrtho validation (spec §2.11.2), on the double arguments.
void frustum_command(Context& c, double l, double r, double b, double t, double n, double f) {
  if (reject_inside_begin_end(c)) return;
  if (n <= 0.0 || f <= 0.0 || n == f || l == r || b == t) return record_error(c, GL_INVALID_VALUE);
  multiply(c, frustum(static_cast<float>(l), static_cast<float>(r), static_cast<float>(b),
                      static_cast<float>(t), static_cast<float>(n), static_cast<float>(f)));
}

void ortho_command(Context& c, double l, double r, double b, double t, double n, double f) {
  if (reject_inside_begin_end(c)) return;
  if (n == f || l == r || b == t) return record_error(c, GL_INVALID_VALUE);
  multiply(c, ortho(static_cast<float>(l), static_cast<float>(r), static_cast<float>(b),
                    static_cast<float>(t), static_cast<float>(n), static_cast<float>(f)));
}

template <class T>
void submit_load(const T* values, bool transposed) {
  if (!values) return;
  Mat4 m = to_mat4(values, transposed);
  submit([=](Context& c) { load(c, m); });
}

template <class T>
void submit_multiply(const T* values, bool transposed) {
  if (!values) return;
  Mat4 m = to_mat4(values, transposed);
  submit([=](Context& c) { multiply(c, m); });
}

}  // namespace
}  // namespace candela::gl

using namespace candela;
using namespace candela::gl;

extern "C" {

void glMatrixMode(GLenum mode) {
  submit([=](Context& c) { matrix_mode(c, mode); });
}
void glLoadIdentity(void) {
  submit([](Context& c) { load(c, Mat4::identity()); });
}
void glLoadMatrixf(const GLfloat* m) {
  submit_load(m, false);
}
void glLoadMatrixd(const GLdouble* m) {
  submit_load(m, false);
}
void glMultMatrixf(const GLfloat* m) {
  submit_multiply(m, false);
}
void glMultMatrixd(const GLdouble* m) {
  submit_multiply(m, false);
}
void glLoadTransposeMatrixf(const GLfloat* m) {
  submit_load(m, true);
}
void glLoadTransposeMatrixd(const GLdouble* m) {
  submit_load(m, true);
}
void glMultTransposeMatrixf(const GLfloat* m) {
  submit_multiply(m, true);
}
void glMultTransposeMatrixd(const GLdouble* m) {
  submit_multiply(m, true);
}
void glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  submit([=](Context& c) { multiply(c, translate({x, y, z})); });
}
void glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  glTranslatef(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}
void glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
  submit([=](Context& c) { multiply(c, rotate(angle, {x, y, z})); });
}
void glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
  glRotatef(static_cast<float>(angle), static_cast<float>(x), static_cast<float>(y),
            static_cast<float>(z));
}
void glScalef(GLfloat x, GLfloat y, GLfloat z) {
  submit([=](Context& c) { multiply(c, scale({x, y, z})); });
}
void glScaled(GLdouble x, GLdouble y, GLdouble z) {
  glScalef(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}
void glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  submit([=](Context& c) { frustum_command(c, l, r, b, t, n, f); });
}
void glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  submit([=](Context& c) { ortho_command(c, l, r, b, t, n, f); });
}
void glPushMatrix(void) {
  submit(push_matrix);
}
void glPopMatrix(void) {
  submit(pop_matrix);
}

}  // extern "C"
