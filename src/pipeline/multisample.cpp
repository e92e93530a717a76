#include "pipeline/multisample.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace candela::pipeline {
namespace {

// In sixteenths of a pixel from the bottom-left corner.
constexpr std::array<Vec2, 4> kPattern4 = {Vec2{6 / 16.0f, 2 / 16.0f}, Vec2{14 / 16.0f, 6 / 16.0f},
                                           Vec2{2 / 16.0f, 10 / 16.0f},
                                           Vec2{10 / 16.0f, 14 / 16.0f}};
constexpr std::array<Vec2, 8> kPattern8 = {
    Vec2{9 / 16.0f, 5 / 16.0f},   Vec2{7 / 16.0f, 11 / 16.0f}, Vec2{13 / 16.0f, 9 / 16.0f},
    Vec2{5 / 16.0f, 3 / 16.0f},   Vec2{3 / 16.0f, 13 / 16.0f}, Vec2{1 / 16.0f, 7 / 16.0f},
    Vec2{11 / 16.0f, 15 / 16.0f}, Vec2{15 / 16.0f, 1 / 16.0f}};

// The largest stored integer of each channel (0: float or absent).
std::array<float, 4> unorm_maxima(ColorFormat format) {
  std::array<float, 4> maxima{};
  if (is_float_format(format)) return maxima;
  const std::array<int, 4> bits = color_channel_bits(format);
  for (size_t c = 0; c < 4; ++c)
    maxima[c] = bits[c] > 0 ? static_cast<float>((1u << bits[c]) - 1u) : 0.0f;
  return maxima;
}

float channel(const Vec4& v, size_t c) {
  return c == 0 ? v.x : c == 1 ? v.y : c == 2 ? v.z : v.w;
}

// The resolved value of one channel: the samples' stored integers averaged
// with rounding half up, or the float average.
float average_channel(const std::array<Vec4, kMaxSamples>& values, int samples, size_t c,
                      float maximum) {
  if (maximum == 0.0f) {
    float sum = 0.0f;
    for (int s = 0; s < samples; ++s) sum += channel(values[static_cast<size_t>(s)], c);
    return sum / static_cast<float>(samples);
  }
  long sum = 0;
  for (int s = 0; s < samples; ++s)
    sum += std::lrint(channel(values[static_cast<size_t>(s)], c) * maximum);
  const auto rounded_mean = (sum + samples / 2) / samples;  // integer, as Mesa's resolve
  return static_cast<float>(rounded_mean) / maximum;
}

void copy_rows(const ColorTarget& from, const ColorTarget& to, raster::PixelRect rect) {
  const ColorSpanWriter write = color_span_writer(to.format, {true, true, true, true});
  SpanColors colors;
  for (int y = rect.y_begin; y < rect.y_end; ++y)
    for (int x0 = rect.x_begin; x0 < rect.x_end; x0 += kMaxSpanPixels) {
      const int count = std::min(kMaxSpanPixels, rect.x_end - x0);
      for (int i = 0; i < count; ++i) {
        const Vec4 v = read_color(from, x0 + i, y);
        const auto k = static_cast<size_t>(i);
        colors.r[k] = v.x, colors.g[k] = v.y, colors.b[k] = v.z, colors.a[k] = v.w;
      }
      const uint64_t all = count >= 64 ? ~uint64_t{0} : (uint64_t{1} << count) - 1;
      write(to, y, x0, count, all, colors, {true, true, true, true});
    }
}

}  // namespace

std::span<const Vec2> sample_positions(int samples) {
  if (samples == 4) return kPattern4;
  if (samples == 8) return kPattern8;
  return {};
}

void SampleBuffers::resize(const Framebuffer& framebuffer, int samples) {
  color_memory_.clear();
  colors_.clear();
  extras_.clear();
  samples_ = samples > 1 && is_supported_sample_count(samples) ? samples : 0;
  if (samples_ == 0 || framebuffer.color.pixels == nullptr) return;
  const ColorTarget& main = framebuffer.color;
  const size_t bytes = static_cast<size_t>(main.width) * static_cast<size_t>(main.height) *
                       static_cast<size_t>(bytes_per_pixel(main.format));
  color_memory_.resize(static_cast<size_t>(samples_));
  for (std::vector<unsigned char>& memory : color_memory_) {
    memory.assign(bytes, 0);
    ColorTarget target{memory.data(), main.width, main.height, main.width, true, main.format};
    copy_rows(main, target, framebuffer.bounds());
    colors_.push_back(target);
  }
  for (int s = 1; s < samples_; ++s) {
    Framebuffer extra{colors_[static_cast<size_t>(s)], framebuffer.depth, framebuffer.stencil,
                      nullptr};
    extras_.push_back(std::move(extra));
  }
}

void resolve_samples(const SampleBuffers& samples, const ColorTarget& resolved,
                     raster::PixelRect rect) {
  if (!samples.active() || resolved.pixels == nullptr) return;
  rect = raster::intersect(rect, raster::pixel_rect_of_size(resolved.width, resolved.height));
  const int n = samples.samples();
  const std::array<float, 4> maxima = unorm_maxima(resolved.format);
  const ColorSpanWriter write = color_span_writer(resolved.format, {true, true, true, true});
  SpanColors colors;
  std::array<Vec4, kMaxSamples> values{};
  for (int y = rect.y_begin; y < rect.y_end; ++y)
    for (int x0 = rect.x_begin; x0 < rect.x_end; x0 += kMaxSpanPixels) {
      const int count = std::min(kMaxSpanPixels, rect.x_end - x0);
      for (int i = 0; i < count; ++i) {
        for (int s = 0; s < n; ++s)
          values[static_cast<size_t>(s)] = read_color(samples.color(s), x0 + i, y);
        const auto k = static_cast<size_t>(i);
        colors.r[k] = average_channel(values, n, 0, maxima[0]);
        colors.g[k] = average_channel(values, n, 1, maxima[1]);
        colors.b[k] = average_channel(values, n, 2, maxima[2]);
        colors.a[k] = average_channel(values, n, 3, maxima[3]);
      }
      const uint64_t all = count >= 64 ? ~uint64_t{0} : (uint64_t{1} << count) - 1;
      write(resolved, y, x0, count, all, colors, {true, true, true, true});
    }
}

void clear_samples(SampleBuffers& samples, Framebuffer& framebuffer, const ClearRequest& request) {
  clear_framebuffer(framebuffer, request);
  if (!samples.active()) return;
  if (request.color) {
    Framebuffer sample0{samples.color(0), {}, {}, nullptr};
    ClearRequest color_only = request;
    color_only.depth = color_only.stencil = false;
    clear_framebuffer(sample0, color_only);
  }
  for (int s = 1; s < samples.samples(); ++s) clear_framebuffer(samples.extra(s), request);
}

void broadcast_color_to_samples(SampleBuffers& samples, const ColorTarget& resolved,
                                raster::PixelRect rect) {
  if (!samples.active()) return;
  rect = raster::intersect(rect, raster::pixel_rect_of_size(resolved.width, resolved.height));
  for (int s = 0; s < samples.samples(); ++s) copy_rows(resolved, samples.color(s), rect);
}

uint32_t sample_coverage_mask(float value, bool invert, int samples) {
  const float clamped = std::clamp(std::isnan(value) ? 0.0f : value, 0.0f, 1.0f);
  const auto covered = static_cast<int>(clamped * static_cast<float>(samples));
  const uint32_t all = samples >= 32 ? ~0u : (1u << samples) - 1u;
  const uint32_t mask = covered >= 32 ? ~0u : (1u << covered) - 1u;
  return (invert ? ~mask : mask) & all;
}

}  // namespace candela::pipeline
