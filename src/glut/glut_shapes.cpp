// GLUT's geometric objects (GLUT 3 specification §11, freeglut's extras):
// spheres, cones, cylinders, tori, cubes, the Platonic solids, the rhombic
// dodecahedron and the Sierpinski sponge, drawn in immediate mode so they
// compile into display lists. The conventions are freeglut's: every object
// is centred on the origin with its axis along z (the cone and cylinder
// stand on z = 0), solids are counter-clockwise seen from outside with unit
// outward normals (vertex normals on curved surfaces, face normals on
// polyhedra), and wire versions draw the same mesh's edges. The teapot is
// in glut_teapot.cpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "glut/glut_state.hpp"

namespace candela::glut {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct P3 {
  double x, y, z;
};
P3 operator-(P3 a, P3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
P3 operator+(P3 a, P3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
P3 operator*(double s, P3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
double dot(P3 a, P3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
P3 cross(P3 a, P3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
P3 unit(P3 a) {
  const double length = std::sqrt(dot(a, a));
  return length > 0 ? (1.0 / length) * a : a;
}
void normal(P3 n) {
  glNormal3d(n.x, n.y, n.z);
}
void vertex(P3 p) {
  glVertex3d(p.x, p.y, p.z);
}

// ---- Polyhedra ----------------------------------------------------------

// A convex polyhedron given by its vertices and one outward direction per
// face: a face is the vertices furthest along its direction, ordered
// counter-clockwise around it.
struct Polyhedron {
  std::vector<P3> vertices;
  std::vector<P3> face_directions;
};

std::vector<P3> face_of(const Polyhedron& solid, P3 direction) {
  double best = -1e300;
  for (P3 v : solid.vertices) best = std::max(best, dot(v, direction));
  std::vector<P3> face;
  for (P3 v : solid.vertices)
    if (dot(v, direction) > best - 1e-6 * std::fabs(best) - 1e-9) face.push_back(v);
  P3 centre{0, 0, 0};
  for (P3 v : face) centre = centre + v;
  centre = (1.0 / static_cast<double>(face.size())) * centre;
  const P3 u = unit(face.front() - centre), w = cross(unit(direction), u);
  std::sort(face.begin(), face.end(), [&](P3 a, P3 b) {
    return std::atan2(dot(a - centre, w), dot(a - centre, u)) <
           std::atan2(dot(b - centre, w), dot(b - centre, u));
  });
  return face;
}

void draw_polyhedron(const Polyhedron& solid, bool wire, double scale = 1.0,
                     P3 offset = {0, 0, 0}) {
  for (P3 direction : solid.face_directions) {
    const std::vector<P3> face = face_of(solid, direction);
    normal(unit(direction));
    glBegin(wire ? GL_LINE_LOOP : GL_POLYGON);
    for (P3 v : face) vertex(offset + scale * v);
    glEnd();
  }
}

Polyhedron cube(double half) {
  Polyhedron c;
  for (int i = 0; i < 8; ++i)
    c.vertices.push_back({i & 1 ? half : -half, i & 2 ? half : -half, i & 4 ? half : -half});
  c.face_directions = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  return c;
}

// Radius 1, a vertex on +z (freeglut's orientation).
Polyhedron tetrahedron() {
  const double a = std::sqrt(8.0) / 3.0, b = std::sqrt(2.0) / 3.0, c = std::sqrt(6.0) / 3.0;
  Polyhedron t{{{0, 0, 1}, {a, 0, -1.0 / 3}, {-b, c, -1.0 / 3}, {-b, -c, -1.0 / 3}}, {}};
  for (P3 v : t.vertices) t.face_directions.push_back(-1.0 * v);  // opposite each vertex
  return t;
}

Polyhedron octahedron() {
  Polyhedron o{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}, {}};
  for (int i = 0; i < 8; ++i)
    o.face_directions.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  return o;
}

// The twelve directions (0, ±1, ±φ) and their cyclic permutations: the
// icosahedron's vertices, the dodecahedron's face normals.
std::vector<P3> icosahedral_directions() {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<P3> d;
  for (int i = 0; i < 4; ++i) {
    const double s = i & 1 ? -1.0 : 1.0, t = i & 2 ? -phi : phi;
    d.push_back({0, s, t});
    d.push_back({s, t, 0});
    d.push_back({t, 0, s});
  }
  return d;
}

// The twenty directions (±1, ±1, ±1), (±1/φ, 0, ±φ) and its cyclic
// permutations: the dodecahedron's vertices, and the icosahedron's face
// normals (the centres of the faces of the icosahedron above; the other
// cyclic family would be a dodecahedron turned against it).
std::vector<P3> dodecahedral_directions() {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0, inverse = 1.0 / phi;
  std::vector<P3> d;
  d.reserve(20);
  for (int i = 0; i < 8; ++i)
    d.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  for (int i = 0; i < 4; ++i) {
    const double s = i & 1 ? -inverse : inverse, t = i & 2 ? -phi : phi;
    d.push_back({s, 0, t});
    d.push_back({0, t, s});
    d.push_back({t, s, 0});
  }
  return d;
}

Polyhedron icosahedron() {  // radius 1
  Polyhedron p{{}, dodecahedral_directions()};
  for (P3 v : icosahedral_directions()) p.vertices.push_back(unit(v));
  return p;
}

Polyhedron dodecahedron() {  // freeglut's size: radius √3
  return {dodecahedral_directions(), icosahedral_directions()};
}

Polyhedron rhombic_dodecahedron() {  // radius 1 at the 4-valent vertices
  Polyhedron r{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}, {}};
  for (int i = 0; i < 8; ++i)
    r.vertices.push_back({i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5});
  for (int i = 0; i < 4; ++i) {
    const double s = i & 1 ? -1.0 : 1.0, t = i & 2 ? -1.0 : 1.0;
    r.face_directions.push_back({s, t, 0});
    r.face_directions.push_back({0, s, t});
    r.face_directions.push_back({s, 0, t});
  }
  return r;
}

// Four half-size copies at the corners of the tetrahedron, recursively.
void draw_sponge(int levels, P3 offset, double scale, bool wire) {
  static const Polyhedron kTetrahedron = tetrahedron();
  if (levels <= 0) return draw_polyhedron(kTetrahedron, wire, scale, offset);
  for (P3 corner : kTetrahedron.vertices)
    draw_sponge(levels - 1, offset + (scale / 2) * corner, scale / 2, wire);
}

// ---- Surfaces of revolution ---------------------------------------------

// cos and sin of `count` + 1 equal steps around the circle (or half of it),
// the last equal to the first for a full circle.
struct Circle {
  std::vector<double> cos, sin;
};
Circle circle(int count, double turn) {
  Circle c;
  for (int i = 0; i <= count; ++i) {
    const double angle = turn * i / count;
    c.cos.push_back(i == count && turn == 2 * kPi ? 1.0 : std::cos(angle));
    c.sin.push_back(i == count && turn == 2 * kPi ? 0.0 : std::sin(angle));
  }
  return c;
}

// A sphere of `slices` around z and `stacks` from +z to −z; rings as quad
// strips (the pole rows degenerate to triangles).
void draw_sphere(double radius, int slices, int stacks, bool wire) {
  if (slices < 1 || stacks < 1) return;
  const Circle around = circle(slices, 2 * kPi), down = circle(stacks, kPi);
  auto point = [&](int i, int j) {
    return P3{around.cos[i] * down.sin[j], around.sin[i] * down.sin[j], down.cos[j]};
  };
  auto emit = [&](int i, int j) {
    const P3 n = point(i, j);
    normal(n);
    vertex(radius * n);
  };
  if (wire) {
    for (int j = 1; j < stacks; ++j) {
      glBegin(GL_LINE_LOOP);
      for (int i = 0; i < slices; ++i) emit(i, j);
      glEnd();
    }
    for (int i = 0; i < slices; ++i) {
      glBegin(GL_LINE_STRIP);
      for (int j = 0; j <= stacks; ++j) emit(i, j);
      glEnd();
    }
    return;
  }
  for (int j = 0; j < stacks; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= slices; ++i) emit(i, j), emit(i, j + 1);
    glEnd();
  }
}

// A surface of revolution around z through `rings` + 1 profile points
// (radius, z) with profile normals (nr, nz), drawn as quad strips.
struct ProfilePoint {
  double radius, z, normal_r, normal_z;
};

void draw_revolution(const std::vector<ProfilePoint>& profile, int slices, bool wire) {
  const Circle around = circle(slices, 2 * kPi);
  auto emit = [&](const ProfilePoint& p, int i) {
    normal({around.cos[i] * p.normal_r, around.sin[i] * p.normal_r, p.normal_z});
    vertex({around.cos[i] * p.radius, around.sin[i] * p.radius, p.z});
  };
  if (wire) {
    for (const ProfilePoint& p : profile) {
      glBegin(GL_LINE_LOOP);
      for (int i = 0; i < slices; ++i) emit(p, i);
      glEnd();
    }
    for (int i = 0; i < slices; ++i) {
      glBegin(GL_LINE_STRIP);
      for (const ProfilePoint& p : profile) emit(p, i);
      glEnd();
    }
    return;
  }
  // Counter-clockwise from outside: the upper profile point first.
  for (size_t k = 0; k + 1 < profile.size(); ++k) {
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= slices; ++i) emit(profile[k + 1], i), emit(profile[k], i);
    glEnd();
  }
}

// A flat cap at height z facing +z (up) or −z, as a fan around the axis.
void draw_cap(double radius, double z, int slices, bool up, bool wire) {
  if (wire) return;  // the wire side already draws the rim
  const Circle around = circle(slices, 2 * kPi);
  normal({0, 0, up ? 1.0 : -1.0});
  glBegin(GL_TRIANGLE_FAN);
  vertex({0, 0, z});
  for (int k = 0; k <= slices; ++k) {
    const int i = up ? k : slices - k;
    vertex({around.cos[i] * radius, around.sin[i] * radius, z});
  }
  glEnd();
}

void draw_cone(double base, double height, int slices, int stacks, bool wire) {
  if (slices < 1 || stacks < 1) return;
  const double side = std::sqrt(base * base + height * height);
  const double nr = side > 0 ? height / side : 0, nz = side > 0 ? base / side : 1;
  std::vector<ProfilePoint> profile;
  for (int j = 0; j <= stacks; ++j) {
    const double t = static_cast<double>(j) / stacks;
    profile.push_back({base * (1 - t), height * t, nr, nz});
  }
  draw_revolution(profile, slices, wire);
  draw_cap(base, 0.0, slices, false, wire);
}

void draw_cylinder(double radius, double height, int slices, int stacks, bool wire) {
  if (slices < 1 || stacks < 1) return;
  std::vector<ProfilePoint> profile;
  for (int j = 0; j <= stacks; ++j) profile.push_back({radius, height * j / stacks, 1.0, 0.0});
  draw_revolution(profile, slices, wire);
  draw_cap(radius, 0.0, slices, false, wire);
  draw_cap(radius, height, slices, true, wire);
}

// A torus around z: the tube (radius `inner`) swept along a circle of
// radius `outer`; `sides` around the tube, `rings` around the axis.
void draw_torus(double inner, double outer, int sides, int rings, bool wire) {
  if (sides < 1 || rings < 1) return;
  const Circle tube = circle(sides, 2 * kPi), ring = circle(rings, 2 * kPi);
  auto emit = [&](int s, int r) {
    const P3 n{ring.cos[r] * tube.cos[s], ring.sin[r] * tube.cos[s], tube.sin[s]};
    normal(n);
    const double d = outer + inner * tube.cos[s];
    vertex({ring.cos[r] * d, ring.sin[r] * d, inner * tube.sin[s]});
  };
  if (wire) {
    for (int r = 0; r < rings; ++r) {
      glBegin(GL_LINE_LOOP);
      for (int s = 0; s < sides; ++s) emit(s, r);
      glEnd();
    }
    for (int s = 0; s < sides; ++s) {
      glBegin(GL_LINE_LOOP);
      for (int r = 0; r < rings; ++r) emit(s, r);
      glEnd();
    }
    return;
  }
  for (int s = 0; s < sides; ++s) {
    glBegin(GL_QUAD_STRIP);
    for (int r = 0; r <= rings; ++r) emit(s + 1, r), emit(s, r);
    glEnd();
  }
}

}  // namespace
}  // namespace candela::glut

using namespace candela::glut;

extern "C" {

void glutSolidSphere(double radius, GLint slices, GLint stacks) {
  draw_sphere(radius, slices, stacks, false);
}
void glutWireSphere(double radius, GLint slices, GLint stacks) {
  draw_sphere(radius, slices, stacks, true);
}
void glutSolidCone(double base, double height, GLint slices, GLint stacks) {
  draw_cone(base, height, slices, stacks, false);
}
void glutWireCone(double base, double height, GLint slices, GLint stacks) {
  draw_cone(base, height, slices, stacks, true);
}
void glutSolidCylinder(double radius, double height, GLint slices, GLint stacks) {
  draw_cylinder(radius, height, slices, stacks, false);
}
void glutWireCylinder(double radius, double height, GLint slices, GLint stacks) {
  draw_cylinder(radius, height, slices, stacks, true);
}
void glutSolidTorus(double inner, double outer, GLint sides, GLint rings) {
  draw_torus(inner, outer, sides, rings, false);
}
void glutWireTorus(double inner, double outer, GLint sides, GLint rings) {
  draw_torus(inner, outer, sides, rings, true);
}
void glutSolidCube(double size) {
  draw_polyhedron(cube(size / 2), false);
}
void glutWireCube(double size) {
  draw_polyhedron(cube(size / 2), true);
}
void glutSolidTetrahedron(void) {
  draw_polyhedron(tetrahedron(), false);
}
void glutWireTetrahedron(void) {
  draw_polyhedron(tetrahedron(), true);
}
void glutSolidOctahedron(void) {
  draw_polyhedron(octahedron(), false);
}
void glutWireOctahedron(void) {
  draw_polyhedron(octahedron(), true);
}
void glutSolidIcosahedron(void) {
  draw_polyhedron(icosahedron(), false);
}
void glutWireIcosahedron(void) {
  draw_polyhedron(icosahedron(), true);
}
void glutSolidDodecahedron(void) {
  draw_polyhedron(dodecahedron(), false);
}
void glutWireDodecahedron(void) {
  draw_polyhedron(dodecahedron(), true);
}
void glutSolidRhombicDodecahedron(void) {
  draw_polyhedron(rhombic_dodecahedron(), false);
}
void glutWireRhombicDodecahedron(void) {
  draw_polyhedron(rhombic_dodecahedron(), true);
}
void glutSolidSierpinskiSponge(int levels, double offset[3], double scale) {
  if (offset) draw_sponge(levels, {offset[0], offset[1], offset[2]}, scale, false);
}
void glutWireSierpinskiSponge(int levels, double offset[3], double scale) {
  if (offset) draw_sponge(levels, {offset[0], offset[1], offset[2]}, scale, true);
}

}  // extern "C"
