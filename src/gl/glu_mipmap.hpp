// What GLU's 2D and 3D mipmap builders share (GLU 1.3 §3.1,
// glu_mipmap.cpp and glu_mipmap_3d.cpp), after SGI's reference GLU.
//
// Consumes: sizes and GL format / type enums.
// Produces: GLU's error codes and the sizes its builders choose.
#pragma once

#include "gl/gl_headers.hpp"

namespace candela::gl {

// 0, GLU_INVALID_ENUM (an unknown format or type) or GLU_INVALID_OPERATION
// (a packed type of the wrong format).
GLint glu_error_of(GLenum format, GLenum type);

// A box-filter position past the image's edge reads the opposite edge.
int glu_wrap_index(double position, int size);

// SGI's nearestPower: halve until 1 (→ that power) or 3 (→ twice it).
int nearest_power(int value);

int floor_log2(int value);

}  // namespace candela::gl
