// Cube-map face selection (OpenGL 1.5 spec §3.8.6, table 3.19): the face a
// direction (rx, ry, rz) points at, and the 2D coordinates in that face,
// s = ½(sc / |ma| + 1), t = ½(tc / |ma| + 1). Also the derivatives of those
// coordinates, from which the level of detail of a cube map is computed as
// llvmpipe computes it.
//
// Consumes: a direction, after the division by q.
// Produces: CubeFaceCoordinates (face 0 … 5 in the order of the targets,
//   +X, −X, +Y, −Y, +Z, −Z; s and t in [0, 1] for a finite non-zero
//   direction).
//
// The spec leaves ties between axes open; they are broken as llvmpipe does:
// z wins when |rz| ≥ max(|rx|, |ry|), else x when |rx| > |ry|, else y; a
// negative component (−0 is not) picks the negative face.
#pragma once

namespace candela::pipeline {

struct CubeFaceCoordinates {
  int face = 0;
  float sc = 0, tc = 0, ma = 0;  // table 3.19 (ma signed)
  float s = 0, t = 0;
};

CubeFaceCoordinates select_cube_face(float rx, float ry, float rz);

// The derivatives of the face's s and t along a screen axis, for a
// fragment whose direction picked `face` and whose direction changes by
// (drx, dry, drz) along that axis: the quotient rule on sc / |ma| and
// tc / |ma| with the face held (as llvmpipe: the neighbours' face is not
// looked at), times ½.
struct CubeFaceDerivatives {
  float ds = 0, dt = 0;
};
CubeFaceDerivatives cube_face_derivatives(const CubeFaceCoordinates& face, float drx, float dry,
                                          float drz);

}  // namespace candela::pipeline
