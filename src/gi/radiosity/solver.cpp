#include "gi/radiosity/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "core/thread_pool.hpp"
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
      hemicube_ = std::make_unique<Hemicube>(options.hemicube_resolution);
      for (uint32_t p = 0; p < mesh.patches.size(); ++p) {
        const SourceTriangle t = patch_triangle(mesh, mesh.patches[p]);
        add_item_triangle(patch_items_, t.a, t.b, t.c, p);
      }
    }
  }

  // The leaves that receive shots (after a subdivision, set again).
  void set_receivers(std::vector<uint32_t> leaves) {
    leaves_ = std::move(leaves);
    if (!hemicube_) return;
    leaf_items_ = {};
    for (uint32_t k = 0; k < leaves_.size(); ++k) {
      const auto& v = mesh_.elements[leaves_[k]].vertices;
      add_item_triangle(leaf_items_, mesh_.vertices[v[0]].position, mesh_.vertices[v[1]].position,
                        mesh_.vertices[v[2]].position, k);
    }
  }
  const std::vector<uint32_t>& receivers() const { return leaves_; }

  // receive[k]: F(leaf k → patch), so a shot of unshot radiance ΔL adds
  // ρ_k ΔL receive[k] to leaf k.
  void shoot(uint32_t patch, std::vector<float>& receive) {
    const Patch& p = mesh_.patches[patch];
    receive.assign(leaves_.size(), 0.0f);
    if (hemicube_) {
      hemicube_->add_form_factors(leaf_items_, p.centre + p.normal * offset_, p.normal, near_, far_,
                                  receive);
      // One-sided receivers: an element turned away from the shooter takes
      // nothing, even where it won the z-buffer.
      for (size_t k = 0; k < leaves_.size(); ++k) {
        const Element& e = mesh_.elements[leaves_[k]];
        const bool faces = dot(e.normal, p.centre - e.centre) > 0.0f;
        receive[k] =
            e.patch == patch || !faces || !(e.area > 0.0f) ? 0.0f : receive[k] * p.area / e.area;
      }
      return;
    }
    const SourceTriangle source = patch_triangle(mesh_, p);
    pool_.parallel_for(static_cast<int64_t>(leaves_.size()), [&](int64_t k) {
      const Element& e = mesh_.elements[leaves_[static_cast<size_t>(k)]];
      if (e.patch == patch) return;
      receive[static_cast<size_t>(k)] =
          ray_cast_form_factor(accel_, e.centre, e.normal, source, options_.ray_samples, offset_);
    });
  }

  // row[j] = F(dA at point → patch j), for every patch; own patch excluded.
  void gather_row(Vec3 point, Vec3 normal, uint32_t own_patch, std::vector<float>& row) {
    row.assign(mesh_.patches.size(), 0.0f);
    if (hemicube_) {
      hemicube_->add_form_factors(patch_items_, point + normal * offset_, normal, near_, far_, row);
      for (uint32_t j = 0; j < mesh_.patches.size(); ++j)
        if (dot(mesh_.patches[j].normal, point - mesh_.patches[j].centre) <= 0.0f) row[j] = 0.0f;
    } else {
      for (uint32_t j = 0; j < mesh_.patches.size(); ++j)
        if (j != own_patch)
          row[j] =
              ray_cast_form_factor(accel_, point, normal, patch_triangle(mesh_, mesh_.patches[j]),
                                   options_.ray_samples, offset_);
    }
    if (own_patch < row.size()) row[own_patch] = 0.0f;
  }

  // Σ_j F(point → j) L_j for many points (ray-cast: in parallel).
  void gather(std::span<const uint32_t> elements, const std::vector<Vec3>& patch_radiance,
              std::vector<Vec3>& out) {
    out.assign(elements.size(), Vec3{});
    const auto one = [&](size_t k, std::vector<float>& row) {
      const Element& e = mesh_.elements[elements[k]];
      gather_row(e.centre, e.normal, e.patch, row);
      Vec3 sum{};
      for (size_t j = 0; j < row.size(); ++j) sum += patch_radiance[j] * row[j];
      out[k] = sum;
    };
    if (hemicube_) {
      std::vector<float> row;
      for (size_t k = 0; k < elements.size(); ++k) one(k, row);
      return;
    }
    pool_.parallel_for(static_cast<int64_t>(elements.size()), [&](int64_t k) {
      std::vector<float> row;
      one(static_cast<size_t>(k), row);
    });
  }

  // The Gauss–Seidel matrix rows, row i = F(patch i → j) from its centre.
  void matrix(std::vector<float>& f) {
    const size_t n = mesh_.patches.size();
    f.assign(n * n, 0.0f);
    const auto row_of = [&](size_t i, std::vector<float>& row) {
      const Patch& p = mesh_.patches[i];
      gather_row(p.centre, p.normal, static_cast<uint32_t>(i), row);
      std::copy(row.begin(), row.end(), f.begin() + static_cast<std::ptrdiff_t>(i * n));
    };
    if (hemicube_) {
      std::vector<float> row;
      for (size_t i = 0; i < n; ++i) row_of(i, row);
      return;
    }
    pool_.parallel_for(static_cast<int64_t>(n), [&](int64_t i) {
      std::vector<float> row;
      row_of(static_cast<size_t>(i), row);
    });
  }

 private:
  const RadiosityMesh& mesh_;
  const Accel* accel_;
  const SolverOptions& options_;
  ThreadPool pool_;
  std::unique_ptr<Hemicube> hemicube_;
  ItemTriangles patch_items_, leaf_items_;
  std::vector<uint32_t> leaves_;
  float offset_ = 0.0f, near_ = 0.0f, far_ = 0.0f;
};

// One shot of progressive refinement: the patch with the most unshot power.
void shoot_once(RadiosityMesh& mesh, FormFactors& factors, std::vector<float>& receive,
                SolveStats& stats) {
  uint32_t shooter = 0;
  float best = -1.0f;
  for (uint32_t p = 0; p < mesh.patches.size(); ++p) {
    const float power = sum_of(mesh.patches[p].unshot) * mesh.patches[p].area;
    if (power > best) best = power, shooter = p;
  }
  const auto start = Clock::now();
  factors.shoot(shooter, receive);
  stats.form_factor_seconds += seconds_since(start);
  const Vec3 unshot = mesh.patches[shooter].unshot;
  stats.shot_power += unshot * mesh.patches[shooter].area;
  mesh.patches[shooter].unshot = {};
  const std::vector<uint32_t>& leaves = factors.receivers();
  for (size_t k = 0; k < leaves.size(); ++k) {
    if (receive[k] <= 0.0f) continue;
    Element& e = mesh.elements[leaves[k]];
    Patch& p = mesh.patches[e.patch];
    const Vec3 delta = p.reflectivity * unshot * receive[k];
    e.radiosity += delta;
    const float share = e.area / p.area;
    p.radiosity += delta * share;
    p.unshot += delta * share;
  }
}

void run_progressive(RadiosityMesh& mesh, FormFactors& factors, const SolverOptions& options,
                     SolveStats& stats) {
  const int limit = options.max_iterations > 0
                        ? options.max_iterations
                        : static_cast<int>(std::min<size_t>(mesh.patches.size() * 20, 1 << 30));
  std::vector<float> receive;
  stats.unshot_fraction = unshot_fraction(mesh);
  const auto start = Clock::now();
  while (stats.unshot_fraction > options.tolerance && stats.iterations < limit) {
    if (options.max_seconds > 0.0 && seconds_since(start) > options.max_seconds) break;
    shoot_once(mesh, factors, receive, stats);
    ++stats.iterations;
    stats.unshot_fraction = unshot_fraction(mesh);
    if (options.progress) options.progress({stats.iterations, limit, stats.unshot_fraction});
  }
  stats.converged = stats.unshot_fraction <= options.tolerance;
}

// Sets every leaf to E + ρ × what it gathers from the patches.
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
    e.radiosity = p.emission + p.reflectivity * gathered[k];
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
  for (const Patch& p : mesh.patches) emitted += static_cast<double>(sum_of(p.emission) * p.area);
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
      const Vec3 updated = p.emission + p.reflectivity * gathered;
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

void refine(RadiosityMesh& mesh, FormFactors& factors, const SolverOptions& options,
            SolveStats& stats) {
  for (int pass = 0; pass < options.refine_levels; ++pass) {
    const std::vector<uint32_t> steep = steep_leaves(mesh, options.refine_threshold);
    if (steep.empty()) break;
    std::vector<uint32_t> children;
    for (uint32_t e : steep) {
      split_element(mesh, e);
      for (uint32_t child : mesh.elements[e].children) children.push_back(child);
    }
    stats.elements_refined += static_cast<int>(steep.size());
    gather_leaves(mesh, factors, children, stats);
  }
}

}  // namespace

float unshot_fraction(const RadiosityMesh& mesh) {
  double unshot = 0.0, emitted = 0.0;
  for (const Patch& p : mesh.patches) {
    unshot += static_cast<double>(sum_of(p.unshot) * p.area);
    emitted += static_cast<double>(sum_of(p.emission) * p.area);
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
  if (options.solver == SolverMethod::kProgressive) {
    factors.set_receivers(leaf_elements(mesh));
    run_progressive(mesh, factors, options, stats);
  } else {
    run_gauss_seidel(mesh, factors, options, stats);
  }
  refine(mesh, factors, options, stats);
  stats.solve_seconds = std::max(0.0, seconds_since(start) - stats.form_factor_seconds);
  return stats;
}

}  // namespace candela::gi::radiosity
