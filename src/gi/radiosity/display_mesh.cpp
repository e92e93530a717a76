#include "gi/radiosity/display_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace candela::gi::radiosity {
namespace {

constexpr float kSameSurfaceCosine = 0.9f;  // as the welder's (mesh.cpp)

// The vertices leaves use, bucketed in a uniform grid, to find the ones
// lying on an edge.
class VertexGrid {
 public:
  VertexGrid(const RadiosityMesh& mesh, const std::vector<uint32_t>& leaves) : mesh_(mesh) {
    double edge_sum = 0.0;
    std::vector<bool> used(mesh.vertices.size(), false);
    for (uint32_t e : leaves) {
      const auto& v = mesh.elements[e].vertices;
      for (int k = 0; k < 3; ++k) {
        used[v[k]] = true;
        edge_sum += length(mesh.vertices[v[k]].position - mesh.vertices[v[(k + 1) % 3]].position);
      }
    }
    cell_ = leaves.empty() ? 1.0f
                           : std::max(static_cast<float>(edge_sum / (3.0 * leaves.size())),
                                      mesh.scene_size * 1e-4f);
    for (uint32_t i = 0; i < mesh.vertices.size(); ++i)
      if (used[i]) cells_[key(mesh.vertices[i].position)].push_back(i);
  }

  // Vertices of the surface of a and b strictly inside the segment a-b,
  // ordered from a to b.
  void on_edge(uint32_t a, uint32_t b, std::vector<uint32_t>& out) const {
    out.clear();
    const Vec3 pa = mesh_.vertices[a].position, pb = mesh_.vertices[b].position;
    const Vec3 ab = pb - pa;
    const float length2 = dot(ab, ab);
    if (!(length2 > 0.0f)) return;
    const float tolerance = mesh_.scene_size * 2e-5f;
    const Key low = key(min(pa, pb)), high = key(max(pa, pb));
    // A very long edge over a fine grid: bounded work, at the price of
    // possibly missing a hanging vertex (a seam, never a crash).
    if ((high.x - low.x + 1) * (high.y - low.y + 1) * (high.z - low.z + 1) > 4096) return;
    std::vector<std::pair<float, uint32_t>> found;
    for (int64_t z = low.z; z <= high.z; ++z)
      for (int64_t y = low.y; y <= high.y; ++y)
        for (int64_t x = low.x; x <= high.x; ++x) {
          const auto cell = cells_.find({x, y, z});
          if (cell == cells_.end()) continue;
          for (uint32_t v : cell->second) {
            if (v == a || v == b) continue;
            const Vertex& vertex = mesh_.vertices[v];
            if (dot(vertex.normal, mesh_.vertices[a].normal) < kSameSurfaceCosine) continue;
            const Vec3 d = vertex.position - pa;
            const float t = dot(d, ab) / length2;
            if (t <= 1e-4f || t >= 1.0f - 1e-4f) continue;
            if (length(d - ab * t) > tolerance) continue;
            found.emplace_back(t, v);
          }
        }
    std::sort(found.begin(), found.end());
    for (const auto& [t, v] : found) out.push_back(v);
  }

 private:
  using Key = GridCell;
  Key key(Vec3 p) const { return grid_cell(p, cell_); }
  const RadiosityMesh& mesh_;
  float cell_ = 1.0f;
  std::unordered_map<Key, std::vector<uint32_t>, GridCellHash> cells_;
};

Vec3 displayed(const RadiosityMesh& mesh, const Element& e, Vec3 ambient) {
  return e.radiosity + mesh.patches[e.patch].reflectivity * ambient;
}

}  // namespace

std::vector<Vec3> vertex_radiance(const RadiosityMesh& mesh, Vec3 ambient) {
  std::vector<Vec3> sum(mesh.vertices.size(), Vec3{});
  std::vector<float> weight(mesh.vertices.size(), 0.0f);
  for (uint32_t e : leaf_elements(mesh)) {
    const Element& element = mesh.elements[e];
    for (uint32_t v : element.vertices) {
      sum[v] += displayed(mesh, element, ambient) * element.area;
      weight[v] += element.area;
    }
  }
  for (size_t v = 0; v < sum.size(); ++v)
    if (weight[v] > 0.0f) sum[v] = sum[v] / weight[v];
  return sum;
}

DisplayMesh build_display_mesh(const RadiosityMesh& mesh, Vec3 ambient) {
  const std::vector<uint32_t> leaves = leaf_elements(mesh);
  const std::vector<Vec3> values = vertex_radiance(mesh, ambient);
  const VertexGrid grid(mesh, leaves);
  DisplayMesh display;
  std::vector<uint32_t> remap(mesh.vertices.size(), kNone);
  const auto output_vertex = [&](uint32_t v) {
    if (remap[v] == kNone) {
      remap[v] = static_cast<uint32_t>(display.positions.size());
      display.positions.push_back(mesh.vertices[v].position);
      display.radiance.push_back(values[v]);
    }
    return remap[v];
  };
  std::vector<uint32_t> boundary, hanging;
  for (uint32_t e : leaves) {
    const Element& element = mesh.elements[e];
    boundary.clear();
    for (int k = 0; k < 3; ++k) {
      boundary.push_back(element.vertices[k]);
      grid.on_edge(element.vertices[k], element.vertices[(k + 1) % 3], hanging);
      boundary.insert(boundary.end(), hanging.begin(), hanging.end());
    }
    if (boundary.size() == 3) {
      display.triangles.push_back(
          {output_vertex(boundary[0]), output_vertex(boundary[1]), output_vertex(boundary[2])});
    } else {
      // A fan from the centre, which shows the element's own radiance.
      const auto centre = static_cast<uint32_t>(display.positions.size());
      display.positions.push_back(element.centre);
      display.radiance.push_back(displayed(mesh, element, ambient));
      for (size_t k = 0; k < boundary.size(); ++k)
        display.triangles.push_back({centre, output_vertex(boundary[k]),
                                     output_vertex(boundary[(k + 1) % boundary.size()])});
    }
    const Patch& patch = mesh.patches[element.patch];
    display.triangle_emission.resize(display.triangles.size(), patch.emission);
    display.triangle_reflectivity.resize(display.triangles.size(), patch.reflectivity);
  }
  return display;
}

size_t count_hanging_vertices(const RadiosityMesh& mesh) {
  const std::vector<uint32_t> leaves = leaf_elements(mesh);
  const VertexGrid grid(mesh, leaves);
  std::vector<uint32_t> hanging;
  size_t count = 0;
  for (uint32_t e : leaves)
    for (int k = 0; k < 3; ++k) {
      grid.on_edge(mesh.elements[e].vertices[k], mesh.elements[e].vertices[(k + 1) % 3], hanging);
      count += hanging.size();
    }
  return count;
}

}  // namespace candela::gi::radiosity
