// The current raster position (spec 1.5 §2.13): where glBitmap (and the
// pixel rectangles of the texture issue) place their fragments.
//
// glRasterPos treats its coordinates as a vertex: the same vertex stage as
// glVertex transforms and lights it (pipeline/vertex_stage.hpp), the point
// is clipped against the view volume and the user clip planes (a clipped
// point makes the raster position invalid), and the viewport maps it to
// window coordinates. The raster colour is the lit front colour with
// GL_LIGHTING, else the current colour, clamped to [0, 1].
//
// glWindowPos (GL 1.4, §2.13) sets window coordinates directly: no
// transformation, lighting or clipping; z maps through the depth range,
// clamped; the position is always valid.
#include <algorithm>
#include <cmath>

#include "gl/component_conversion.hpp"
#include "gl/dispatch.hpp"
#include "gl/draw_state_builder.hpp"
#include "gl/render_mode.hpp"
#include "pipeline/clip.hpp"
#include "pipeline/setup.hpp"
#include "pipeline/vertex_stage.hpp"

namespace candela::gl {
namespace {

Vec4 clamp_color(Vec4 color) {
  for (int i = 0; i < 4; ++i) color[i] = std::clamp(color[i], 0.0f, 1.0f);
  return color;
}

void raster_pos(Context& c, Vec4 object) {
  if (reject_inside_begin_end(c)) return;
  CurrentState& current = c.state.current;
  const pipeline::DrawState state = make_draw_state(c);
  const pipeline::VertexInput input{
      object, current.color, current.normal, current.texcoords, current.edge_flag, 0};
  const pipeline::ClipSpaceVertex vertex =
      pipeline::transform_vertex(pipeline::make_vertex_transform(state), input);
  if (!raster::clip_point_homogeneous(vertex.position, pipeline::make_clip_planes(state).span())) {
    current.raster_position_valid = false;
    return;
  }
  const pipeline::WindowVertex window =
      pipeline::to_window(pipeline::make_window_transform(state.viewport), vertex);
  current.raster_position = {window.x, window.y, window.z, vertex.position.w};
  current.raster_position_valid = true;
  const auto varying = [&](int first) {
    const auto i = static_cast<size_t>(first);
    return Vec4{vertex.varyings[i], vertex.varyings[i + 1], vertex.varyings[i + 2],
                vertex.varyings[i + 3]};
  };
  current.raster_color = clamp_color(varying(pipeline::kVaryingColor));
  for (int unit = 0; unit < pipeline::kMaxTextureUnits; ++unit)
    current.raster_texcoords[static_cast<size_t>(unit)] =
        varying(pipeline::kVaryingTexcoord0 + 4 * unit);
  // The eye distance fog uses for the raster position's fragments (§3.10).
  const Vec3 eye{vertex.eye.x, vertex.eye.y, vertex.eye.z};
  current.raster_distance =
      c.state.fog.coordinate_source == GL_FOG_COORD ? current.fog_coord : std::sqrt(dot(eye, eye));
  raster_position_hit(c);
}

void window_pos(Context& c, float x, float y, float z) {
  if (reject_inside_begin_end(c)) return;
  CurrentState& current = c.state.current;
  const double near = c.state.viewport.depth_near, far = c.state.viewport.depth_far;
  const double depth = z <= 0.0f ? near : z >= 1.0f ? far : near + z * (far - near);
  current.raster_position = {x, y, static_cast<float>(depth), 1.0f};
  current.raster_position_valid = true;
  current.raster_color = clamp_color(current.color);
  current.raster_texcoords = current.texcoords;
  current.raster_distance =
      c.state.fog.coordinate_source == GL_FOG_COORD ? current.fog_coord : 0.0f;
  raster_position_hit(c);  // as glRasterPos's (Mesa too; the spec names glRasterPos only)
}

template <class T>
void submit_raster_pos(T x, T y, T z, T w) {
  const Vec4 object{component_to_float(x), component_to_float(y), component_to_float(z),
                    component_to_float(w)};
  submit([object](Context& c) { raster_pos(c, object); });
}

template <class T>
void submit_window_pos(T x, T y, T z) {
  const float wx = component_to_float(x), wy = component_to_float(y), wz = component_to_float(z);
  submit([=](Context& c) { window_pos(c, wx, wy, wz); });
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

// clang-format off
void glRasterPos2s(GLshort x, GLshort y) { submit_raster_pos<GLshort>(x, y, 0, 1); }
void glRasterPos2i(GLint x, GLint y) { submit_raster_pos<GLint>(x, y, 0, 1); }
void glRasterPos2f(GLfloat x, GLfloat y) { submit_raster_pos<GLfloat>(x, y, 0, 1); }
void glRasterPos2d(GLdouble x, GLdouble y) { submit_raster_pos<GLdouble>(x, y, 0, 1); }
void glRasterPos3s(GLshort x, GLshort y, GLshort z) { submit_raster_pos<GLshort>(x, y, z, 1); }
void glRasterPos3i(GLint x, GLint y, GLint z) { submit_raster_pos<GLint>(x, y, z, 1); }
void glRasterPos3f(GLfloat x, GLfloat y, GLfloat z) { submit_raster_pos<GLfloat>(x, y, z, 1); }
void glRasterPos3d(GLdouble x, GLdouble y, GLdouble z) { submit_raster_pos<GLdouble>(x, y, z, 1); }
void glRasterPos4s(GLshort x, GLshort y, GLshort z, GLshort w) { submit_raster_pos(x, y, z, w); }
void glRasterPos4i(GLint x, GLint y, GLint z, GLint w) { submit_raster_pos(x, y, z, w); }
void glRasterPos4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) { submit_raster_pos(x, y, z, w); }
void glRasterPos4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) { submit_raster_pos(x, y, z, w); }
void glRasterPos2sv(const GLshort* v) { submit_raster_pos<GLshort>(v[0], v[1], 0, 1); }
void glRasterPos2iv(const GLint* v) { submit_raster_pos<GLint>(v[0], v[1], 0, 1); }
void glRasterPos2fv(const GLfloat* v) { submit_raster_pos<GLfloat>(v[0], v[1], 0, 1); }
void glRasterPos2dv(const GLdouble* v) { submit_raster_pos<GLdouble>(v[0], v[1], 0, 1); }
void glRasterPos3sv(const GLshort* v) { submit_raster_pos<GLshort>(v[0], v[1], v[2], 1); }
void glRasterPos3iv(const GLint* v) { submit_raster_pos<GLint>(v[0], v[1], v[2], 1); }
void glRasterPos3fv(const GLfloat* v) { submit_raster_pos<GLfloat>(v[0], v[1], v[2], 1); }
void glRasterPos3dv(const GLdouble* v) { submit_raster_pos<GLdouble>(v[0], v[1], v[2], 1); }
void glRasterPos4sv(const GLshort* v) { submit_raster_pos(v[0], v[1], v[2], v[3]); }
void glRasterPos4iv(const GLint* v) { submit_raster_pos(v[0], v[1], v[2], v[3]); }
void glRasterPos4fv(const GLfloat* v) { submit_raster_pos(v[0], v[1], v[2], v[3]); }
void glRasterPos4dv(const GLdouble* v) { submit_raster_pos(v[0], v[1], v[2], v[3]); }

void glWindowPos2s(GLshort x, GLshort y) { submit_window_pos<GLshort>(x, y, 0); }
void glWindowPos2i(GLint x, GLint y) { submit_window_pos<GLint>(x, y, 0); }
void glWindowPos2f(GLfloat x, GLfloat y) { submit_window_pos<GLfloat>(x, y, 0); }
void glWindowPos2d(GLdouble x, GLdouble y) { submit_window_pos<GLdouble>(x, y, 0); }
void glWindowPos3s(GLshort x, GLshort y, GLshort z) { submit_window_pos(x, y, z); }
void glWindowPos3i(GLint x, GLint y, GLint z) { submit_window_pos(x, y, z); }
void glWindowPos3f(GLfloat x, GLfloat y, GLfloat z) { submit_window_pos(x, y, z); }
void glWindowPos3d(GLdouble x, GLdouble y, GLdouble z) { submit_window_pos(x, y, z); }
void glWindowPos2sv(const GLshort* v) { submit_window_pos<GLshort>(v[0], v[1], 0); }
void glWindowPos2iv(const GLint* v) { submit_window_pos<GLint>(v[0], v[1], 0); }
void glWindowPos2fv(const GLfloat* v) { submit_window_pos<GLfloat>(v[0], v[1], 0); }
void glWindowPos2dv(const GLdouble* v) { submit_window_pos<GLdouble>(v[0], v[1], 0); }
void glWindowPos3sv(const GLshort* v) { submit_window_pos(v[0], v[1], v[2]); }
void glWindowPos3iv(const GLint* v) { submit_window_pos(v[0], v[1], v[2]); }
void glWindowPos3fv(const GLfloat* v) { submit_window_pos(v[0], v[1], v[2]); }
void glWindowPos3dv(const GLdouble* v) { submit_window_pos(v[0], v[1], v[2]); }
// clang-format on

}  // extern "C"
