// The GLU quadric object (GLU 1.3 specification §6) shared by
// glu_quadric.cpp (state, cylinder, disks) and glu_sphere.cpp.
//
// Quadrics are drawn through the GL API (glBegin/glNormal/glTexCoord/
// glVertex), so they land in display lists and take the current state like
// any other geometry. The vertices, their order, the primitive types and the
// normals are those of SGI's GLU (which Mesa ships and programs are tuned
// against): a slice or stack count up to 239, values computed in float from
// angles in float, caps as triangle fans unless texturing a sphere. Matching
// them matters beyond looks: flat shading takes the provoking vertex's
// normal, and quad strips split along the diagonal the order implies.
#pragma once

#include <array>
#include <cmath>

#include "gl/gl_headers.hpp"
// glu.h after gl_headers.hpp, which sets GL_GLEXT_PROTOTYPES for gl.h.
#include <GL/glu.h>

class GLUquadric {
 public:
  GLenum normals = GLU_SMOOTH;                         // gluQuadricNormals
  bool texture_coords = false;                         // gluQuadricTexture
  GLenum orientation = GLU_OUTSIDE;                    // gluQuadricOrientation
  GLenum draw_style = GLU_FILL;                        // gluQuadricDrawStyle
  void(GLAPIENTRY* error_callback)(GLenum) = nullptr;  // gluQuadricCallback(GLU_ERROR)

  void report(GLenum error) const {
    if (error_callback) error_callback(error);
  }
  bool outside() const { return orientation == GLU_OUTSIDE; }
};

namespace candela::gl::glu {

// SGI's tables hold at most 240 entries: larger slice or stack counts are
// silently reduced to 239.
inline constexpr int kMaxDivisions = 239;
inline constexpr double kPi = 3.14159265358979323846;

// sin and cos of `count + 1` angles, in float as GLU keeps them.
struct AngleTable {
  std::array<float, kMaxDivisions + 2> sin{}, cos{};
};

// angle_i = float(angle_of(i)), sin/cos evaluated in double and stored in
// float, for i in [0, count]. `scale` multiplies both (a radius or a normal
// ratio), after the rounding to float of the angle.
template <class AngleOf>
AngleTable make_angle_table(int count, AngleOf angle_of, double scale = 1.0) {
  AngleTable table;
  for (int i = 0; i <= count; ++i) {
    const float angle = static_cast<float>(angle_of(i));
    table.sin[static_cast<size_t>(i)] = static_cast<float>(scale * std::sin(angle));
    table.cos[static_cast<size_t>(i)] = static_cast<float>(scale * std::cos(angle));
  }
  return table;
}

// GLU closes a full turn by copying entry 0 (exactly 0 and 1), not by
// evaluating 2π.
inline void close_turn(AngleTable& table, int count) {
  table.sin[static_cast<size_t>(count)] = table.sin[0];
  table.cos[static_cast<size_t>(count)] = table.cos[0];
}

inline void texcoord(const GLUquadric& q, float s, float t) {
  if (q.texture_coords) glTexCoord2f(s, t);
}

}  // namespace candela::gl::glu
