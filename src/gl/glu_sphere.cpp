// gluSphere (GLU 1.3 §6.7): a sphere of `slices` meridians and `stacks`
// parallels around the z axis, from +z (stack 0) to −z (stack `stacks`).
// Slice i sits at angle 2πi/slices measured from +y towards +x, so vertex
// (i, j) is r·(sin φ_j sin θ_i, sin φ_j cos θ_i, cos φ_j) with φ_j = πj/stacks.
// The geometry conventions shared with the other quadrics are in
// glu_quadric.hpp.
#include <algorithm>

#include "gl/glu_quadric.hpp"

namespace candela::gl::glu {
namespace {

struct SphereGeometry {
  int slices, stacks;
  float radius;
  AngleTable around;       // θ_i: unit circle (positions and smooth normals)
  AngleTable around_flat;  // θ_i − half a slice: face normals
  AngleTable down;         // φ_j scaled by the radius, exact 0 at the poles
  AngleTable down_normal;  // φ_j, negated for GLU_INSIDE
  AngleTable down_flat;    // φ_j − half a stack, negated for GLU_INSIDE

  void vertex(int i, int j) const {
    glVertex3f(down.sin[j] * around.sin[i], down.sin[j] * around.cos[i], down.cos[j]);
  }
  void smooth_normal(int i, int j) const {
    glNormal3f(around.sin[i] * down_normal.sin[j], around.cos[i] * down_normal.sin[j],
               down_normal.cos[j]);
  }
  void flat_normal(int i, int j) const {
    glNormal3f(around_flat.sin[i] * down_flat.sin[j], around_flat.cos[i] * down_flat.sin[j],
               down_flat.cos[j]);
  }
  void texcoord_at(const GLUquadric& q, int i, int j) const {
    texcoord(q, 1 - static_cast<float>(i) / slices, 1 - static_cast<float>(j) / stacks);
  }
};

// One polar cap as a fan around its pole. `ring` is the parallel next to
// the pole, `flat_row` the stack whose face normals the fan takes;
// `descending` walks the slices from `slices` down to 0, which is how the
// fan keeps its triangles facing out. A descending fan gives face normals
// one slice ahead and none to its first rim vertex, which flat shading
// never uses (the provoking vertex of a fan triangle is its last).
void draw_cap(const GLUquadric& q, const SphereGeometry& g, float pole_z, int ring, int flat_row,
              bool descending) {
  glBegin(GL_TRIANGLE_FAN);
  glVertex3f(0.0f, 0.0f, pole_z);
  for (int k = 0; k <= g.slices; ++k) {
    const int i = descending ? g.slices - k : k;
    if (q.normals == GLU_SMOOTH) g.smooth_normal(i, ring);
    if (q.normals == GLU_FLAT && !(descending && i == g.slices))
      g.flat_normal(descending ? i + 1 : i, flat_row);
    g.vertex(i, ring);
  }
  glEnd();
}

// The band between parallels j and j + 1 as a quad strip.
void draw_band(const GLUquadric& q, const SphereGeometry& g, int j) {
  const int first = q.outside() ? j + 1 : j, second = q.outside() ? j : j + 1;
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= g.slices; ++i) {
    if (q.normals == GLU_SMOOTH) g.smooth_normal(i, first);
    g.texcoord_at(q, i, first);
    g.vertex(i, first);
    if (q.normals == GLU_SMOOTH) g.smooth_normal(i, second);
    if (q.normals == GLU_FLAT) g.flat_normal(i, j + 1);
    g.texcoord_at(q, i, second);
    g.vertex(i, second);
  }
  glEnd();
}

void draw_sphere_fill(const GLUquadric& q, const SphereGeometry& g) {
  int first_band = 0, end_band = g.stacks;
  // Without texture coordinates the caps are fans; with them every stack is
  // a band, because each slice needs its own texture coordinate at the pole.
  if (!q.texture_coords) {
    first_band = 1;
    end_band = g.stacks - 1;
    if (q.normals == GLU_SMOOTH) g.smooth_normal(0, 0);
    draw_cap(q, g, g.radius, 1, 1, q.outside());
    // GLU indexes the slice table with the stack count for the south pole's
    // normal; its sine factor is sin π ≈ 0, so any slice gives the same
    // normal to float precision. Slice 0 stands in when the index is past
    // the table.
    if (q.normals == GLU_SMOOTH) g.smooth_normal(g.stacks <= g.slices ? g.stacks : 0, g.stacks);
    draw_cap(q, g, -g.radius, g.stacks - 1, g.stacks, !q.outside());
  }
  for (int j = first_band; j < end_band; ++j) draw_band(q, g, j);
}

void draw_sphere_points(const GLUquadric& q, const SphereGeometry& g) {
  glBegin(GL_POINTS);
  for (int j = 0; j <= g.stacks; ++j)
    for (int i = 0; i < g.slices; ++i) {
      if (q.normals != GLU_NONE) g.smooth_normal(i, j);
      g.texcoord_at(q, i, j);
      g.vertex(i, j);
    }
  glEnd();
}

// Parallels (without the poles), then meridians. Flat normals mix the tables
// as GLU does: face normals around a parallel, vertex latitude; and the
// other way round along a meridian.
void draw_sphere_lines(const GLUquadric& q, const SphereGeometry& g) {
  for (int j = 1; j < g.stacks; ++j) {
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= g.slices; ++i) {
      if (q.normals == GLU_SMOOTH) g.smooth_normal(i, j);
      if (q.normals == GLU_FLAT)
        glNormal3f(g.around_flat.sin[i] * g.down_normal.sin[j],
                   g.around_flat.cos[i] * g.down_normal.sin[j], g.down_normal.cos[j]);
      g.texcoord_at(q, i, j);
      g.vertex(i, j);
    }
    glEnd();
  }
  for (int i = 0; i < g.slices; ++i) {
    glBegin(GL_LINE_STRIP);
    for (int j = 0; j <= g.stacks; ++j) {
      if (q.normals == GLU_SMOOTH) g.smooth_normal(i, j);
      if (q.normals == GLU_FLAT)
        glNormal3f(g.around.sin[i] * g.down_flat.sin[j], g.around.cos[i] * g.down_flat.sin[j],
                   g.down_flat.cos[j]);
      g.texcoord_at(q, i, j);
      g.vertex(i, j);
    }
    glEnd();
  }
}

}  // namespace
}  // namespace candela::gl::glu

using namespace candela::gl::glu;

extern "C" GLAPI void GLAPIENTRY gluSphere(GLUquadric* quad, GLdouble radius, GLint slices,
                                           GLint stacks) {
  if (!quad) return;
  slices = std::min(slices, kMaxDivisions);
  stacks = std::min(stacks, kMaxDivisions);
  if (slices < 2 || stacks < 1 || !(radius >= 0.0) || !std::isfinite(radius))
    return quad->report(GLU_INVALID_VALUE);
  SphereGeometry g{slices, stacks, static_cast<float>(radius), {}, {}, {}, {}, {}};
  const double sign = quad->outside() ? 1.0 : -1.0;
  g.around = make_angle_table(slices, [&](int i) { return 2 * kPi * i / slices; });
  g.around_flat = make_angle_table(slices, [&](int i) { return 2 * kPi * (i - 0.5) / slices; });
  close_turn(g.around, slices);
  close_turn(g.around_flat, slices);
  g.down = make_angle_table(
      stacks, [&](int j) { return kPi * j / stacks; }, radius);
  g.down.sin[0] = 0.0f;  // the poles are exact points
  g.down.sin[static_cast<size_t>(stacks)] = 0.0f;
  g.down_normal = make_angle_table(
      stacks, [&](int j) { return kPi * j / stacks; }, sign);
  g.down_flat = make_angle_table(
      stacks, [&](int j) { return kPi * (j - 0.5) / stacks; }, sign);
  switch (quad->draw_style) {
    case GLU_FILL:
      return draw_sphere_fill(*quad, g);
    case GLU_POINT:
      return draw_sphere_points(*quad, g);
    case GLU_LINE:
    case GLU_SILHOUETTE:
      return draw_sphere_lines(*quad, g);
    default:
      return;
  }
}
