#include "gi/radiosity/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "core/thread_pool.hpp"
#include "gi/radiosity/delta_lights.hpp"
#include "gi/radiosity/display_mesh.hpp"
#include "gi/radiosity/form_factor.hpp"
#include "gi/radiosity/hemicube.hpp"

namespace candela::gi::radiosity {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

float sum_of(Vec3 v) {
  return v.x + v.y + v.z;
}

float luminance(Vec3 v) {
  return 0.2126f * v.x + 0.7152f * v.y + 0.0722f * v.z;
}

SourceTriangle patch_triangle(const RadiosityMesh& mesh, const Patch& p) {
  return {mesh.vertices[p.vertices[0]].position, mesh.vertices[p.vertices[1]].position,
          mesh.vertices[p.vertices[2]].position};
}

// The form factors the solvers ask for, by hemicube or by rays.
class FormFactors {
 public:
  FormFactors(const RadiosityMesh& mesh, const Accel* accel, const SolverOptions& options)
      : mesh_(mesh),
        accel_(accel),
        options_(options),
        pool_(options.thread_count > 0 ? options.thread_count : default_thread_count()) {
    offset_ = mesh.scene_size * 1e-5f;
    near_ = mesh.scene_size * 1e-4f;
    far_ = mesh.scene_size * 2.0f;
    if (options.form_factors == FormFactorMethod::kHemicube) {
      // One hemicube per shot of a batch (each renders through its own
      // single-threaded pipeline), so a batch's shots run in parallel.
      const int count = std::max(1, std::min(options.shots_per_batch, pool_.thread_count()));
      for (int k = 0; k < count; ++k)
        hemicubes_.push_back(std::make_unique<Hemicube>(options.hemicube_resolution));
      for (uint32_t p = 0; p < mesh.patches.size(); ++p) {
        const SourceTriangle t = patch_triangle(mesh, mesh.patches[p]);
        add_item_triangle(patch_items_, t.a, t.b, t.c, p);
      }
    }
  }

  // The leaves that receive shots (after a subdivision, set again).
  void set_receivers(std::vector<uint32_t> leaves) {
    leaves_ = std::move(leaves);
    if (hemicubes_.empty()) return;
    leaf_items_ = {};
    for (uint32_t k = 0; k < leaves_.size(); ++k) {
      const auto& v = mesh_.elements[leaves_[k]].vertices;
      add_item_triangle(leaf_items_, mesh_.vertices[v[0]].position, mesh_.vertices[v[1]].position,
                        mesh_.vertices[v[2]].position, k);
    }
  }
  const std::vector<uint32_t>& receivers() const { return leaves_; }
  ThreadPool& pool() { return pool_; }

  // The form factors of a batch of shots: receive[b][k] = F(leaf k →
  // shooters[b]), so a shot of unshot radiance ΔL adds ρ_k ΔL receive[b][k]
  // to leaf k. Hemicube shots run in parallel, one hemicube each; a ray-cast
  // shot runs its receivers in parallel. Either way the values do not
  // depend on the thread count.
  void shoot(std::span<const uint32_t> shooters, std::vector<std::vector<float>>& receive) {
    receive.resize(shooters.size());
    if (hemicubes_.empty()) {
      for (size_t b = 0; b < shooters.size(); ++b) shoot_by_rays(shooters[b], receive[b]);
      return;
    }
    const auto cubes = static_cast<int64_t>(hemicubes_.size());
    pool_.parallel_for(cubes, [&](int64_t cube) {
      for (auto b = static_cast<size_t>(cube); b < shooters.size(); b += hemicubes_.size())
        shoot_by_hemicube(*hemicubes_[static_cast<size_t>(cube)], shooters[b], receive[b]);
    });
  }

  // row[j] = F(dA at point → patch j), for every patch; own patch excluded.
  // `cube`: the hemicube to render with (hemicube method only).
  void gather_row(Vec3 point, Vec3 normal, uint32_t own_patch, std::vector<float>& row,
                  size_t cube = 0) {
    row.assign(mesh_.patches.size(), 0.0f);
    if (!hemicubes_.empty()) {
      hemicubes_[cube]->add_form_factors(patch_items_, point + normal * offset_, normal, near_,
                                         far_, row);
      for (uint32_t j = 0; j < mesh_.patches.size(); ++j)
        if (dot(mesh_.patches[j].normal, point - mesh_.patches[j].centre) <= 0.0f) row[j] = 0.0f;
    } else {
      for (uint32_t j = 0; j < mesh_.patches.size(); ++j)
        if (j != own_patch)
          row[j] =
              ray_cast_form_factor(accel_, point, normal, patch_triangle(mesh_, mesh_.patches[j]),
                                   options_.ray_samples, offset_, options_.ray_factor_per_sample);
    }
    if (own_patch < row.size()) row[own_patch] = 0.0f;
  }

  // Σ_j F(point → j) L_j for many points (ray-cast: in parallel).
  void gather(std::span<const uint32_t> elements, const std::vector<Vec3>& patch_radiance,
              std::vector<Vec3>& out) {
    out.assign(elements.size(), Vec3{});
    for_each_row(elements.size(), [&](size_t k, std::vector<float>& row, size_t cube) {
      const Element& e = mesh_.elements[elements[k]];
      gather_row(e.centre, e.normal, e.patch, row, cube);
      Vec3 sum{};
      for (size_t j = 0; j < row.size(); ++j) sum += patch_radiance[j] * row[j];
      out[k] = sum;
    });
  }

  // The Gauss–Seidel matrix rows, row i = F(patch i → j) from its centre.
  void matrix(std::vector<float>& f) {
    const size_t n = mesh_.patches.size();
    f.assign(n * n, 0.0f);
    for_each_row(n, [&](size_t i, std::vector<float>& row, size_t cube) {
      const Patch& p = mesh_.patches[i];
      gather_row(p.centre, p.normal, static_cast<uint32_t>(i), row, cube);
      std::copy(row.begin(), row.end(), f.begin() + static_cast<std::ptrdiff_t>(i * n));
    });
  }

 private:
  // body(i, scratch row, hemicube) for i in [0, count) in parallel: with
  // hemicubes, hemicube c takes rows c, c + H, c + 2H, …; with rays, every
  // row is its own item.
  template <typename Body>
  void for_each_row(size_t count, const Body& body) {
    if (!hemicubes_.empty()) {
      const size_t cubes = hemicubes_.size();
      pool_.parallel_for(static_cast<int64_t>(cubes), [&](int64_t cube) {
        std::vector<float> row;
        for (auto i = static_cast<size_t>(cube); i < count; i += cubes)
          body(i, row, static_cast<size_t>(cube));
      });
      return;
    }
    pool_.parallel_for(static_cast<int64_t>(count), [&](int64_t i) {
      std::vector<float> row;
      body(static_cast<size_t>(i), row, 0);
    });
  }

  void shoot_by_hemicube(Hemicube& hemicube, uint32_t patch, std::vector<float>& receive) {
    const Patch& p = mesh_.patches[patch];
    receive.assign(leaves_.size(), 0.0f);
    hemicube.add_form_factors(leaf_items_, p.centre + p.normal * offset_, p.normal, near_, far_,
                              receive);
    const SourceTriangle source = patch_triangle(mesh_, p);
    // Compared squared: no square root per receiver and shot.
    const float near_field_squared =
        options_.near_field_distance * options_.near_field_distance * p.area;
    for (size_t k = 0; k < leaves_.size(); ++k) {
      const Element& e = mesh_.elements[leaves_[k]];
      // One-sided receivers: an element turned away from the shooter takes
      // nothing, even where it won the z-buffer.
      const bool faces = dot(e.normal, p.centre - e.centre) > 0.0f;
      if (e.patch == patch || !faces || !(e.area > 0.0f)) {
        receive[k] = 0.0f;
      } else if (dot(e.centre - p.centre, e.centre - p.centre) < near_field_squared) {
        // Near the shooter the hemicube's assumption (a point source, far
        // compared with its size) fails and reciprocity errs by percents:
        // the exact factor with ray-cast visibility instead (Baum, Rushmeier
        // & Winget, "Improving Radiosity Solutions Through the Use of
        // Analytically Determined Form-Factors", SIGGRAPH 1989).
        receive[k] = ray_cast_form_factor(accel_, e.centre, e.normal, source, options_.ray_samples,
                                          offset_, options_.ray_factor_per_sample);
      } else {
        receive[k] *= p.area / e.area;
      }
    }
  }

  void shoot_by_rays(uint32_t patch, std::vector<float>& receive) {
    const Patch& p = mesh_.patches[patch];
    receive.assign(leaves_.size(), 0.0f);
    const SourceTriangle source = patch_triangle(mesh_, p);
    pool_.parallel_for(static_cast<int64_t>(leaves_.size()), [&](int64_t k) {
      const Element& e = mesh_.elements[leaves_[static_cast<size_t>(k)]];
      if (e.patch == patch) return;
      receive[static_cast<size_t>(k)] =
          ray_cast_form_factor(accel_, e.centre, e.normal, source, options_.ray_samples, offset_,
                               options_.ray_factor_per_sample);
    });
  }

  const RadiosityMesh& mesh_;
  const Accel* accel_;
  const SolverOptions& options_;
  ThreadPool pool_;
  std::vector<std::unique_ptr<Hemicube>> hemicubes_;
  ItemTriangles patch_items_, leaf_items_;
  std::vector<uint32_t> leaves_;
  float offset_ = 0.0f, near_ = 0.0f, far_ = 0.0f;
};

// The `count` patches with the most unshot power, most first (ties: the
// lower index), skipping those with none.
std::vector<uint32_t> next_shooters(const RadiosityMesh& mesh, size_t count) {
  std::vector<std::pair<float, uint32_t>> candidates;
  for (uint32_t p = 0; p < mesh.patches.size(); ++p) {
    const float power = sum_of(mesh.patches[p].unshot) * mesh.patches[p].area;
    if (power > 0.0f) candidates.emplace_back(power, p);
  }
  const size_t chosen = std::min(count, candidates.size());
  std::partial_sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(chosen),
                    candidates.end(), [](const auto& a, const auto& b) {
                      return a.first > b.first || (a.first == b.first && a.second < b.second);
                    });
  std::vector<uint32_t> shooters;
  shooters.reserve(chosen);
  for (size_t k = 0; k < chosen; ++k) shooters.push_back(candidates[k].second);
  return shooters;
}

// One batch of progressive refinement: the patches with the most unshot
// power shoot it at once (their form factors computed in parallel), each
// with the unshot radiance it held when chosen; what they send each other
// is shot by later batches. Returns the number of shots.
int shoot_batch(RadiosityMesh& mesh, FormFactors& factors, size_t batch,
                std::vector<std::vector<float>>& receive, SolveStats& stats) {
  const std::vector<uint32_t> shooters = next_shooters(mesh, batch);
  if (shooters.empty()) return 0;
  const auto start = Clock::now();
  factors.shoot(shooters, receive);
  stats.form_factor_seconds += seconds_since(start);
  std::vector<Vec3> unshot;
  for (uint32_t shooter : shooters) {
    unshot.push_back(mesh.patches[shooter].unshot);
    stats.shot_power += unshot.back() * mesh.patches[shooter].area;
    mesh.patches[shooter].unshot = {};
  }
  const std::vector<uint32_t>& leaves = factors.receivers();
  for (size_t b = 0; b < shooters.size(); ++b)
    for (size_t k = 0; k < leaves.size(); ++k) {
      if (receive[b][k] <= 0.0f) continue;
      Element& e = mesh.elements[leaves[k]];
      Patch& p = mesh.patches[e.patch];
      const Vec3 delta = p.reflectivity * unshot[b] * receive[b][k];
      e.radiosity += delta;
      const float share = e.area / p.area;
      p.radiosity += delta * share;
      p.unshot += delta * share;
    }
  return static_cast<int>(shooters.size());
}

void run_progressive(RadiosityMesh& mesh, FormFactors& factors, const SolverOptions& options,
                     SolveStats& stats) {
  const int limit = options.max_iterations > 0
                        ? options.max_iterations
                        : static_cast<int>(std::min<size_t>(mesh.patches.size() * 20, 1 << 30));
  std::vector<std::vector<float>> receive;
  stats.unshot_fraction = unshot_fraction(mesh);
  const auto start = Clock::now();
  const int batch = std::max(1, options.shots_per_batch);
  while (stats.unshot_fraction > options.tolerance && stats.iterations < limit) {
    if (options.max_seconds > 0.0 && seconds_since(start) > options.max_seconds) break;
    const int shots =
        shoot_batch(mesh, factors, static_cast<size_t>(std::min(batch, limit - stats.iterations)),
                    receive, stats);
    if (shots == 0) break;
    stats.iterations += shots;
    stats.unshot_fraction = unshot_fraction(mesh);
    if (options.progress) options.progress({stats.iterations, limit, stats.unshot_fraction});
  }
  stats.converged = stats.unshot_fraction <= options.tolerance;
}

// The point, spot and directional lights' first reflection at each leaf's
// centre: added to the leaf's radiosity and, area-weighted, to its patch's
// radiosity, unshot radiance and direct term (replacing what an earlier
// call put there, so lighting the same leaves again changes nothing).
std::vector<Vec3> direct_light(const RadiosityMesh& mesh, const Accel* accel,
                               const SolverOptions& options, std::span<const uint32_t> leaves,
                               ThreadPool& pool) {
  std::vector<Vec3> direct(leaves.size());
  if (options.delta_lights.empty()) return direct;
  const float offset = mesh.scene_size * 1e-5f;
  pool.parallel_for(static_cast<int64_t>(leaves.size()), [&](int64_t k) {
    const Element& e = mesh.elements[leaves[static_cast<size_t>(k)]];
    direct[static_cast<size_t>(k)] =
        mesh.patches[e.patch].reflectivity *
        delta_lights_radiance(options.delta_lights, accel, e.centre, e.normal, offset);
  });
  return direct;
}

void light_leaves(RadiosityMesh& mesh, const Accel* accel, const SolverOptions& options,
                  std::span<const uint32_t> leaves, ThreadPool& pool) {
  if (options.delta_lights.empty()) return;
  const std::vector<Vec3> direct = direct_light(mesh, accel, options, leaves, pool);
  for (size_t k = 0; k < leaves.size(); ++k) {
    Element& e = mesh.elements[leaves[k]];
    Patch& p = mesh.patches[e.patch];
    const Vec3 change = direct[k] - e.direct;
    e.direct = direct[k];
    e.radiosity += change;
    const Vec3 share = change * (e.area / p.area);
    p.direct += share, p.radiosity += share, p.unshot += share;
  }
}

// Sets every leaf to E + direct + ρ × what it gathers from the patches.
void gather_leaves(RadiosityMesh& mesh, FormFactors& factors, std::span<const uint32_t> leaves,
                   SolveStats& stats) {
  std::vector<Vec3> patch_radiance;
  for (const Patch& p : mesh.patches) patch_radiance.push_back(p.radiosity);
  std::vector<Vec3> gathered;
  const auto start = Clock::now();
  factors.gather(leaves, patch_radiance, gathered);
  stats.form_factor_seconds += seconds_since(start);
  for (size_t k = 0; k < leaves.size(); ++k) {
    Element& e = mesh.elements[leaves[k]];
    const Patch& p = mesh.patches[e.patch];
    e.radiosity = p.emission + e.direct + p.reflectivity * gathered[k];
  }
}

void run_gauss_seidel(RadiosityMesh& mesh, FormFactors& factors, const SolverOptions& options,
                      SolveStats& stats) {
  const size_t n = mesh.patches.size();
  if (n > kMaxGaussSeidelPatches) return;
  std::vector<float> f;
  const auto start = Clock::now();
  factors.matrix(f);
  stats.form_factor_seconds += seconds_since(start);
  stats.gauss_seidel_matrix_bytes = f.size() * sizeof(float);
  const int limit = options.max_iterations > 0 ? options.max_iterations : 200;
  float change = 1.0f;
  const auto sweeps_start = Clock::now();
  double emitted = 0.0;
  for (const Patch& p : mesh.patches)
    emitted += static_cast<double>(sum_of(p.emission + p.direct) * p.area);
  while (stats.iterations < limit && change > options.tolerance) {
    if (options.max_seconds > 0.0 && seconds_since(sweeps_start) > options.max_seconds) break;
    // The sweep's change in power over the emitted power: the same measure
    // as progressive refinement's unshot energy.
    double changed_power = 0.0;
    for (size_t i = 0; i < n; ++i) {
      Vec3 gathered{};
      const float* row = f.data() + i * n;
      for (size_t j = 0; j < n; ++j) gathered += mesh.patches[j].radiosity * row[j];
      Patch& p = mesh.patches[i];
      const Vec3 updated = p.emission + p.direct + p.reflectivity * gathered;
      changed_power +=
          static_cast<double>(sum_of(max(updated - p.radiosity, p.radiosity - updated)) * p.area);
      p.radiosity = updated;
      p.unshot = {};
    }
    change = emitted > 0.0 ? static_cast<float>(changed_power / emitted) : 0.0f;
    ++stats.iterations;
    if (options.progress) options.progress({stats.iterations, limit, change});
  }
  stats.unshot_fraction = change;
  stats.converged = change <= options.tolerance;
  const std::vector<uint32_t> leaves = leaf_elements(mesh);
  gather_leaves(mesh, factors, leaves, stats);
}

// Leaves whose corners' radiosities differ from their own by more than the
// threshold, relative to the brighter of the two (plus a floor of 1 % of
// the brightest leaf, so near-black corners do not all split).
std::vector<uint32_t> steep_leaves(const RadiosityMesh& mesh, float threshold) {
  const Vec3 ambient = ambient_radiance(mesh);
  const std::vector<Vec3> vertex = vertex_radiance(mesh, ambient);
  const std::vector<uint32_t> leaves = leaf_elements(mesh);
  float brightest = 0.0f;
  for (uint32_t e : leaves)
    if (mesh.patches[mesh.elements[e].patch].emission == Vec3{})
      brightest = std::max(brightest, luminance(mesh.elements[e].radiosity));
  std::vector<uint32_t> steep;
  for (uint32_t e : leaves) {
    const Element& element = mesh.elements[e];
    if (element.level >= 8) continue;
    const float own = luminance(element.radiosity);
    for (uint32_t v : element.vertices) {
      const float corner = luminance(vertex[v]);
      if (std::abs(corner - own) > threshold * (std::max(corner, own) + 0.01f * brightest)) {
        steep.push_back(e);
        break;
      }
    }
  }
  return steep;
}

void refine(RadiosityMesh& mesh, FormFactors& factors, const Accel* accel,
            const SolverOptions& options, ThreadPool& pool, SolveStats& stats) {
  for (int pass = 0; pass < options.refine_levels; ++pass) {
    const std::vector<uint32_t> steep = steep_leaves(mesh, options.refine_threshold);
    if (steep.empty()) break;
    std::vector<uint32_t> children;
    for (uint32_t e : steep) {
      split_element(mesh, e);
      for (uint32_t child : mesh.elements[e].children) children.push_back(child);
    }
    stats.elements_refined += static_cast<int>(steep.size());
    // The children's own direct light (their parents' stays in the patch,
    // whose radiosity the children gather from, so it is not moved).
    const std::vector<Vec3> direct = direct_light(mesh, accel, options, children, pool);
    for (size_t k = 0; k < children.size(); ++k) mesh.elements[children[k]].direct = direct[k];
    gather_leaves(mesh, factors, children, stats);
  }
}

}  // namespace

float unshot_fraction(const RadiosityMesh& mesh) {
  double unshot = 0.0, emitted = 0.0;
  for (const Patch& p : mesh.patches) {
    unshot += static_cast<double>(sum_of(p.unshot) * p.area);
    emitted += static_cast<double>(sum_of(p.emission + p.direct) * p.area);
  }
  return emitted > 0.0 ? static_cast<float>(unshot / emitted) : 0.0f;
}

Vec3 ambient_radiance(const RadiosityMesh& mesh) {
  Vec3 unshot{}, reflect{};
  float area = 0.0f;
  for (const Patch& p : mesh.patches) {
    unshot += p.unshot * p.area;
    reflect += p.reflectivity * p.area;
    area += p.area;
  }
  if (!(area > 0.0f)) return {};
  Vec3 ambient{};
  for (int c = 0; c < 3; ++c) {
    const float rho = std::min(reflect[c] / area, 0.999f);
    ambient[c] = unshot[c] / area / (1.0f - rho);
  }
  return ambient;
}

SolveStats solve(RadiosityMesh& mesh, const Accel* accel, const SolverOptions& options) {
  SolveStats stats;
  const auto start = Clock::now();
  if (mesh.patches.empty()) {
    stats.converged = true;
    return stats;
  }
  if (options.solver == SolverMethod::kGaussSeidel && mesh.patches.size() > kMaxGaussSeidelPatches)
    return stats;
  FormFactors factors(mesh, accel, options);
  const auto lights_start = Clock::now();
  light_leaves(mesh, accel, options, leaf_elements(mesh), factors.pool());
  stats.form_factor_seconds += seconds_since(lights_start);
  if (options.solver == SolverMethod::kProgressive) {
    factors.set_receivers(leaf_elements(mesh));
    run_progressive(mesh, factors, options, stats);
  } else {
    run_gauss_seidel(mesh, factors, options, stats);
  }
  refine(mesh, factors, accel, options, factors.pool(), stats);
  stats.solve_seconds = std::max(0.0, seconds_since(start) - stats.form_factor_seconds);
  return stats;
}

}  // namespace candela::gi::radiosity
