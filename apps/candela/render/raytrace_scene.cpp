#include "render/raytrace_scene.hpp"

#include <map>

#include "core/transform.hpp"
#include "render/raster_renderer.hpp"
#include "render/scene_lights.hpp"
#include "scene/tessellate.hpp"

namespace candela::render {
namespace {

gi::WorldLight world_light(const scene::Light& light, const Mat4& view) {
  gi::WorldLight out;
  out.gl = eye_space_light(light, view);
  switch (light.type) {
    case scene::LightType::kPoint:
      out.kind = gi::LightKind::kPoint;
      break;
    case scene::LightType::kSpot:
      out.kind = gi::LightKind::kSpot;
      break;
    case scene::LightType::kDirectional:
      out.kind = gi::LightKind::kDirectional;
      break;
    case scene::LightType::kArea:
      out.kind = gi::LightKind::kArea;
      out.corner = transform_point(view, light.corner).xyz();
      out.edge_u = (view * Vec4{light.edge_u, 0.0f}).xyz();
      out.edge_v = (view * Vec4{light.edge_v, 0.0f}).xyz();
      out.emission = light.emission;
      break;
  }
  return out;
}

// The area light an object is the emitter of (the reader adds one quad per
// area light, with the light's corner and edges), or −1.
int emitter_of(const scene::Scene& scene, const scene::Object& object) {
  const auto* quad = std::get_if<scene::Quad>(&object.shape);
  if (!quad || !(object.transform == Mat4::identity())) return -1;
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const scene::Light& light = scene.lights[i];
    if (light.type == scene::LightType::kArea && light.corner == quad->corner &&
        light.edge_u == quad->edge_u && light.edge_v == quad->edge_v)
      return static_cast<int>(i);
  }
  return -1;
}

gi::WorldCamera world_camera(const scene::Camera& camera, Vec2i size) {
  gi::WorldCamera out;
  out.orthographic = camera.projection == scene::Projection::kOrthographic;
  out.fov_y = camera.fov_y;
  out.left = camera.left, out.right = camera.right;
  out.bottom = camera.bottom, out.top = camera.top;
  out.size = size.x > 0 && size.y > 0 ? size : camera.size;
  return out;
}

}  // namespace

gi::World ray_tracing_world(const scene::Scene& scene, Vec2i size,
                            std::vector<std::string>* warnings) {
  gi::World world;
  const Mat4 view = view_matrix(scene.camera);
  world.camera = world_camera(scene.camera, size);
  world.background = scene.background;
  world.ambient = scene.ambient;
  for (const scene::Light& light : scene.lights) world.lights.push_back(world_light(light, view));
  if (warnings && scene.lights.size() > static_cast<size_t>(shade::kMaxLights))
    warnings->push_back("the Whitted local term uses the first " +
                        std::to_string(shade::kMaxLights) + " of " +
                        std::to_string(scene.lights.size()) + " lights (GL_MAX_LIGHTS)");
  for (const scene::Material& material : scene.materials)
    world.materials.push_back(
        {material.phong, material.reflectance, material.transmittance, material.ior});
  if (world.materials.empty()) world.materials.push_back({});
  std::map<const geom::Mesh*, uint32_t> shared_meshes;
  for (const scene::Object& object : scene.objects) {
    gi::InstanceInput instance;
    instance.object_to_world = view * object.transform;
    if (const auto* sphere = std::get_if<scene::Sphere>(&object.shape)) {
      instance.kind = gi::GeometryKind::kSpheres;
      instance.geometry = static_cast<uint32_t>(world.geometry.sphere_sets.size());
      world.geometry.sphere_sets.push_back({{Vec4{sphere->center, sphere->radius}}});
    } else {
      const auto* imported = std::get_if<scene::TriangleMesh>(&object.shape);
      const geom::Mesh* key = imported ? imported->mesh.get() : nullptr;
      if (const auto found = shared_meshes.find(key); key && found != shared_meshes.end()) {
        instance.geometry = found->second;
      } else {
        geom::Mesh mesh = scene::tessellate(object.shape);
        instance.geometry = static_cast<uint32_t>(world.geometry.meshes.size());
        world.geometry.meshes.push_back({std::move(mesh.positions), std::move(mesh.triangles)});
        world.mesh_normals.push_back(std::move(mesh.normals));
        if (key) shared_meshes[key] = instance.geometry;
      }
    }
    world.geometry.instances.push_back(instance);
    const size_t material = object.material < scene.materials.size() ? object.material : 0;
    world.objects.push_back({static_cast<uint32_t>(material), emitter_of(scene, object)});
  }
  return world;
}

}  // namespace candela::render
