// GLU quadric objects (GLU 1.3 §6): the object and its state, gluCylinder,
// gluDisk and gluPartialDisk. gluSphere is in glu_sphere.cpp; the geometry
// conventions are described in glu_quadric.hpp.
#include "gl/glu_quadric.hpp"

#include <algorithm>
#include <new>

namespace candela::gl::glu {
namespace {

// ---- gluCylinder --------------------------------------------------------

struct CylinderGeometry {
  int slices, stacks;
  double base, height;
  float delta_radius;   // base − top
  float z_normal;       // the normal's z, the same on every side
  AngleTable position;  // unit circle at the slice angles
  AngleTable smooth;    // xy of the vertex normals (± height / side length)
  AngleTable flat;      // xy of the face normals, half a slice earlier

  float radius_at(int j) const {
    return static_cast<float>(base - delta_radius * (static_cast<float>(j) / stacks));
  }
  float z_at(int j) const { return static_cast<float>(j * height / stacks); }
  void vertex(int i, int j) const {
    const float r = radius_at(j);
    glVertex3f(r * position.sin[i], r * position.cos[i], z_at(j));
  }
  void texcoord_at(const GLUquadric& q, int i, int j) const {
    texcoord(q, 1 - static_cast<float>(i) / slices, static_cast<float>(j) / stacks);
  }
  // The normal GLU gives vertices of slice i in filled and line styles.
  void normal(const GLUquadric& q, int i) const {
    if (q.normals == GLU_FLAT) glNormal3f(flat.sin[i], flat.cos[i], z_normal);
    if (q.normals == GLU_SMOOTH) glNormal3f(smooth.sin[i], smooth.cos[i], z_normal);
  }
};

void draw_cylinder_fill(const GLUquadric& q, const CylinderGeometry& g) {
  for (int j = 0; j < g.stacks; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= g.slices; ++i) {
      g.normal(q, i);
      // Outside: the lower ring first, so the strip faces outwards.
      const int first = q.outside() ? j : j + 1, second = q.outside() ? j + 1 : j;
      g.texcoord_at(q, i, first);
      g.vertex(i, first);
      g.texcoord_at(q, i, second);
      g.vertex(i, second);
    }
    glEnd();
  }
}

void draw_cylinder_ring(const GLUquadric& q, const CylinderGeometry& g, int j) {
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i <= g.slices; ++i) {
    g.normal(q, i);
    g.texcoord_at(q, i, j);
    g.vertex(i, j);
  }
  glEnd();
}

// The lines along the side, one per slice; `normal_z` is 0 for the line
// style's, the side's z normal for points (as GLU has them).
void draw_cylinder_lengthwise(const GLUquadric& q, const CylinderGeometry& g, GLenum mode,
                              float normal_z) {
  if (mode == GL_POINTS) glBegin(GL_POINTS);
  for (int i = 0; i < g.slices; ++i) {
    if (q.normals != GLU_NONE) glNormal3f(g.smooth.sin[i], g.smooth.cos[i], normal_z);
    if (mode != GL_POINTS) glBegin(mode);
    for (int j = 0; j <= g.stacks; ++j) {
      g.texcoord_at(q, i, j);
      g.vertex(i, j);
    }
    if (mode != GL_POINTS) glEnd();
  }
  if (mode == GL_POINTS) glEnd();
}

void draw_cylinder(const GLUquadric& q, const CylinderGeometry& g) {
  switch (q.draw_style) {
    case GLU_FILL:
      return draw_cylinder_fill(q, g);
    case GLU_POINT:
      return draw_cylinder_lengthwise(q, g, GL_POINTS, g.z_normal);
    case GLU_LINE:
      for (int j = 1; j < g.stacks; ++j) draw_cylinder_ring(q, g, j);
      [[fallthrough]];
    case GLU_SILHOUETTE:
      draw_cylinder_ring(q, g, 0);
      draw_cylinder_ring(q, g, g.stacks);
      return draw_cylinder_lengthwise(q, g, GL_LINE_STRIP, 0.0f);
    default:
      return;
  }
}

// ---- gluPartialDisk -----------------------------------------------------

struct DiskGeometry {
  int slices, loops;
  double outer;
  float delta_radius;  // outer − inner
  AngleTable position;

  float radius_at(int j) const {
    return static_cast<float>(outer - delta_radius * (static_cast<float>(j) / loops));
  }
  // Texture coordinates map the disk of radius `outer` onto [0, 1]².
  void vertex(const GLUquadric& q, int i, float radius) const {
    const float t = static_cast<float>(radius / outer / 2);
    texcoord(q, t * position.sin[i] + 0.5f, t * position.cos[i] + 0.5f);
    glVertex3f(radius * position.sin[i], radius * position.cos[i], 0.0f);
  }
};

void draw_disk_fill(const GLUquadric& q, const DiskGeometry& g, bool has_hole) {
  int rings = g.loops;
  if (!has_hole) {
    // The innermost loop is a fan around the centre.
    rings = g.loops - 1;
    glBegin(GL_TRIANGLE_FAN);
    texcoord(q, 0.5f, 0.5f);
    glVertex3f(0.0f, 0.0f, 0.0f);
    const float r = g.radius_at(g.loops - 1);
    for (int k = 0; k <= g.slices; ++k) g.vertex(q, q.outside() ? g.slices - k : k, r);
    glEnd();
  }
  for (int j = 0; j < rings; ++j) {
    const float low = g.radius_at(j), high = g.radius_at(j + 1);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= g.slices; ++i) {
      g.vertex(q, i, q.outside() ? low : high);
      g.vertex(q, i, q.outside() ? high : low);
    }
    glEnd();
  }
}

void draw_disk_ring(const GLUquadric& q, const DiskGeometry& g, float radius) {
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i <= g.slices; ++i) g.vertex(q, i, radius);
  glEnd();
}

void draw_disk_spoke(const GLUquadric& q, const DiskGeometry& g, int i) {
  glBegin(GL_LINE_STRIP);
  for (int j = 0; j <= g.loops; ++j) g.vertex(q, i, g.radius_at(j));
  glEnd();
}

void draw_disk(const GLUquadric& q, const DiskGeometry& g, double inner, double sweep) {
  // A partial disk has one more spoke than slices: both ends are drawn.
  const int spokes = sweep == 360.0 ? g.slices : g.slices + 1;
  switch (q.draw_style) {
    case GLU_FILL:
      return draw_disk_fill(q, g, inner != 0.0);
    case GLU_POINT:
      glBegin(GL_POINTS);
      for (int i = 0; i < spokes; ++i)
        for (int j = 0; j <= g.loops; ++j) g.vertex(q, i, g.radius_at(j));
      glEnd();
      return;
    case GLU_LINE:
      if (inner == g.outer) {
        // A ring of zero width: one circle (GLU's texture coordinates for it
        // are those of the unit-radius mapping).
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i <= g.slices; ++i) {
          texcoord(q, g.position.sin[i] / 2 + 0.5f, g.position.cos[i] / 2 + 0.5f);
          glVertex3f(static_cast<float>(inner * g.position.sin[i]),
                     static_cast<float>(inner * g.position.cos[i]), 0.0f);
        }
        glEnd();
        return;
      }
      for (int j = 0; j <= g.loops; ++j) draw_disk_ring(q, g, g.radius_at(j));
      for (int i = 0; i < spokes; ++i) draw_disk_spoke(q, g, i);
      return;
    case GLU_SILHOUETTE:
      if (sweep < 360.0) {
        draw_disk_spoke(q, g, 0);
        draw_disk_spoke(q, g, g.slices);
      }
      draw_disk_ring(q, g, g.radius_at(0));
      if (inner != g.outer) draw_disk_ring(q, g, g.radius_at(g.loops));
      return;
    default:
      return;
  }
}

}  // namespace
}  // namespace candela::gl::glu

using namespace candela::gl::glu;

extern "C" {

GLAPI GLUquadric* GLAPIENTRY gluNewQuadric(void) {
  return new (std::nothrow) GLUquadric;
}

GLAPI void GLAPIENTRY gluDeleteQuadric(GLUquadric* quad) {
  delete quad;
}

GLAPI void GLAPIENTRY gluQuadricCallback(GLUquadric* quad, GLenum which, _GLUfuncptr callback) {
  if (!quad) return;
  if (which != GLU_ERROR) return quad->report(GLU_INVALID_ENUM);
  // GLU_ERROR callbacks take the error code; GLU's prototype erases the type.
  quad->error_callback = reinterpret_cast<void(GLAPIENTRY*)(GLenum)>(callback);
}

GLAPI void GLAPIENTRY gluQuadricNormals(GLUquadric* quad, GLenum normal) {
  if (!quad) return;
  if (normal != GLU_SMOOTH && normal != GLU_FLAT && normal != GLU_NONE)
    return quad->report(GLU_INVALID_ENUM);
  quad->normals = normal;
}

GLAPI void GLAPIENTRY gluQuadricTexture(GLUquadric* quad, GLboolean texture) {
  if (quad) quad->texture_coords = texture != GL_FALSE;
}

GLAPI void GLAPIENTRY gluQuadricOrientation(GLUquadric* quad, GLenum orientation) {
  if (!quad) return;
  if (orientation != GLU_OUTSIDE && orientation != GLU_INSIDE)
    return quad->report(GLU_INVALID_ENUM);
  quad->orientation = orientation;
}

GLAPI void GLAPIENTRY gluQuadricDrawStyle(GLUquadric* quad, GLenum draw) {
  if (!quad) return;
  if (draw != GLU_POINT && draw != GLU_LINE && draw != GLU_FILL && draw != GLU_SILHOUETTE)
    return quad->report(GLU_INVALID_ENUM);
  quad->draw_style = draw;
}

GLAPI void GLAPIENTRY gluCylinder(GLUquadric* quad, GLdouble base, GLdouble top, GLdouble height,
                                  GLint slices, GLint stacks) {
  if (!quad) return;
  slices = std::min(slices, kMaxDivisions);
  // `!(x >= 0)` also refuses NaN.
  if (slices < 2 || stacks < 1 || !(base >= 0.0) || !(top >= 0.0) || !(height >= 0.0))
    return quad->report(GLU_INVALID_VALUE);
  const float delta = static_cast<float>(base - top);
  const float side_length = static_cast<float>(std::sqrt(delta * delta + height * height));
  if (side_length == 0.0f || !std::isfinite(side_length)) return quad->report(GLU_INVALID_VALUE);
  CylinderGeometry g{slices, stacks, base, height, delta, delta / side_length, {}, {}, {}};
  const double xy_ratio = static_cast<float>(height / side_length);
  const double sign = quad->outside() ? 1.0 : -1.0;
  g.position = make_angle_table(slices, [&](int i) { return 2 * kPi * i / slices; });
  g.smooth = make_angle_table(
      slices, [&](int i) { return 2 * kPi * i / slices; }, sign * xy_ratio);
  g.flat = make_angle_table(
      slices, [&](int i) { return 2 * kPi * (i - 0.5) / slices; }, sign * xy_ratio);
  close_turn(g.position, slices);
  close_turn(g.smooth, slices);
  close_turn(g.flat, slices);
  draw_cylinder(*quad, g);
}

GLAPI void GLAPIENTRY gluPartialDisk(GLUquadric* quad, GLdouble inner, GLdouble outer, GLint slices,
                                     GLint loops, GLdouble start, GLdouble sweep) {
  if (!quad) return;
  slices = std::min(slices, kMaxDivisions);
  if (slices < 2 || loops < 1 || !(outer > 0.0) || !(inner >= 0.0) || inner > outer ||
      !std::isfinite(outer))
    return quad->report(GLU_INVALID_VALUE);
  if (!std::isfinite(start) || std::isnan(sweep)) return quad->report(GLU_INVALID_VALUE);
  // GLU's clamping: beyond a full turn either way is a full turn; a
  // negative sweep runs the same arc from its other end.
  if (sweep < -360.0 || sweep > 360.0) sweep = 360.0;
  if (sweep < 0.0) {
    start += sweep;
    sweep = -sweep;
  }
  DiskGeometry g{slices, loops, outer, static_cast<float>(outer - inner), {}};
  const float offset = static_cast<float>(start / 180.0 * kPi);
  const double arc = kPi * sweep / 180.0;
  g.position = make_angle_table(slices, [&](int i) { return offset + arc * i / slices; });
  if (sweep == 360.0) close_turn(g.position, slices);
  if (quad->normals != GLU_NONE) glNormal3f(0.0f, 0.0f, quad->outside() ? 1.0f : -1.0f);
  draw_disk(*quad, g, inner, sweep);
}

GLAPI void GLAPIENTRY gluDisk(GLUquadric* quad, GLdouble inner, GLdouble outer, GLint slices,
                              GLint loops) {
  gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0);
}

}  // extern "C"
