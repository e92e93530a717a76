// glutSolidTeapot / glutWireTeapot: the Utah teapot of Martin Newell
// (1975) as GLUT draws it — ten bicubic Bézier patches (rim, body, lid,
// bottom, handle, spout), the first six mirrored into all four quadrants
// and the handle and spout across y, stood upright (rotated −90° about x),
// scaled by size / 2 and lowered by 1.5 so it sits around the origin. GLUT
// tessellates each patch on a 14 × 14 grid for the solid and 10 × 10 for
// the wire teapot; so do we. GLUT evaluates the patches with glMap2 /
// glEvalMesh2 and GL_AUTO_NORMAL; Candela's GL has no evaluators, so the
// patches are evaluated here, with the same sampling, primitive order and
// normals (∂P/∂u × ∂P/∂v, normalised). Like GLUT's, the teapot's polygons
// wind clockwise seen from outside: programs that cull set glFrontFace(GL_CW).
#include <array>
#include <cmath>

#include "glut/glut_state.hpp"

namespace candela::glut {
namespace {

// Control-point indices of the ten patches, four rows of four.
constexpr int kPatches[10][16] = {
    {102, 103, 104, 105, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15},                // rim
    {12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27},              // body
    {24, 25, 26, 27, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40},              // body
    {96, 96, 96, 96, 97, 98, 99, 100, 101, 101, 101, 101, 0, 1, 2, 3},             // lid
    {0, 1, 2, 3, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117},      // lid
    {118, 118, 118, 118, 124, 122, 119, 121, 123, 126, 125, 120, 40, 39, 38, 37},  // bottom
    {41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56},              // handle
    {53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 28, 65, 66, 67},              // handle
    {68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83},              // spout
    {80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95},              // spout
};

// Newell's control points (one quadrant; x forward, z up).
constexpr double kPoints[127][3] = {
    {0.2, 0, 2.7},
    {0.2, -0.112, 2.7},
    {0.112, -0.2, 2.7},
    {0, -0.2, 2.7},
    {1.3375, 0, 2.53125},
    {1.3375, -0.749, 2.53125},
    {0.749, -1.3375, 2.53125},
    {0, -1.3375, 2.53125},
    {1.4375, 0, 2.53125},
    {1.4375, -0.805, 2.53125},
    {0.805, -1.4375, 2.53125},
    {0, -1.4375, 2.53125},
    {1.5, 0, 2.4},
    {1.5, -0.84, 2.4},
    {0.84, -1.5, 2.4},
    {0, -1.5, 2.4},
    {1.75, 0, 1.875},
    {1.75, -0.98, 1.875},
    {0.98, -1.75, 1.875},
    {0, -1.75, 1.875},
    {2, 0, 1.35},
    {2, -1.12, 1.35},
    {1.12, -2, 1.35},
    {0, -2, 1.35},
    {2, 0, 0.9},
    {2, -1.12, 0.9},
    {1.12, -2, 0.9},
    {0, -2, 0.9},
    {-2, 0, 0.9},
    {2, 0, 0.45},
    {2, -1.12, 0.45},
    {1.12, -2, 0.45},
    {0, -2, 0.45},
    {1.5, 0, 0.225},
    {1.5, -0.84, 0.225},
    {0.84, -1.5, 0.225},
    {0, -1.5, 0.225},
    {1.5, 0, 0.15},
    {1.5, -0.84, 0.15},
    {0.84, -1.5, 0.15},
    {0, -1.5, 0.15},
    {-1.6, 0, 2.025},
    {-1.6, -0.3, 2.025},
    {-1.5, -0.3, 2.25},
    {-1.5, 0, 2.25},
    {-2.3, 0, 2.025},
    {-2.3, -0.3, 2.025},
    {-2.5, -0.3, 2.25},
    {-2.5, 0, 2.25},
    {-2.7, 0, 2.025},
    {-2.7, -0.3, 2.025},
    {-3, -0.3, 2.25},
    {-3, 0, 2.25},
    {-2.7, 0, 1.8},
    {-2.7, -0.3, 1.8},
    {-3, -0.3, 1.8},
    {-3, 0, 1.8},
    {-2.7, 0, 1.575},
    {-2.7, -0.3, 1.575},
    {-3, -0.3, 1.35},
    {-3, 0, 1.35},
    {-2.5, 0, 1.125},
    {-2.5, -0.3, 1.125},
    {-2.65, -0.3, 0.9375},
    {-2.65, 0, 0.9375},
    {-2, -0.3, 0.9},
    {-1.9, -0.3, 0.6},
    {-1.9, 0, 0.6},
    {1.7, 0, 1.425},
    {1.7, -0.66, 1.425},
    {1.7, -0.66, 0.6},
    {1.7, 0, 0.6},
    {2.6, 0, 1.425},
    {2.6, -0.66, 1.425},
    {3.1, -0.66, 0.825},
    {3.1, 0, 0.825},
    {2.3, 0, 2.1},
    {2.3, -0.25, 2.1},
    {2.4, -0.25, 2.025},
    {2.4, 0, 2.025},
    {2.7, 0, 2.4},
    {2.7, -0.25, 2.4},
    {3.3, -0.25, 2.4},
    {3.3, 0, 2.4},
    {2.8, 0, 2.475},
    {2.8, -0.25, 2.475},
    {3.525, -0.25, 2.49375},
    {3.525, 0, 2.49375},
    {2.9, 0, 2.475},
    {2.9, -0.15, 2.475},
    {3.45, -0.15, 2.5125},
    {3.45, 0, 2.5125},
    {2.8, 0, 2.4},
    {2.8, -0.15, 2.4},
    {3.2, -0.15, 2.4},
    {3.2, 0, 2.4},
    {0, 0, 3.15},
    {0.8, 0, 3.15},
    {0.8, -0.45, 3.15},
    {0.45, -0.8, 3.15},
    {0, -0.8, 3.15},
    {0, 0, 2.85},
    {1.4, 0, 2.4},
    {1.4, -0.784, 2.4},
    {0.784, -1.4, 2.4},
    {0, -1.4, 2.4},
    {0.4, 0, 2.55},
    {0.4, -0.224, 2.55},
    {0.224, -0.4, 2.55},
    {0, -0.4, 2.55},
    {1.3, 0, 2.55},
    {1.3, -0.728, 2.55},
    {0.728, -1.3, 2.55},
    {0, -1.3, 2.55},
    {1.3, 0, 2.4},
    {1.3, -0.728, 2.4},
    {0.728, -1.3, 2.4},
    {0, -1.3, 2.4},
    {0, 0, 0},
    {1.425, -0.798, 0},
    {1.5, 0, 0.075},
    {1.425, 0, 0},
    {0.798, -1.425, 0},
    {0, -1.5, 0.075},
    {0, -1.425, 0},
    {1.5, -0.84, 0.075},
    {0.84, -1.5, 0.075},
};

using Patch = std::array<std::array<std::array<double, 3>, 4>, 4>;  // [row v][column u][xyz]

// The Bernstein cubics and their derivatives at t.
void bernstein(double t, double b[4], double d[4]) {
  const double s = 1 - t;
  b[0] = s * s * s, b[1] = 3 * t * s * s, b[2] = 3 * t * t * s, b[3] = t * t * t;
  d[0] = -3 * s * s, d[1] = 3 * s * s - 6 * t * s, d[2] = 6 * t * s - 3 * t * t, d[3] = 3 * t * t;
}

// The point at (u, v) with GL_AUTO_NORMAL's normal and the teapot's
// texture coordinates (s, t) = (u, v), issued as glEvalCoord2 would.
void evaluate(const Patch& p, double u, double v) {
  double bu[4], du[4], bv[4], dv[4];
  bernstein(u, bu, du);
  bernstein(v, bv, dv);
  double point[3] = {}, tangent_u[3] = {}, tangent_v[3] = {};
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 3; ++c) {
        point[c] += bv[j] * bu[k] * p[j][k][c];
        tangent_u[c] += bv[j] * du[k] * p[j][k][c];
        tangent_v[c] += dv[j] * bu[k] * p[j][k][c];
      }
  double n[3] = {tangent_u[1] * tangent_v[2] - tangent_u[2] * tangent_v[1],
                 tangent_u[2] * tangent_v[0] - tangent_u[0] * tangent_v[2],
                 tangent_u[0] * tangent_v[1] - tangent_u[1] * tangent_v[0]};
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (length > 0)
    for (double& c : n) c /= length;
  glNormal3dv(n);
  glTexCoord2d(u, v);
  glVertex3dv(point);
}

// glEvalMesh2 over a grid × grid lattice of [0, 1]²: quad strips along u
// for the solid, lines along both directions for the wire.
void mesh(const Patch& p, int grid, bool wire) {
  auto at = [&](int i, int j) {
    evaluate(p, static_cast<double>(i) / grid, static_cast<double>(j) / grid);
  };
  if (wire) {
    for (int j = 0; j <= grid; ++j) {
      glBegin(GL_LINE_STRIP);
      for (int i = 0; i <= grid; ++i) at(i, j);
      glEnd();
    }
    for (int i = 0; i <= grid; ++i) {
      glBegin(GL_LINE_STRIP);
      for (int j = 0; j <= grid; ++j) at(i, j);
      glEnd();
    }
    return;
  }
  for (int j = 0; j < grid; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= grid; ++i) at(i, j), at(i, j + 1);
    glEnd();
  }
}

// Patch `index` mirrored by (sx, sy); a single mirror reverses the columns
// so the surface keeps its orientation.
Patch mirrored_patch(int index, double sx, double sy) {
  const bool reverse = (sx < 0) != (sy < 0);
  Patch p{};
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 4; ++k) {
      const double* point = kPoints[kPatches[index][j * 4 + (reverse ? 3 - k : k)]];
      p[j][k] = {sx * point[0], sy * point[1], point[2]};
    }
  return p;
}

void draw_teapot(double size, int grid, bool wire) {
  glPushAttrib(GL_ENABLE_BIT);
  glEnable(GL_NORMALIZE);
  glPushMatrix();
  glRotated(270.0, 1.0, 0.0, 0.0);
  glScaled(0.5 * size, 0.5 * size, 0.5 * size);
  glTranslated(0.0, 0.0, -1.5);
  for (int i = 0; i < 10; ++i) {
    mesh(mirrored_patch(i, 1, 1), grid, wire);
    mesh(mirrored_patch(i, 1, -1), grid, wire);
    if (i < 6) {  // rim, body, lid and bottom go all the way round
      mesh(mirrored_patch(i, -1, 1), grid, wire);
      mesh(mirrored_patch(i, -1, -1), grid, wire);
    }
  }
  glPopMatrix();
  glPopAttrib();
}

}  // namespace
}  // namespace candela::glut

extern "C" {

void glutSolidTeapot(double size) {
  candela::glut::draw_teapot(size, 14, false);
}
void glutWireTeapot(double size) {
  candela::glut::draw_teapot(size, 10, true);
}

}  // extern "C"
