// The scene every renderer consumes: a camera, the clear colour, OpenGL's
// global ambient, lights, materials and objects with their transforms
// (docs/scene-format.md describes the JSON that scene_reader.hpp turns into
// this value).
//
// Consumes: nothing (plain data, filled in by the reader or by code).
// Produces: the input of the raster renderer (apps/candela/render), and of
//   the ray tracer and radiosity solver to come (issues 7 and 8).
//
// Conventions:
// - World space is right-handed; lights, the camera and object transforms
//   are given in it. Colours are linear RGB, non-negative (radiance may
//   exceed 1 for emitters).
// - Lights and materials use OpenGL 1.x's terms (spec §2.14.1, table 2.11),
//   so the rasterizer hands them to shade/ unchanged; the extra material
//   terms (reflectance, transmittance, ior, reflectivity) are for global
//   illumination.
// - Objects refer to materials by index into `materials` (the reader
//   resolves names and inline materials), always valid.
#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "core/mat.hpp"
#include "core/vec.hpp"
#include "geom/mesh.hpp"
#include "shade/material.hpp"

namespace candela::scene {

enum class Projection { kPerspective, kOrthographic };

struct Camera {
  Vec3 eye{0.0f, 0.0f, 5.0f};
  Vec3 target{0.0f, 0.0f, 0.0f};
  Vec3 up{0.0f, 1.0f, 0.0f};
  Projection projection = Projection::kPerspective;
  float fov_y = 45.0f;  // degrees, vertical, perspective only
  // Orthographic: the view-space box left, right, bottom, top (glOrtho).
  float left = -1.0f, right = 1.0f, bottom = -1.0f, top = 1.0f;
  // Clip distances; 0 = derived from the scene's bounds by the renderer.
  float near = 0.0f, far = 0.0f;
  Vec2i size{512, 512};  // image width, height in pixels
};

enum class LightType { kPoint, kDirectional, kSpot, kArea };

inline constexpr float kNoSpotCutoff = 180.0f;

// OpenGL's light, in world space. An area light (a quad `corner`,
// `edge_u`, `edge_v` emitting `emission`) also appears among the objects
// as an emissive quad; the rasterizer lights with a point light at its
// centre whose diffuse and specular are `emission`.
struct Light {
  LightType type = LightType::kPoint;
  std::string name;
  Vec3 ambient{0.0f, 0.0f, 0.0f};
  Vec3 diffuse{1.0f, 1.0f, 1.0f};
  Vec3 specular{1.0f, 1.0f, 1.0f};
  Vec3 position{0.0f, 0.0f, 0.0f};     // point, spot; area: its centre
  Vec3 direction{0.0f, 0.0f, -1.0f};   // directional: where the light travels
  Vec3 attenuation{1.0f, 0.0f, 0.0f};  // constant, linear, quadratic
  Vec3 spot_direction{0.0f, 0.0f, -1.0f};
  float spot_cutoff = kNoSpotCutoff;              // degrees, [0, 90] or 180
  float spot_exponent = 0.0f;                     // [0, 128]
  Vec3 corner{}, edge_u{}, edge_v{}, emission{};  // area only
};

struct Material {
  std::string name;
  shade::Material phong;                 // ambient, diffuse, specular, emission, shininess
  Vec3 reflectance{0.0f, 0.0f, 0.0f};    // mirror reflection (ray tracer)
  Vec3 transmittance{0.0f, 0.0f, 0.0f};  // refraction (ray tracer)
  float ior = 1.0f;                      // index of refraction
  Vec3 reflectivity{0.0f, 0.0f, 0.0f};   // radiosity ρ; the diffuse colour unless given
};

// Shapes in object space; the object's transform places them.
struct Sphere {
  Vec3 center{};
  float radius = 1.0f;
  int subdivision = 3;  // recursive subdivision level of an icosahedron (rasterizer)
};
struct Box {
  Vec3 min{-0.5f, -0.5f, -0.5f}, max{0.5f, 0.5f, 0.5f};
  int segments = 1;  // each face is a segments × segments grid
};
// A parallelogram; its front face is where edge_u × edge_v points.
struct Quad {
  Vec3 corner{}, edge_u{1.0f, 0.0f, 0.0f}, edge_v{0.0f, 1.0f, 0.0f};
  int segments = 8;  // a grid, so Gouraud shading sees the light's falloff
};
// An "infinite" plane, drawn as a square of side `size` centred on `point`.
struct Plane {
  Vec3 point{}, normal{0.0f, 1.0f, 0.0f};
  float size = 100.0f;
  int segments = 16;
};
struct Disk {
  Vec3 center{}, normal{0.0f, 1.0f, 0.0f};
  float radius = 1.0f;
  int segments = 48;
};
struct Cylinder {
  Vec3 base{}, top{0.0f, 1.0f, 0.0f};
  float radius = 1.0f;
  bool capped = true;
  int segments = 48;
};
// Triangles imported from a file (OBJ group or glTF primitive), object space.
struct TriangleMesh {
  std::shared_ptr<const geom::Mesh> mesh;
  std::string source;  // the file it came from
};

using Shape = std::variant<Sphere, Box, Quad, Plane, Disk, Cylinder, TriangleMesh>;

struct Object {
  std::string name;
  Shape shape;
  Mat4 transform = Mat4::identity();  // object to world
  size_t material = 0;                // index into Scene::materials
};

struct Scene {
  std::string source;       // the file read, for messages
  std::string description;  // free text (cite sources here)
  Camera camera;
  Vec3 background{0.0f, 0.0f, 0.0f};
  Vec3 ambient{0.2f, 0.2f, 0.2f};  // GL_LIGHT_MODEL_AMBIENT
  std::vector<Light> lights;
  std::vector<Material> materials;
  std::vector<Object> objects;
};

// The name of a shape's type as the scene format spells it ("sphere", …).
const char* shape_type_name(const Shape& shape);
const char* light_type_name(LightType type);

// The material OpenGL starts with (ambient 0.2, diffuse 0.8), named "default".
Material default_material();

}  // namespace candela::scene
