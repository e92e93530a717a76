#include "gi/radiosity/mesh.hpp"

#include <algorithm>
#include <cmath>

#include "gi/raytrace/ray.hpp"

namespace candela::gi::radiosity {
namespace {

// Normals within about 25° weld into one vertex (cos 25° ≈ 0.9).
constexpr float kWeldCosine = 0.9f;

struct TriangleGeometry {
  Vec3 centre, normal;
  float area;
};

TriangleGeometry geometry_of(Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 n = cross(b - a, c - a);
  const float twice_area = length(n);
  return {(a + b + c) / 3.0f, twice_area > 0.0f ? n / twice_area : Vec3{0, 0, 1},
          0.5f * twice_area};
}

float longest_edge(Vec3 a, Vec3 b, Vec3 c) {
  return std::max({length(b - a), length(c - b), length(a - c)});
}

uint32_t add_element(RadiosityMesh& mesh, std::array<uint32_t, 3> vertices, uint32_t patch,
                     int level, Vec3 radiosity) {
  Element element;
  element.vertices = vertices;
  element.patch = patch;
  const TriangleGeometry g =
      geometry_of(mesh.vertices[vertices[0]].position, mesh.vertices[vertices[1]].position,
                  mesh.vertices[vertices[2]].position);
  element.centre = g.centre, element.normal = g.normal, element.area = g.area;
  element.level = level;
  element.radiosity = radiosity;
  mesh.elements.push_back(element);
  return static_cast<uint32_t>(mesh.elements.size() - 1);
}

// A patch and its elements: the patch split uniformly into `levels` levels
// of four-way midpoint subdivision.
void add_patch(RadiosityMesh& mesh, std::array<uint32_t, 3> vertices, uint32_t material,
               int levels) {
  Patch patch;
  patch.vertices = vertices;
  const TriangleGeometry g =
      geometry_of(mesh.vertices[vertices[0]].position, mesh.vertices[vertices[1]].position,
                  mesh.vertices[vertices[2]].position);
  patch.centre = g.centre, patch.normal = g.normal, patch.area = g.area;
  patch.material = material;
  patch.emission = mesh.materials[material].emission;
  patch.reflectivity = mesh.materials[material].reflectivity;
  patch.radiosity = patch.emission;
  patch.unshot = patch.emission;
  const auto index = static_cast<uint32_t>(mesh.patches.size());
  mesh.patches.push_back(patch);
  std::vector<uint32_t> current{add_element(mesh, vertices, index, 0, patch.emission)};
  for (int level = 0; level < levels; ++level) {
    std::vector<uint32_t> next;
    for (uint32_t e : current) {
      split_element(mesh, e);
      for (uint32_t child : mesh.elements[e].children) next.push_back(child);
    }
    current = std::move(next);
  }
  // The roots are the elements at the patch's element size; the levels
  // above them are bookkeeping of the build only, dropped from the tree.
  for (uint32_t e : current) mesh.elements[e].level = 0;
  mesh.patches[index].elements = std::move(current);
}

struct Split {
  int n = 1;       // n × n patches
  int levels = 0;  // four-way element splits per patch
};

Split split_of(const InputTriangle& t, float patch_size, float element_size, int max_split) {
  const float longest = longest_edge(t.positions[0], t.positions[1], t.positions[2]);
  Split split;
  const float ratio = longest / patch_size;
  split.n = ratio < static_cast<float>(max_split)
                ? std::clamp(static_cast<int>(std::ceil(ratio)), 1, max_split)
                : max_split;
  const float patch_edge = longest / static_cast<float>(split.n);
  while (split.levels < 6 &&
         patch_edge / static_cast<float>(1 << split.levels) > element_size * 1.001f)
    ++split.levels;
  return split;
}

// Splits one input triangle into n × n patches (barycentric grid).
void mesh_triangle(RadiosityMesh& mesh, const InputTriangle& t, uint32_t material, Split split) {
  const Vec3 a = t.positions[0], b = t.positions[1], c = t.positions[2];
  const int n = split.n, levels = split.levels;
  const auto grid = [&](int i, int j) {
    const float u = static_cast<float>(i) / static_cast<float>(n);
    const float v = static_cast<float>(j) / static_cast<float>(n);
    const float w = 1.0f - u - v;
    const Vec3 p = a * w + b * u + c * v;
    const Vec3 normal = normalize(t.normals[0] * w + t.normals[1] * u + t.normals[2] * v);
    return mesh.welder.weld(mesh.vertices, p, normal);
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i + j < n; ++i) {
      add_patch(mesh, {grid(i, j), grid(i + 1, j), grid(i, j + 1)}, material, levels);
      if (i + j < n - 1)
        add_patch(mesh, {grid(i + 1, j), grid(i + 1, j + 1), grid(i, j + 1)}, material, levels);
    }
}

}  // namespace

GridCell grid_cell(Vec3 p, float cell) {
  return {static_cast<int64_t>(std::floor(p.x / cell)),
          static_cast<int64_t>(std::floor(p.y / cell)),
          static_cast<int64_t>(std::floor(p.z / cell))};
}

uint32_t VertexWelder::weld(std::vector<Vertex>& vertices, Vec3 position, Vec3 normal) {
  const Key key = key_of(position);
  for (int64_t dz = -1; dz <= 1; ++dz)
    for (int64_t dy = -1; dy <= 1; ++dy)
      for (int64_t dx = -1; dx <= 1; ++dx) {
        const auto found = cells_.find({key.x + dx, key.y + dy, key.z + dz});
        if (found == cells_.end()) continue;
        for (uint32_t index : found->second) {
          const Vertex& v = vertices[index];
          const Vec3 d = v.position - position;
          if (std::abs(d.x) <= quantum_ && std::abs(d.y) <= quantum_ && std::abs(d.z) <= quantum_ &&
              dot(v.normal, normal) >= kWeldCosine)
            return index;
        }
      }
  vertices.push_back({position, normal});
  const auto index = static_cast<uint32_t>(vertices.size() - 1);
  cells_[key].push_back(index);
  return index;
}

RadiosityMesh build_mesh(std::span<const InputTriangle> triangles,
                         std::span<const SurfaceMaterial> materials, const MeshOptions& options) {
  Vec3 low{1e30f, 1e30f, 1e30f}, high{-1e30f, -1e30f, -1e30f};
  std::vector<const InputTriangle*> usable;
  for (const InputTriangle& t : triangles) {
    if (!is_finite(t.positions[0]) || !is_finite(t.positions[1]) || !is_finite(t.positions[2]))
      continue;
    for (const Vec3& p : t.positions) low = min(low, p), high = max(high, p);
    usable.push_back(&t);
  }
  RadiosityMesh mesh;
  mesh.materials.assign(materials.begin(), materials.end());
  if (mesh.materials.empty()) mesh.materials.push_back({});
  for (SurfaceMaterial& m : mesh.materials) {
    // ρ ≥ 1 never converges; non-finite terms would poison every patch.
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(m.reflectivity[c])) m.reflectivity[c] = 0.0f;
      m.reflectivity[c] = std::clamp(m.reflectivity[c], 0.0f, 0.999f);
      if (!std::isfinite(m.emission[c]) || m.emission[c] < 0.0f) m.emission[c] = 0.0f;
    }
  }
  if (usable.empty()) return mesh;
  mesh.scene_size = std::max(length(high - low), 1e-6f);
  mesh.welder = VertexWelder(mesh.scene_size * 1e-5f);
  float patch_size = options.patch_size > 0.0f && std::isfinite(options.patch_size)
                         ? options.patch_size
                         : mesh.scene_size / 8.0f;
  float element_size = options.element_size > 0.0f && std::isfinite(options.element_size)
                           ? options.element_size
                           : patch_size * 0.5f;
  const float min_area = mesh.scene_size * mesh.scene_size * 1e-12f;
  std::erase_if(usable, [min_area](const InputTriangle* t) {
    return geometry_of(t->positions[0], t->positions[1], t->positions[2]).area <= min_area;
  });
  // Sizes too small for the element budget grow until the mesh fits.
  const int max_split = std::max(1, options.max_patch_split);
  std::vector<Split> splits(usable.size());
  for (int attempt = 0; attempt < 64; ++attempt) {
    double total = 0.0;
    for (size_t i = 0; i < usable.size(); ++i) {
      splits[i] = split_of(*usable[i], patch_size, element_size, max_split);
      total += static_cast<double>(splits[i].n) * splits[i].n * std::pow(4.0, splits[i].levels);
    }
    if (total <= static_cast<double>(options.max_elements)) break;
    patch_size *= 1.5f, element_size *= 1.5f;
  }
  mesh.patch_size = patch_size, mesh.element_size = element_size;
  for (size_t i = 0; i < usable.size(); ++i) {
    const uint32_t material = usable[i]->material < mesh.materials.size() ? usable[i]->material : 0;
    mesh_triangle(mesh, *usable[i], material, splits[i]);
  }
  return mesh;
}

bool split_element(RadiosityMesh& mesh, uint32_t index) {
  if (!mesh.elements[index].leaf()) return false;
  const std::array<uint32_t, 3> v = mesh.elements[index].vertices;
  const auto midpoint = [&mesh](uint32_t a, uint32_t b) {
    const Vertex va = mesh.vertices[a], vb = mesh.vertices[b];
    return mesh.welder.weld(mesh.vertices, (va.position + vb.position) * 0.5f,
                            normalize(va.normal + vb.normal));
  };
  const uint32_t ab = midpoint(v[0], v[1]), bc = midpoint(v[1], v[2]), ca = midpoint(v[2], v[0]);
  const Element parent = mesh.elements[index];
  const int level = parent.level + 1;
  const std::array<uint32_t, 4> children{
      add_element(mesh, {v[0], ab, ca}, parent.patch, level, parent.radiosity),
      add_element(mesh, {ab, v[1], bc}, parent.patch, level, parent.radiosity),
      add_element(mesh, {ca, bc, v[2]}, parent.patch, level, parent.radiosity),
      add_element(mesh, {ab, bc, ca}, parent.patch, level, parent.radiosity)};
  mesh.elements[index].children = children;
  return true;
}

std::vector<uint32_t> leaf_elements(const RadiosityMesh& mesh) {
  std::vector<uint32_t> leaves;
  for (uint32_t i = 0; i < mesh.elements.size(); ++i)
    if (mesh.elements[i].leaf() && mesh.elements[i].patch != kNone) leaves.push_back(i);
  return leaves;
}

void patch_leaves(const RadiosityMesh& mesh, uint32_t patch, std::vector<uint32_t>& out) {
  out.clear();
  std::vector<uint32_t> stack(mesh.patches[patch].elements.begin(),
                              mesh.patches[patch].elements.end());
  while (!stack.empty()) {
    const uint32_t e = stack.back();
    stack.pop_back();
    if (mesh.elements[e].leaf())
      out.push_back(e);
    else
      for (uint32_t child : mesh.elements[e].children) stack.push_back(child);
  }
}

Vec3 emitted_power(const RadiosityMesh& mesh) {
  Vec3 power{};
  for (const Patch& p : mesh.patches) power += p.emission * p.area;
  return power;
}

}  // namespace candela::gi::radiosity
