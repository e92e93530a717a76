// The radiosity solvers over a RadiosityMesh, in radiance units (B / π):
// L_e = E_e + ρ_e Σ_p F(e → p) L_p, RGB per channel.
//
// - Progressive refinement (Cohen, Chen, Wallace & Greenberg, "A Progressive
//   Refinement Approach to Fast Radiosity Image Generation", SIGGRAPH 1988):
//   the patch with the most unshot power shoots it to every element; the
//   form factors of one shot come from one hemicube at the shooter's centre
//   (F(p → e), reciprocity gives F(e → p) = F(p → e) A_p / A_e) or from rays
//   cast from each element to the shooter (F(dA_e → A_p), form_factor.hpp).
//   Receivers near a hemicube's shooter take the ray-cast factor, as Baum
//   et al. (1989) advise, since reciprocity from one hemicube at the
//   centre fails there. Shots go in batches of the patches with the most
//   unshot power, whose hemicubes render in parallel.
//   Stops when the unshot power falls below `tolerance` × the emitted power.
//   The ambient term of the paper (ambient_radiance) lets intermediate
//   images show the light not yet shot.
// - Gauss–Seidel gathering (Cohen & Greenberg 1985): the full patch-to-patch
//   form-factor matrix, one hemicube (or ray-cast row) per patch, then
//   sweeps B_i = E_i + ρ_i Σ_j F_ij B_j in place until a sweep changes the
//   power Σ |ΔB_i| A_i by less than `tolerance` × the emitted power (the
//   measure progressive refinement stops on); then every element
//   gathers from the patches.
// - Adaptive subdivision (Cohen et al. 1986): elements whose vertex
//   radiosities differ from their own by more than `refine_threshold`
//   (relative, luminance) split in four and the children gather from the
//   converged patches; repeated `refine_levels` times. Shadow boundaries and
//   steep gradients end with small elements, smooth walls with large ones.
//
// Consumes: a RadiosityMesh, the scene's Accel (ray-cast form factors; may be
//   null for the hemicube method, which finds visibility by z-buffer).
// Produces: patch and element radiosities in the mesh, SolveStats.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "gi/radiosity/mesh.hpp"
#include "gi/raytrace/accel.hpp"
#include "shade/light.hpp"

namespace candela::gi::radiosity {

enum class FormFactorMethod { kHemicube, kRayCast };
enum class SolverMethod { kProgressive, kGaussSeidel };

struct SolveProgress {
  int iteration = 0;
  int max_iterations = 0;
  float unshot_fraction = 1.0f;  // progressive: unshot / emitted power; Gauss–Seidel: the change
};

struct SolverOptions {
  SolverMethod solver = SolverMethod::kProgressive;
  FormFactorMethod form_factors = FormFactorMethod::kHemicube;
  int hemicube_resolution = 128;
  int ray_samples = 16;  // per source patch (a square grid), at most
  // Ray-cast factors: about one shadow ray per this much unoccluded form
  // factor, up to ray_samples (form_factor.hpp); 0: always ray_samples.
  float ray_factor_per_sample = 1e-3f;
  float tolerance = 0.01f;  // see above
  int max_iterations = 0;   // 0: 20 shots per patch (progressive) or 200 sweeps
  int refine_levels = 0;    // adaptive subdivision passes (0: none)
  float refine_threshold = 0.25f;
  // Progressive refinement shoots this many patches at a time (the most
  // unshot power first), their hemicubes in parallel. The solution depends
  // on it, not on the thread count.
  int shots_per_batch = 4;
  // Hemicube shots: receivers nearer the shooter's centre than this many
  // times the square root of its area take the exact ray-cast factor.
  float near_field_distance = 2.0f;
  int thread_count = 0;      // form factors (0: CANDELA_THREADS or all cores)
  double max_seconds = 0.0;  // > 0: stop shooting or sweeping after this long (benchmarks)
  // Point, spot and directional lights, world space (delta_lights.hpp):
  // shot first, to every element, with shadow rays on the accel.
  std::vector<shade::Light> delta_lights;
  std::function<void(const SolveProgress&)> progress;  // after each batch of shots or sweep
};

struct SolveStats {
  int iterations = 0;  // shots or sweeps
  float unshot_fraction = 0.0f;
  bool converged = false;
  double form_factor_seconds = 0.0;  // computing form factors (hemicubes, rays)
  double solve_seconds = 0.0;        // everything else: shooting, sweeps, bookkeeping
  Vec3 shot_power{};                 // Σ over shots of unshot radiance × area
  int elements_refined = 0;
  size_t gauss_seidel_matrix_bytes = 0;
};

// Gauss–Seidel keeps an N × N float matrix: beyond this many patches it
// refuses (SolveStats::converged false, iterations 0).
inline constexpr size_t kMaxGaussSeidelPatches = 8192;

SolveStats solve(RadiosityMesh& mesh, const Accel* accel, const SolverOptions& options);

// Cohen et al. 1988's ambient term: the unshot radiance averaged by area,
// times the interreflection factor 1 / (1 − ρ_average). Added as ρ_e ×
// ambient to each element for display; zero once everything is shot.
Vec3 ambient_radiance(const RadiosityMesh& mesh);

// The unshot power over the power put in: emitted, plus the first
// reflection of point, spot and directional lights (sum of channels); 0
// without either.
float unshot_fraction(const RadiosityMesh& mesh);

}  // namespace candela::gi::radiosity
