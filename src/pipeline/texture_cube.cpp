#include "pipeline/texture_cube.hpp"

#include <cmath>

namespace candela::pipeline {
namespace {

// Table 3.19's sc, tc and ma of `face` for the vector (x, y, z): the same
// selection serves the direction and its derivatives.
struct FaceAxes {
  float sc, tc, ma;
};

FaceAxes face_axes(int face, float x, float y, float z) {
  switch (face) {
    case 0:  // +X
      return {-z, -y, x};
    case 1:  // −X
      return {z, -y, x};
    case 2:  // +Y
      return {x, z, y};
    case 3:  // −Y
      return {x, -z, y};
    case 4:  // +Z
      return {x, -y, z};
    default:  // −Z
      return {-x, -y, z};
  }
}

int major_face(float rx, float ry, float rz) {
  const float ax = std::fabs(rx), ay = std::fabs(ry), az = std::fabs(rz);
  if (az >= std::fmax(ax, ay)) return rz < 0 ? 5 : 4;
  if (ax > ay) return rx < 0 ? 1 : 0;
  return ry < 0 ? 3 : 2;
}

}  // namespace

CubeFaceCoordinates select_cube_face(float rx, float ry, float rz) {
  CubeFaceCoordinates c;
  c.face = major_face(rx, ry, rz);
  const FaceAxes a = face_axes(c.face, rx, ry, rz);
  c.sc = a.sc, c.tc = a.tc, c.ma = a.ma;
  const float half_inverse = 0.5f / std::fabs(a.ma);  // ½ / |ma|, as llvmpipe scales
  c.s = a.sc * half_inverse + 0.5f;
  c.t = a.tc * half_inverse + 0.5f;
  return c;
}

CubeFaceDerivatives cube_face_derivatives(const CubeFaceCoordinates& face, float drx, float dry,
                                          float drz) {
  const FaceAxes d = face_axes(face.face, drx, dry, drz);
  // d(sc / |ma|) = (dsc·|ma| − sc·d|ma|) / ma², d|ma| = sign(ma)·dma.
  const float abs_ma = std::fabs(face.ma);
  const float d_abs_ma = face.ma < 0 ? -d.ma : d.ma;
  const float scale = 0.5f / (face.ma * face.ma);
  return {(d.sc * abs_ma - face.sc * d_abs_ma) * scale,
          (d.tc * abs_ma - face.tc * d_abs_ma) * scale};
}

}  // namespace candela::pipeline
