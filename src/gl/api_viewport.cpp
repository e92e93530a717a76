// glViewport and glDepthRange (spec §2.11.1), user clip planes (§2.12).
#include <algorithm>
#include <array>

#include "gl/dispatch.hpp"
#include "gl/limits.hpp"

namespace candela::gl {
namespace {

void set_viewport(Context& c, GLint x, GLint y, GLsizei width, GLsizei height) {
  if (reject_inside_begin_end(c)) return;
  if (width < 0 || height < 0) return record_error(c, GL_INVALID_VALUE);
  ViewportState& v = c.state.viewport;
  v.x = std::clamp(x, kViewportBoundsMin, kViewportBoundsMax);
  v.y = std::clamp(y, kViewportBoundsMin, kViewportBoundsMax);
  v.width = std::min(width, kMaxViewportSize);  // clamped to GL_MAX_VIEWPORT_DIMS
  v.height = std::min(height, kMaxViewportSize);
}

double clamp_unit(double value) {
  // NaN becomes 0, as Mesa's CLAMP does not but a NaN depth range must not reach the pipeline.
  return value >= 1.0 ? 1.0 : (value > 0.0 ? value : 0.0);
}

void set_depth_range(Context& c, double near_value, double far_value) {
  if (reject_inside_begin_end(c)) return;
  c.state.viewport.depth_near = clamp_unit(near_value);
  c.state.viewport.depth_far = clamp_unit(far_value);
}

bool is_clip_plane(GLenum plane) {
  return plane >= GL_CLIP_PLANE0 && plane < GL_CLIP_PLANE0 + pipeline::kMaxClipPlanes;
}

// The plane is stored in eye coordinates: (p1 p2 p3 p4) M⁻¹ with M the
// modelview matrix when glClipPlane is called (spec §2.12).
void set_clip_plane(Context& c, GLenum plane, Vec4 equation) {
  if (reject_inside_begin_end(c)) return;
  if (!is_clip_plane(plane)) return record_error(c, GL_INVALID_ENUM);
  Mat4 inverse_modelview = inverse(c.modelview.top());
  c.state.transform.clip_planes[plane - GL_CLIP_PLANE0] = transpose(inverse_modelview) * equation;
}

}  // namespace
}  // namespace candela::gl

using namespace candela;
using namespace candela::gl;

extern "C" {

void glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  submit([=](Context& c) { set_viewport(c, x, y, width, height); });
}

void glDepthRange(GLclampd near_value, GLclampd far_value) {
  submit([=](Context& c) { set_depth_range(c, near_value, far_value); });
}

void glClipPlane(GLenum plane, const GLdouble* equation) {
  if (!equation) return;
  Vec4 e{static_cast<float>(equation[0]), static_cast<float>(equation[1]),
         static_cast<float>(equation[2]), static_cast<float>(equation[3])};
  submit([=](Context& c) { set_clip_plane(c, plane, e); });
}

void glGetClipPlane(GLenum plane, GLdouble* equation) {
  with_context([=](Context& c) {
    if (reject_inside_begin_end(c)) return;
    if (!is_clip_plane(plane)) return record_error(c, GL_INVALID_ENUM);
    if (!equation) return;
    const Vec4& e = c.state.transform.clip_planes[plane - GL_CLIP_PLANE0];
    for (int i = 0; i < 4; ++i) equation[i] = static_cast<double>(e[i]);
  });
}

}  // extern "C"
