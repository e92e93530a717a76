// Multisampling (OpenGL 1.5 spec §3.2.1, §4.1.3): a colour, depth and
// stencil value per sample of every pixel, each sample rasterized at its
// own position, and the colour the application sees the average of them.
//
// Consumes: a framebuffer (framebuffer.hpp) and a sample count, 4 or 8.
// Produces: the samples' buffers; each sample's view as a single-sample
//   Framebuffer the fragment stage draws into unchanged; the resolve (the
//   average of the samples) into the framebuffer's own colour.
//
// How a draw reaches the samples (raster.cpp): the scene's triangles are
// rasterized once per sample, their edge functions and depth plane moved to
// the sample's position (coverage and depth per sample, §3.2.1), colours,
// texture coordinates and lighting evaluated at the pixel centre, once per
// fragment as a multisample GPU shades. Sample 0's depth and stencil are
// the framebuffer's own, so glReadPixels, OSMesaGetDepthBuffer and the
// rest read sample 0 without knowing of the others, and its colour is
// resolved after every scene: the application's memory always holds the
// current image.
//
// Sample positions: 4 samples at llvmpipe's (the D3D standard 4× pattern,
// what glGetMultisamplefv(GL_SAMPLE_POSITION) reports under Mesa 22.3), 8
// at the D3D standard 8× pattern; both are multiples of 1/16 pixel, exact
// in the rasterizer's 8 sub-pixel bits.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec.hpp"
#include "pipeline/framebuffer.hpp"
#include "raster/pixel_rect.hpp"

namespace candela::pipeline {

inline constexpr int kMaxSamples = 8;

// True for the sample counts a framebuffer can have: 0 or 1 (single-sampled), 4, 8.
constexpr bool is_supported_sample_count(int samples) {
  return samples == 0 || samples == 1 || samples == 4 || samples == 8;
}

// The positions of `samples` (4 or 8) samples inside a pixel, in pixels from
// its bottom-left corner (GL window coordinates); empty for other counts.
std::span<const Vec2> sample_positions(int samples);

// The samples' buffers of one framebuffer. Sample 0 borrows the
// framebuffer's depth and stencil; every sample has its own colour memory,
// in the framebuffer's colour format.
class SampleBuffers {
 public:
  // Sizes the buffers for `framebuffer` (its colour layout, depth and
  // stencil bits) with `samples` samples and sets them to the framebuffer's
  // current contents. Samples 0 or 1 frees them.
  void resize(const Framebuffer& framebuffer, int samples);

  int samples() const { return samples_; }
  bool active() const { return samples_ > 1; }
  // Sample s's colour, and for s >= 1 its depth and stencil.
  const ColorTarget& color(int s) const { return colors_[static_cast<size_t>(s)]; }
  Framebuffer& extra(int s) { return extras_[static_cast<size_t>(s - 1)]; }
  const Framebuffer& extra(int s) const { return extras_[static_cast<size_t>(s - 1)]; }

 private:
  int samples_ = 0;
  std::vector<std::vector<unsigned char>> color_memory_;
  std::vector<ColorTarget> colors_;
  std::vector<Framebuffer> extras_;  // samples 1 … samples − 1, their colour in colors_
};

// The average of the samples' colours over `rect` written to `resolved`
// (the framebuffer's own colour), rounded to nearest as Mesa's resolve
// blit does (four samples of 255, 255, 0, 0 give 128; one of four, 64).
void resolve_samples(const SampleBuffers& samples, const ColorTarget& resolved,
                     raster::PixelRect rect);

// glClear on every sample: the framebuffer (resolved colour, sample 0's depth
// and stencil) and the other samples' buffers.
void clear_samples(SampleBuffers& samples, Framebuffer& framebuffer, const ClearRequest& request);

// Copies the framebuffer's colour over `rect` into every sample, after a
// write that bypasses the pipeline (glAccum's RETURN).
void broadcast_color_to_samples(SampleBuffers& samples, const ColorTarget& resolved,
                                raster::PixelRect rect);

// glSampleCoverage's mask (§4.1.3) as Mesa builds it: the lowest
// floor(value · samples) samples, inverted on request.
uint32_t sample_coverage_mask(float value, bool invert, int samples);

// GL_SAMPLE_ALPHA_TO_COVERAGE (§4.1.3): whether sample `s` of `samples` is
// covered by a fragment of alpha `alpha`. As llvmpipe: when alpha > s /
// samples, so the first ceil(alpha · samples) samples (the spec leaves the
// mapping to the implementation, asking only that it grow with alpha).
constexpr bool alpha_covers_sample(float alpha, int s, int samples) {
  return alpha > static_cast<float>(s) / static_cast<float>(samples);
}

}  // namespace candela::pipeline
