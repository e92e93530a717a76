// Form factors between a differential area and a polygon: the exact
// unoccluded value by Lambert's contour integral (Nusselt's analog; Cohen &
// Wallace, "Radiosity and Realistic Image Synthesis" 1993, §4.3.1), and the
// ray-cast estimate with visibility of Wallace, Elmquist & Haines, "A Ray
// Tracing Algorithm for Progressive Radiosity" (SIGGRAPH 1989): the source
// area split into n pieces, each treated as a small disk facing the
// receiver, every piece's visibility tested by a shadow ray on the BVH.
//
// Consumes: a receiving point with its unit normal, a source triangle (world
//   space, counter-clockwise; its front is where its normal points), and for
//   the ray-cast estimate the scene's acceleration structure (may be null:
//   no occlusion) and the number of samples.
// Produces: F(dA → A), the fraction of the energy leaving dA diffusely that
//   arrives at A; in [0, 1]; 0 for non-finite or degenerate input.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/vec.hpp"
#include "gi/raytrace/accel.hpp"

namespace candela::gi::radiosity {

// Lambert's formula F = 1/(2π) Σ γ_k n·(R_k × R_{k+1})/|R_k × R_{k+1}|, γ_k the
// angle the edge k subtends at the point. Exact for a polygon wholly above
// the point's tangent plane (no horizon clipping); counter-clockwise or
// clockwise as seen from the point gives the same value (absolute value).
float point_to_polygon_form_factor(Vec3 point, Vec3 normal, std::span<const Vec3> polygon);

struct SourceTriangle {
  Vec3 a, b, c;
};

// The unoccluded factor of the part of the source above the receiver's
// tangent plane, exactly (Lambert's formula after clipping), times the
// visible fraction: Wallace et al.'s sum Σ cosθ_r cosθ_s ΔA / (π r² + ΔA)
// over `samples` (rounded up to a square grid) stratified points of the
// source, ΔA = area / samples, of the visible points over all of them. The
// exact factor keeps nearby sources right, where Wallace's disk
// approximation alone errs by percents; the rays bring the occlusion. With
// no accel, the unoccluded value. Only the source's front emits.
// Shadow rays run from the receiver (lifted by `offset` along its normal)
// to each sample (lifted along the source's normal), so the source itself
// never occludes.
// factor_per_sample > 0 casts fewer rays where the source is small in the
// receiver's view: about one per factor_per_sample of the unoccluded factor,
// at least one and at most `samples` — the adaptive source sampling of
// Wallace et al. (§4), which subdivide a source only while its pieces'
// factors are large. The visibility error then stays near
// factor_per_sample per receiver while far, small sources cost one ray.
float ray_cast_form_factor(const Accel* accel, Vec3 point, Vec3 normal,
                           const SourceTriangle& source, int samples, float offset,
                           float factor_per_sample = 0.0f);

// The part of a convex polygon on the front of the plane through `point`
// with normal `normal` (Sutherland–Hodgman against one plane).
std::vector<Vec3> clip_to_hemisphere(std::span<const Vec3> polygon, Vec3 point, Vec3 normal);

// The uniformly distributed point of a triangle for (u, v) in [0, 1)²
// (the square-root warp: Shirley, "Nonuniform random point sets via
// warping", Graphics Gems III, 1992).
Vec3 triangle_point(const SourceTriangle& t, float u, float v);

}  // namespace candela::gi::radiosity
