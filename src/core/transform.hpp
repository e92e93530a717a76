// The matrices of OpenGL 1.x's transformation calls, each exactly as the
// spec (§2.11.2) or GLU defines it, so the GL entry points are one-liners.
#pragma once

#include "core/mat.hpp"
#include "core/vec.hpp"

namespace candela {

inline constexpr float kPi = 3.14159265358979323846f;

constexpr float radians(float degrees) {
  return degrees * (kPi / 180.0f);
}

Mat4 translate(Vec3 offset);
Mat4 scale(Vec3 factors);
// Rotation by `angle_degrees` counter-clockwise about `axis`, as glRotate;
// the axis is normalised first, and a zero axis gives the identity.
Mat4 rotate(float angle_degrees, Vec3 axis);
// glFrustum and glOrtho: view volume to clip coordinates.
Mat4 frustum(float left, float right, float bottom, float top, float near, float far);
Mat4 ortho(float left, float right, float bottom, float top, float near, float far);
// gluPerspective (fovy in degrees) and gluLookAt.
Mat4 perspective(float fov_y_degrees, float aspect, float near, float far);
Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up);

// A point (w = 1) and a direction (w = 0) through a 4×4 matrix.
constexpr Vec4 transform_point(const Mat4& m, Vec3 p) {
  return m * Vec4(p, 1.0f);
}
constexpr Vec3 transform_vector(const Mat4& m, Vec3 v) {
  return (m * Vec4(v, 0.0f)).xyz();
}

}  // namespace candela
