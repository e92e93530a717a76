// Mat3 and Mat4: column-major, as OpenGL stores matrices (spec §2.11.2), so
// `data()` can be handed to and taken from glLoadMatrixf unchanged.
// `m(row, col)` reads the way the mathematics is written.
#pragma once

#include <array>

#include "core/vec.hpp"

namespace candela {

struct Mat3 {
  std::array<float, 9> elements{};  // column-major: elements[col * 3 + row]

  constexpr float& operator()(int row, int col) { return elements[col * 3 + row]; }
  constexpr float operator()(int row, int col) const { return elements[col * 3 + row]; }
  constexpr Vec3 column(int col) const {
    return {elements[col * 3], elements[col * 3 + 1], elements[col * 3 + 2]};
  }
  constexpr Vec3 row(int r) const { return {(*this)(r, 0), (*this)(r, 1), (*this)(r, 2)}; }

  static constexpr Mat3 identity() {
    Mat3 m;
    m(0, 0) = m(1, 1) = m(2, 2) = 1.0f;
    return m;
  }
  static constexpr Mat3 from_columns(Vec3 c0, Vec3 c1, Vec3 c2) {
    return Mat3{{c0.x, c0.y, c0.z, c1.x, c1.y, c1.z, c2.x, c2.y, c2.z}};
  }
  friend constexpr bool operator==(const Mat3&, const Mat3&) = default;
};

struct Mat4 {
  std::array<float, 16> elements{};  // column-major: elements[col * 4 + row]

  constexpr float& operator()(int row, int col) { return elements[col * 4 + row]; }
  constexpr float operator()(int row, int col) const { return elements[col * 4 + row]; }
  constexpr const float* data() const { return elements.data(); }
  constexpr Vec4 column(int col) const {
    return {elements[col * 4], elements[col * 4 + 1], elements[col * 4 + 2], elements[col * 4 + 3]};
  }
  constexpr Vec4 row(int r) const {
    return {(*this)(r, 0), (*this)(r, 1), (*this)(r, 2), (*this)(r, 3)};
  }

  static constexpr Mat4 identity() {
    Mat4 m;
    m(0, 0) = m(1, 1) = m(2, 2) = m(3, 3) = 1.0f;
    return m;
  }
  static constexpr Mat4 from_column_major(const float* values) {
    Mat4 m;
    for (int i = 0; i < 16; ++i) m.elements[i] = values[i];
    return m;
  }
  static constexpr Mat4 from_columns(Vec4 c0, Vec4 c1, Vec4 c2, Vec4 c3) {
    return Mat4{{c0.x, c0.y, c0.z, c0.w, c1.x, c1.y, c1.z, c1.w, c2.x, c2.y, c2.z, c2.w, c3.x, c3.y,
                 c3.z, c3.w}};
  }
  friend constexpr bool operator==(const Mat4&, const Mat4&) = default;
};

constexpr Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = dot(a.row(i), b.column(j));
  return r;
}

constexpr Vec3 operator*(const Mat3& m, Vec3 v) {
  return {dot(m.row(0), v), dot(m.row(1), v), dot(m.row(2), v)};
}

constexpr Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r(i, j) = dot(a.row(i), b.column(j));
  return r;
}

constexpr Vec4 operator*(const Mat4& m, Vec4 v) {
  return {dot(m.row(0), v), dot(m.row(1), v), dot(m.row(2), v), dot(m.row(3), v)};
}

constexpr Mat3 transpose(const Mat3& m) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m(j, i);
  return r;
}

constexpr Mat4 transpose(const Mat4& m) {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r(i, j) = m(j, i);
  return r;
}

// The upper-left 3×3 block: the linear part of an affine transform.
constexpr Mat3 upper_left(const Mat4& m) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m(i, j);
  return r;
}

float determinant(const Mat3& m);
float determinant(const Mat4& m);

// Inverses by cofactors, computed in double. A singular matrix (determinant
// zero or not finite) yields the identity and `invertible = false`, which is
// what the GL needs when a modelview matrix cannot transform normals.
Mat3 inverse(const Mat3& m, bool* invertible = nullptr);
Mat4 inverse(const Mat4& m, bool* invertible = nullptr);

// The matrix that transforms normals: (M⁻¹)ᵀ of the upper-left 3×3 block
// (spec §2.11.3).
Mat3 inverse_transpose(const Mat4& m);

}  // namespace candela
