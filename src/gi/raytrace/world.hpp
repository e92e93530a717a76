// The world the ray tracers render: geometry for the acceleration structure
// (accel.hpp) with what shading needs per object (normals, material,
// emitter), materials, lights and the camera — all in EYE space, the space
// OpenGL lights in (camera at the origin looking down −z, y up), so the hit
// points and lights go to shade/'s lighting equation exactly as the
// rasterizer's fragments and glLight positions do.
//
// Consumes: nothing (plain data; apps/candela/render/raytrace_scene.cpp
//   fills it from a scene::Scene).
// Produces: the input of the Whitted and path integrators.
//
// Contract: objects[i] describes geometry.instances[i]; mesh_normals[m]
// has one normal per vertex of geometry.meshes[m] (object space; empty:
// face normals); material indices are valid.
#pragma once

#include <cstdint>
#include <vector>

#include "core/mat.hpp"
#include "core/vec.hpp"
#include "gi/raytrace/accel.hpp"
#include "shade/light.hpp"
#include "shade/material.hpp"

namespace candela::gi {

struct SurfaceMaterial {
  shade::Material phong;  // the OpenGL material: local term (Whitted), diffuse/glossy (path)
  Vec3 reflectance{};     // mirror
  Vec3 transmittance{};   // glass
  float ior = 1.0f;
};

enum class LightKind { kPoint, kSpot, kDirectional, kArea };

struct WorldLight {
  LightKind kind = LightKind::kPoint;
  // As glLight would hold it: eye-space position (w = 0: directional),
  // colours, spot and attenuation. An area light: a point light at its centre.
  shade::Light gl;
  Vec3 corner{}, edge_u{}, edge_v{};  // area: the emitting parallelogram, eye space
  Vec3 emission{};                    // area: radiance of its front face (edge_u × edge_v side)
};

struct WorldObject {
  uint32_t material = 0;
  int area_light = -1;  // the WorldLight this object is the emitter of, or −1
};

struct WorldCamera {
  bool orthographic = false;
  float fov_y = 45.0f;  // degrees
  float left = -1.0f, right = 1.0f, bottom = -1.0f, top = 1.0f;
  Vec2i size{64, 64};
};

struct World {
  AccelInput geometry;  // instances' object_to_world is object-to-EYE
  std::vector<std::vector<Vec3>> mesh_normals;
  std::vector<WorldObject> objects;
  std::vector<SurfaceMaterial> materials;
  std::vector<WorldLight> lights;
  Vec3 background{};               // miss colour; the path tracer's uniform environment radiance
  Vec3 ambient{0.2f, 0.2f, 0.2f};  // GL_LIGHT_MODEL_AMBIENT
  WorldCamera camera;
};

}  // namespace candela::gi
