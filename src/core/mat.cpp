#include "core/mat.hpp"

#include <cmath>

namespace candela {
namespace {

// Cofactor expansion in double precision: single-precision cofactors of a
// 4×4 lose several digits on the ill-conditioned projection matrices that
// GL programs build.
using Array4x4 = std::array<std::array<double, 4>, 4>;

double minor3(const Array4x4& a, int skip_row, int skip_col) {
  double m[3][3];
  for (int i = 0, r = 0; i < 4; ++i) {
    if (i == skip_row) continue;
    for (int j = 0, c = 0; j < 4; ++j) {
      if (j == skip_col) continue;
      m[r][c++] = a[i][j];
    }
    ++r;
  }
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

Array4x4 to_array(const Mat4& m) {
  Array4x4 a{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) a[i][j] = m(i, j);
  return a;
}

double determinant_of(const Array4x4& a) {
  double det = 0.0;
  for (int j = 0; j < 4; ++j) det += ((j % 2 == 0) ? 1.0 : -1.0) * a[0][j] * minor3(a, 0, j);
  return det;
}

}  // namespace

float determinant(const Mat3& m) {
  return m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) -
         m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
         m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
}

float determinant(const Mat4& m) {
  return static_cast<float>(determinant_of(to_array(m)));
}

Mat3 inverse(const Mat3& m, bool* invertible) {
  double a[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a[i][j] = m(i, j);
  double cof[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int r0 = (i + 1) % 3, r1 = (i + 2) % 3, c0 = (j + 1) % 3, c1 = (j + 2) % 3;
      cof[i][j] = a[r0][c0] * a[r1][c1] - a[r0][c1] * a[r1][c0];
    }
  double det = a[0][0] * cof[0][0] + a[0][1] * cof[0][1] + a[0][2] * cof[0][2];
  bool ok = det != 0.0 && std::isfinite(det);
  if (invertible) *invertible = ok;
  if (!ok) return Mat3::identity();
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = static_cast<float>(cof[j][i] / det);
  return r;
}

Mat4 inverse(const Mat4& m, bool* invertible) {
  Array4x4 a = to_array(m);
  double det = determinant_of(a);
  bool ok = det != 0.0 && std::isfinite(det);
  if (invertible) *invertible = ok;
  if (!ok) return Mat4::identity();
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double sign = ((i + j) % 2 == 0) ? 1.0 : -1.0;
      // Adjugate: the transpose of the cofactor matrix.
      r(j, i) = static_cast<float>(sign * minor3(a, i, j) / det);
    }
  return r;
}

Mat3 inverse_transpose(const Mat4& m) {
  return transpose(inverse(upper_left(m)));
}

}  // namespace candela
