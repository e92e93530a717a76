#include "core/transform.hpp"

#include <cmath>

namespace candela {

Mat4 translate(Vec3 offset) {
  Mat4 m = Mat4::identity();
  m(0, 3) = offset.x;
  m(1, 3) = offset.y;
  m(2, 3) = offset.z;
  return m;
}

Mat4 scale(Vec3 factors) {
  Mat4 m = Mat4::identity();
  m(0, 0) = factors.x;
  m(1, 1) = factors.y;
  m(2, 2) = factors.z;
  return m;
}

namespace {

// A rotation about a coordinate axis keeps exact 0s and 1s off the rotated
// plane (the general formula gives u_z²(1 − c) + c = 0.99999994 for 90° about
// z in float). Mesa special-cases these axes the same way, so lit normals
// and light positions under glRotatef(a, 0, 0, 1) match it to the bit.
bool rotate_about_coordinate_axis(float c, float s, Vec3 axis, Mat4& m) {
  int i = 0;  // the plane (i, j) that rotates about the remaining axis
  int j = 0;
  float sign = 0.0f;
  if (axis.y == 0.0f && axis.z == 0.0f && axis.x != 0.0f) {
    i = 1, j = 2, sign = axis.x;
  } else if (axis.x == 0.0f && axis.z == 0.0f && axis.y != 0.0f) {
    i = 2, j = 0, sign = axis.y;
  } else if (axis.x == 0.0f && axis.y == 0.0f && axis.z != 0.0f) {
    i = 0, j = 1, sign = axis.z;
  } else {
    return false;
  }
  if (std::isnan(sign)) return false;  // the general path decides
  const float signed_s = sign < 0.0f ? -s : s;
  m(i, i) = c;
  m(j, j) = c;
  m(i, j) = -signed_s;
  m(j, i) = signed_s;
  return true;
}

}  // namespace

Mat4 rotate(float angle_degrees, Vec3 axis) {
  float c = std::cos(radians(angle_degrees));
  float s = std::sin(radians(angle_degrees));
  Mat4 m = Mat4::identity();
  if (rotate_about_coordinate_axis(c, s, axis, m)) return m;
  float len = length(axis);
  if (!(len > 0.0f)) return Mat4::identity();
  Vec3 u = axis / len;
  float t = 1.0f - c;
  // R = uuᵀ(1 − c) + I c + S s, with S the cross-product matrix of u.
  m(0, 0) = u.x * u.x * t + c;
  m(0, 1) = u.x * u.y * t - u.z * s;
  m(0, 2) = u.x * u.z * t + u.y * s;
  m(1, 0) = u.y * u.x * t + u.z * s;
  m(1, 1) = u.y * u.y * t + c;
  m(1, 2) = u.y * u.z * t - u.x * s;
  m(2, 0) = u.z * u.x * t - u.y * s;
  m(2, 1) = u.z * u.y * t + u.x * s;
  m(2, 2) = u.z * u.z * t + c;
  return m;
}

Mat4 frustum(float left, float right, float bottom, float top, float near, float far) {
  Mat4 m;
  m(0, 0) = 2.0f * near / (right - left);
  m(0, 2) = (right + left) / (right - left);
  m(1, 1) = 2.0f * near / (top - bottom);
  m(1, 2) = (top + bottom) / (top - bottom);
  m(2, 2) = -(far + near) / (far - near);
  m(2, 3) = -2.0f * far * near / (far - near);
  m(3, 2) = -1.0f;
  return m;
}

Mat4 ortho(float left, float right, float bottom, float top, float near, float far) {
  Mat4 m = Mat4::identity();
  m(0, 0) = 2.0f / (right - left);
  m(0, 3) = -(right + left) / (right - left);
  m(1, 1) = 2.0f / (top - bottom);
  m(1, 3) = -(top + bottom) / (top - bottom);
  m(2, 2) = -2.0f / (far - near);
  m(2, 3) = -(far + near) / (far - near);
  return m;
}

Mat4 perspective(float fov_y_degrees, float aspect, float near, float far) {
  float top = near * std::tan(radians(fov_y_degrees) * 0.5f);
  float right = top * aspect;
  return frustum(-right, right, -top, top, near, far);
}

Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up) {
  Vec3 forward = normalize(target - eye);
  Vec3 side = normalize(cross(forward, up));
  Vec3 true_up = cross(side, forward);
  Mat4 m = Mat4::identity();
  for (int c = 0; c < 3; ++c) {
    m(0, c) = side[c];
    m(1, c) = true_up[c];
    m(2, c) = -forward[c];
  }
  return m * translate(-eye);
}

}  // namespace candela
