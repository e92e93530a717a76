#include "render/raster_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/progress.hpp"
#include "core/transform.hpp"
#include "geom/sphere.hpp"
#include "pipeline/pipeline.hpp"
#include "render/scene_lights.hpp"
#include "scene/tessellate.hpp"
#include "shade/lighting.hpp"

namespace candela::render {
namespace {

Vec4 opaque(Vec3 color) {
  return {color, 1.0f};
}

}  // namespace

void clip_distances(const scene::Scene& scene, const scene::Bounds& bounds, const Mat4& view,
                    float& near, float& far) {
  near = scene.camera.near, far = scene.camera.far;
  if (near > 0.0f && far > 0.0f) return;
  float nearest = 1e30f, farthest = 0.0f;
  if (!bounds.empty())
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 p{corner & 1 ? bounds.max.x : bounds.min.x,
                   corner & 2 ? bounds.max.y : bounds.min.y,
                   corner & 4 ? bounds.max.z : bounds.min.z};
      const float depth = -transform_point(view, p).z;
      nearest = std::min(nearest, depth), farthest = std::max(farthest, depth);
    }
  if (far <= 0.0f) far = farthest > 0.0f ? farthest * 1.01f + 1e-3f : 100.0f;
  // A 24-bit depth buffer resolves far / near up to about 1e4 comfortably.
  if (near <= 0.0f) near = std::max(nearest * 0.99f, far * 1e-4f);
  if (near >= far) near = far * 1e-4f;
}

namespace {

shade::LightingParameters lighting_parameters(const scene::Scene& scene, const Mat4& view,
                                              RasterResult& result) {
  shade::LightingParameters parameters;
  const size_t count = std::min(scene.lights.size(), static_cast<size_t>(shade::kMaxLights));
  for (size_t i = 0; i < static_cast<size_t>(shade::kMaxLights); ++i)
    parameters.lights[i] = i < count ? eye_space_light(scene.lights[i], view) : shade::Light{};
  if (scene.lights.size() > count)
    result.warnings.push_back("the rasterizer uses the first " + std::to_string(count) + " of " +
                              std::to_string(scene.lights.size()) + " lights (GL_MAX_LIGHTS)");
  result.lights_used = static_cast<int>(count);
  parameters.model.ambient = opaque(scene.ambient);
  parameters.model.local_viewer = true;
  parameters.model.two_sided = true;
  return parameters;
}

std::vector<pipeline::VertexInput> triangle_vertices(const geom::Mesh& mesh, Vec4 color) {
  std::vector<pipeline::VertexInput> vertices;
  vertices.reserve(mesh.triangles.size() * 3);
  for (const geom::Triangle& triangle : mesh.triangles)
    for (uint32_t index : triangle) {
      pipeline::VertexInput v;
      v.position = {mesh.positions[index], 1.0f};
      v.normal = mesh.normals[index];
      v.color = color;
      vertices.push_back(v);
    }
  return vertices;
}

pipeline::ShadeModel shade_model(Shading shading) {
  switch (shading) {
    case Shading::kFlat:
      return pipeline::ShadeModel::kFlat;
    case Shading::kPhong:
      return pipeline::ShadeModel::kPhong;
    case Shading::kGouraud:
      break;
  }
  return pipeline::ShadeModel::kSmooth;
}

// Every object as a mesh in object space (face normals for flat shading),
// and the world-space bounds of them all.
std::vector<geom::Mesh> tessellate_objects(const scene::Scene& scene, Shading shading,
                                           scene::Bounds& bounds) {
  std::vector<geom::Mesh> meshes;
  for (const scene::Object& object : scene.objects) {
    geom::Mesh mesh = scene::tessellate(object.shape);
    if (shading == Shading::kFlat) mesh = geom::with_face_normals(mesh);
    bounds.add(scene::transformed_bounds(mesh, object.transform));
    meshes.push_back(std::move(mesh));
  }
  return meshes;
}

// `image` as the pipeline's colour target (float RGBA, row 0 at the top),
// with a 24-bit depth buffer.
pipeline::Framebuffer float_framebuffer(ImageRgbaF& image) {
  pipeline::Framebuffer framebuffer;
  framebuffer.color = {
      image.data(), image.width(), image.height(), 0, false, pipeline::ColorFormat::kRgbaFloat};
  framebuffer.depth.width = image.width();
  framebuffer.depth.height = image.height();
  framebuffer.depth.bits = 24;
  framebuffer.depth.values.assign(image.size(), (1u << 24) - 1u);
  return framebuffer;
}

// The mean of each factor × factor block.
ImageRgbaF downsample(const ImageRgbaF& image, int factor) {
  ImageRgbaF out(image.width() / factor, image.height() / factor);
  const float weight = 1.0f / static_cast<float>(factor * factor);
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) {
      Vec4 sum{};
      for (int j = 0; j < factor; ++j)
        for (int i = 0; i < factor; ++i) sum += image.at(x * factor + i, y * factor + j);
      out.at(x, y) = sum * weight;
    }
  return out;
}

}  // namespace

Mat4 view_matrix(const scene::Camera& camera) {
  return look_at(camera.eye, camera.target, camera.up);
}

Mat4 projection_matrix(const scene::Camera& camera, Vec2i size, float near, float far) {
  if (camera.projection == scene::Projection::kOrthographic)
    return ortho(camera.left, camera.right, camera.bottom, camera.top, near, far);
  return perspective(camera.fov_y, static_cast<float>(size.x) / static_cast<float>(size.y), near,
                     far);
}

const char* shading_name(Shading shading) {
  switch (shading) {
    case Shading::kFlat:
      return "flat";
    case Shading::kPhong:
      return "phong";
    case Shading::kGouraud:
      break;
  }
  return "gouraud";
}

std::vector<Vec2> jitter_offsets(int samples, uint32_t seed) {
  if (samples <= 1) return {Vec2{0, 0}};
  const int grid = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(samples))));
  std::vector<int> cells(static_cast<size_t>(grid * grid));
  for (size_t i = 0; i < cells.size(); ++i) cells[i] = static_cast<int>(i);
  std::mt19937 random(seed);
  std::shuffle(cells.begin(), cells.end(), random);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<Vec2> offsets;
  for (int k = 0; k < samples; ++k) {
    const int cell = cells[static_cast<size_t>(k)];
    const int column = cell % grid, row = cell / grid;
    const float x = (static_cast<float>(column) + unit(random)) / static_cast<float>(grid);
    const float y = (static_cast<float>(row) + unit(random)) / static_cast<float>(grid);
    offsets.push_back({x - 0.5f, y - 0.5f});
  }
  return offsets;
}

namespace {

// What every sampling pass draws: the objects' vertices and materials and
// the draw state they share.
struct PreparedScene {
  std::vector<std::vector<pipeline::VertexInput>> vertices;  // per object
  std::vector<shade::PreparedLighting> lighting;             // per object
  std::vector<Mat4> modelviews;                              // per object
  pipeline::DrawState state;
  Vec4 background;
};

// One render of the prepared scene into `image`, the projection shifted by
// `offset` pixels (x right, y up).
void render_pass(const PreparedScene& prepared, Vec2 offset, ImageRgbaF& image,
                 pipeline::Pipeline& pipeline, Progress& progress) {
  pipeline::Framebuffer framebuffer = float_framebuffer(image);
  pipeline::ClearRequest clear;
  clear.color = clear.depth = true;
  clear.color_value = prepared.background;
  clear.rect = framebuffer.bounds();
  pipeline.clear(clear, framebuffer);
  pipeline::DrawState state = prepared.state;
  // NDC spans 2 over the viewport: a pixel is 2/W wide.
  state.projection = translate({2.0f * offset.x / static_cast<float>(image.width()),
                                2.0f * offset.y / static_cast<float>(image.height()), 0.0f}) *
                     state.projection;
  for (size_t i = 0; i < prepared.vertices.size(); ++i) {
    state.lighting.prepared = prepared.lighting[i];
    state.modelview = prepared.modelviews[i];
    pipeline.draw(state, pipeline::Primitive::kTriangles, prepared.vertices[i], framebuffer);
    progress.advance(static_cast<int64_t>(prepared.vertices[i].size() / 3));
  }
  pipeline.finish();
}

}  // namespace

RasterResult render_raster(const scene::Scene& scene, const RasterOptions& options) {
  RasterResult result;
  const Vec2i output_size = options.size.x > 0 ? options.size : scene.camera.size;
  const int factor = std::max(1, options.supersampling);
  const Vec2i size{output_size.x * factor, output_size.y * factor};
  scene::Bounds bounds;
  const std::vector<geom::Mesh> meshes = tessellate_objects(scene, options.shading, bounds);
  const Mat4 view = view_matrix(scene.camera);
  float near = 0.0f, far = 0.0f;
  clip_distances(scene, bounds, view, near, far);

  PreparedScene prepared;
  prepared.background = {min(max(scene.background, Vec3{}), Vec3{1, 1, 1}), 1.0f};
  pipeline::DrawState& state = prepared.state;
  state.projection = projection_matrix(scene.camera, size, near, far);
  state.viewport = {0, 0, size.x, size.y, 0.0, 1.0};
  state.shade_model = shade_model(options.shading);
  state.depth_test_enabled = true;
  state.lighting.enabled = true;
  state.lighting.normalize = true;
  shade::LightingParameters parameters = lighting_parameters(scene, view, result);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const scene::Material& material = scene.materials[scene.objects[i].material];
    parameters.front = parameters.back = material.phong;
    prepared.lighting.push_back(shade::prepare_lighting(parameters));
    prepared.modelviews.push_back(view * scene.objects[i].transform);
    prepared.vertices.push_back(triangle_vertices(meshes[i], material.phong.diffuse));
    result.triangles += meshes[i].triangles.size();
  }

  const std::vector<Vec2> offsets = jitter_offsets(options.samples, options.seed);
  const bool show_progress = options.progress && Progress::stderr_is_terminal();
  Progress progress("raster", static_cast<int64_t>(result.triangles * offsets.size()) + 1,
                    show_progress);
  pipeline::Pipeline pipeline(options.thread_count);
  // Batched draws rasterize at finish(); for a bar that follows the work,
  // each draw is rasterized as it is submitted (the image is the same).
  if (show_progress) pipeline.set_batching(false);
  result.image = ImageRgbaF(size.x, size.y);
  if (offsets.size() == 1) {
    render_pass(prepared, offsets[0], result.image, pipeline, progress);
  } else {
    // The accumulation buffer: the mean of the passes, summed in float.
    ImageRgbaF pass(size.x, size.y);
    std::vector<Vec4> sum(result.image.size(), Vec4{0, 0, 0, 0});
    for (const Vec2 offset : offsets) {
      render_pass(prepared, offset, pass, pipeline, progress);
      for (size_t i = 0; i < sum.size(); ++i) sum[i] = sum[i] + pass.data()[i];
    }
    const float weight = 1.0f / static_cast<float>(offsets.size());
    for (size_t i = 0; i < sum.size(); ++i) result.image.data()[i] = sum[i] * weight;
  }
  progress.advance();
  progress.finish();
  for (size_t i = 0; i < result.image.size(); ++i) result.image.data()[i].w = 1.0f;
  if (factor > 1) result.image = downsample(result.image, factor);
  return result;
}

}  // namespace candela::render
