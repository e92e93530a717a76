#include "gl/pixel_transfer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "gl/pixel_transfer_ops.hpp"

namespace candela::gl {
namespace {

// A packed type (table 3.8): total bytes and field widths, most
// significant field first as the name lists them.
struct PackedType {
  GLenum type;
  int bytes;
  std::array<int, 4> widths;
  int fields;
  bool reversed;
};

constexpr std::array kPackedTypes{
    PackedType{GL_UNSIGNED_BYTE_3_3_2, 1, {3, 3, 2, 0}, 3, false},
    PackedType{GL_UNSIGNED_BYTE_2_3_3_REV, 1, {2, 3, 3, 0}, 3, true},
    PackedType{GL_UNSIGNED_SHORT_5_6_5, 2, {5, 6, 5, 0}, 3, false},
    PackedType{GL_UNSIGNED_SHORT_5_6_5_REV, 2, {5, 6, 5, 0}, 3, true},
    PackedType{GL_UNSIGNED_SHORT_4_4_4_4, 2, {4, 4, 4, 4}, 4, false},
    PackedType{GL_UNSIGNED_SHORT_4_4_4_4_REV, 2, {4, 4, 4, 4}, 4, true},
    PackedType{GL_UNSIGNED_SHORT_5_5_5_1, 2, {5, 5, 5, 1}, 4, false},
    PackedType{GL_UNSIGNED_SHORT_1_5_5_5_REV, 2, {1, 5, 5, 5}, 4, true},
    PackedType{GL_UNSIGNED_INT_8_8_8_8, 4, {8, 8, 8, 8}, 4, false},
    PackedType{GL_UNSIGNED_INT_8_8_8_8_REV, 4, {8, 8, 8, 8}, 4, true},
    PackedType{GL_UNSIGNED_INT_10_10_10_2, 4, {10, 10, 10, 2}, 4, false},
    PackedType{GL_UNSIGNED_INT_2_10_10_10_REV, 4, {2, 10, 10, 10}, 4, true},
};

const PackedType* find_packed(GLenum type) {
  for (const PackedType& p : kPackedTypes)
    if (p.type == type) return &p;
  return nullptr;
}

int scalar_type_bytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
      return 1;
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
      return 2;
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT:
      return 4;
    default:
      return 0;
  }
}

int component_count(GLenum format) {
  switch (format) {
    case GL_RGBA:
    case GL_BGRA:
      return 4;
    case GL_RGB:
    case GL_BGR:
      return 3;
    case GL_LUMINANCE_ALPHA:
      return 2;
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_ALPHA:
    case GL_LUMINANCE:
    case GL_DEPTH_COMPONENT:
    case GL_COLOR_INDEX:
    case GL_STENCIL_INDEX:
      return 1;
    default:
      return 0;
  }
}

// Whether Mesa converts this buffer's pixels to `type` through float
// values (then Candela reads float samples) or from the stored integers
// (then integer samples, with exact unorm conversions). Found by OSMesa
// probes of 300 pixels × every type per buffer format: float buffers
// always; RGB565 except into bytes (GL_UNSIGNED_BYTE and the 8_8_8_8
// types replicate its bits, every other type gets the float conversion of
// c / 31); the 8-bit layouts other than RGBA into the 10_10_10_2 types.
bool reads_through_float(pipeline::ColorFormat format, GLenum type) {
  using pipeline::ColorFormat;
  const bool byte_type = type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_INT_8_8_8_8 ||
                         type == GL_UNSIGNED_INT_8_8_8_8_REV;
  const bool ten_bit_type =
      type == GL_UNSIGNED_INT_10_10_10_2 || type == GL_UNSIGNED_INT_2_10_10_10_REV;
  switch (format) {
    case ColorFormat::kRgbaFloat:
    case ColorFormat::kRgbFloat:
      return true;
    case ColorFormat::kRgb565:
      return !byte_type;
    case ColorFormat::kBgra8:
    case ColorFormat::kArgb8:
    case ColorFormat::kRgb8:
    case ColorFormat::kBgr8:
      return ten_bit_type;
    default:
      return false;
  }
}

// One component as read: its value and, from an integer colour buffer or
// the depth buffer, the stored integer and its width, so that integer types
// get Mesa's exact unorm → unorm conversion rather than a float round trip.
struct Sample {
  float value = 0.0f;
  int bits = 0;  // 0: a float value only (a float buffer, luminance)
  uint32_t raw = 0;
  bool depth = false;
};

// Float → integer component of a depth sample (spec §2.14.9 / table 2.9
// inverted; signed types map [−1,1] to [−(2^(b−1) − 1), 2^(b−1) − 1]),
// rounding to nearest.
double quantise(float value, double max, bool is_signed) {
  double v = std::isnan(value) ? 0.0 : static_cast<double>(value);
  v = std::clamp(v, is_signed ? -1.0 : 0.0, 1.0);
  return std::round(v * max);
}

// A float colour component in [0, 1] as an m-bit integer, as Mesa packs
// it: _mesa_float_to_unorm, round to nearest even of v · (2^m − 1) in
// float, the result cut to m bits (so 1.0 as GL_UNSIGNED_INT is 2^32 and
// reads 0, as Mesa's does); the packed types (table 3.8) instead add 0.5
// in float and truncate (OSMesa probe from a float buffer, 300 pixels ×
// every type: identical).
uint32_t float_to_integer(float value, int m, bool packed) {
  const auto max = static_cast<float>((uint64_t{1} << m) - 1);
  const float scaled = value * max;
  const auto rounded =
      packed ? static_cast<int64_t>(scaled + 0.5f)  // NOLINT(bugprone-incorrect-roundings): Mesa's
             : static_cast<int64_t>(std::nearbyint(scaled));
  return static_cast<uint32_t>(static_cast<uint64_t>(rounded) & ((uint64_t{1} << m) - 1));
}

// An n-bit unorm value as an m-bit one, as Mesa's _mesa_unorm_to_unorm:
// widening replicates the bits (0xAB → 0xABAB), narrowing rounds.
uint32_t unorm_to_unorm(uint32_t x, int n, int m) {
  if (m == n) return x;
  if (m < n) {
    uint64_t max_n = (uint64_t{1} << n) - 1, max_m = (uint64_t{1} << m) - 1;
    return static_cast<uint32_t>((x * max_m + max_n / 2) / max_n);
  }
  uint64_t result = 0;
  for (int shift = m - n; shift > -n; shift -= n)
    result |= shift >= 0 ? uint64_t{x} << shift : uint64_t{x} >> -shift;
  return static_cast<uint32_t>(result & ((uint64_t{1} << m) - 1));
}

uint32_t to_unsigned(const Sample& s, int m, bool packed = false) {
  if (s.bits > 0) return unorm_to_unorm(s.raw, s.bits, m);
  return float_to_integer(s.value, m, packed);
}

// A component as a signed integer of m bits: a colour's unorm value
// becomes snorm as Mesa's _mesa_unorm_to_snorm (the m − 1 bit unorm, bits
// replicated: 0xD9 as GL_INT is 0x6CECECEC); a float colour, already in
// [0, 1], as _mesa_float_to_snorm (round to nearest even in float).
// The m-bit two's complement pattern, as an unsigned value (the caller
// stores its low m bits).
uint32_t to_signed(const Sample& s, int m) {
  const auto max = static_cast<uint64_t>((uint64_t{1} << (m - 1)) - 1);
  if (s.depth)
    return static_cast<uint32_t>(static_cast<int64_t>(quantise(s.value, double(max), true)));
  if (s.bits > 0) return unorm_to_unorm(s.raw, s.bits, m - 1);
  // 1.0 as GL_INT is 2^31 in float, stored as 0x80000000, as Mesa's.
  return static_cast<uint32_t>(
      static_cast<int64_t>(std::nearbyint(s.value * static_cast<float>(max))));
}

// The components of `format`, in memory order, from the pixel's RGBA
// samples. Luminance is R + G + B clamped to [0, 1] (spec §4.3.2, Mesa).
int components_of(GLenum format, const std::array<Sample, 4>& c, std::array<Sample, 4>& out) {
  auto luminance = [&] {
    return Sample{std::clamp(c[0].value + c[1].value + c[2].value, 0.0f, 1.0f)};
  };
  switch (format) {
    case GL_RGBA:
      out = c;
      return 4;
    case GL_BGRA:
      out = {c[2], c[1], c[0], c[3]};
      return 4;
    case GL_RGB:
      out = {c[0], c[1], c[2], {}};
      return 3;
    case GL_BGR:
      out = {c[2], c[1], c[0], {}};
      return 3;
    case GL_RED:
      out[0] = c[0];
      return 1;
    case GL_GREEN:
      out[0] = c[1];
      return 1;
    case GL_BLUE:
      out[0] = c[2];
      return 1;
    case GL_ALPHA:
      out[0] = c[3];
      return 1;
    case GL_LUMINANCE:
      out[0] = luminance();
      return 1;
    case GL_LUMINANCE_ALPHA:
      out[0] = luminance();
      out[1] = c[3];
      return 2;
    default:
      return 0;
  }
}

// A float buffer is read clamped to [0, 1] (NaN as 0), as Mesa's OSMesa
// does (its visual is not a float one, so GL_FIXED_ONLY read clamping
// clamps). A channel the buffer lacks reads as 1: the largest integer of
// an integer buffer (GL_UNSIGNED_INT 0xFFFFFFFF), the float 1.0 of a float
// one (which GL_UNSIGNED_INT turns into 0, as Mesa).
std::array<Sample, 4> read_samples(const pipeline::ColorTarget& target, int x, int y,
                                   bool through_float) {
  Vec4 color = pipeline::read_color(target, x, y);
  const std::array<int, 4> bits =
      through_float ? std::array<int, 4>{0, 0, 0, 0} : pipeline::color_channel_bits(target.format);
  std::array<Sample, 4> samples;
  for (size_t i = 0; i < 4; ++i) {
    Sample& s = samples[i];
    const float value = color[static_cast<int>(i)];
    s.value = value > 0.0f ? std::min(value, 1.0f) : 0.0f;
    s.bits = bits[i] > 0 ? bits[i] : bits[0];
    if (s.bits > 0)
      s.raw =
          bits[i] > 0
              ? static_cast<uint32_t>(std::lround(value * static_cast<float>((1u << s.bits) - 1)))
              : (1u << s.bits) - 1;
  }
  return samples;
}

Sample read_depth_sample(const pipeline::DepthTarget& depth, int x, int y) {
  Sample s;
  s.value = pipeline::read_depth(depth, x, y);
  s.bits = depth.bits;
  s.depth = true;
  s.raw = depth.values[static_cast<size_t>(y) * static_cast<size_t>(depth.width) +
                       static_cast<size_t>(x)];
  return s;
}

void store_scalar(unsigned char* p, GLenum type, const Sample& sample, bool swap) {
  unsigned char bytes[4];
  int size = scalar_type_bytes(type);
  float value = sample.value;
  switch (type) {
    case GL_UNSIGNED_BYTE:
      bytes[0] = static_cast<uint8_t>(to_unsigned(sample, 8));
      break;
    case GL_BYTE:
      bytes[0] = static_cast<uint8_t>(to_signed(sample, 8));
      break;
    case GL_UNSIGNED_SHORT: {
      auto v = static_cast<uint16_t>(to_unsigned(sample, 16));
      std::memcpy(bytes, &v, 2);
      break;
    }
    case GL_SHORT: {
      auto v = static_cast<uint16_t>(to_signed(sample, 16));
      std::memcpy(bytes, &v, 2);
      break;
    }
    case GL_UNSIGNED_INT: {
      uint32_t v = to_unsigned(sample, 32);
      std::memcpy(bytes, &v, 4);
      break;
    }
    case GL_INT: {
      uint32_t v = to_signed(sample, 32);
      std::memcpy(bytes, &v, 4);
      break;
    }
    default:  // GL_FLOAT
      std::memcpy(bytes, &value, 4);
      break;
  }
  if (swap) std::reverse(bytes, bytes + size);
  std::memcpy(p, bytes, static_cast<size_t>(size));
}

void store_packed(unsigned char* p, const PackedType& packed, const std::array<Sample, 4>& values,
                  bool swap) {
  uint32_t word = 0;
  int shift = 0;
  // Fields from the least significant end: the last listed field, or the
  // first component for the _REV types.
  for (int f = packed.fields - 1; f >= 0; --f) {
    int width = packed.widths[static_cast<size_t>(f)];
    int component = packed.reversed ? packed.fields - 1 - f : f;
    Sample sample = values[static_cast<size_t>(component)];
    // Mesa packs the types of fields up to 8 bits from bytes: a 16-bit
    // value is first rounded to 8 bits (OSMesa probe: GL_UNSIGNED_SHORT_5_5_5_1
    // from a 16-bit buffer, 7 of 384 channels differ otherwise).
    const int widest = *std::max_element(packed.widths.begin(), packed.widths.end());
    if (widest <= 8 && sample.bits > 8) {
      sample.raw = unorm_to_unorm(sample.raw, sample.bits, 8);
      sample.bits = 8;
    }
    // GL_UNSIGNED_INT_8_8_8_8[_REV] are bytes to Mesa: rounded as GL_UNSIGNED_BYTE.
    uint32_t q = to_unsigned(sample, width, width != 8);
    word |= q << shift;
    shift += width;
  }
  unsigned char bytes[4];
  if (packed.bytes == 1) {
    bytes[0] = static_cast<uint8_t>(word);
  } else if (packed.bytes == 2) {
    auto v = static_cast<uint16_t>(word);
    std::memcpy(bytes, &v, 2);
  } else {
    std::memcpy(bytes, &word, 4);
  }
  if (swap) std::reverse(bytes, bytes + packed.bytes);
  std::memcpy(p, bytes, static_cast<size_t>(packed.bytes));
}

// Transferred values carry no stored integer: they convert as floats.
std::array<Sample, 4> float_samples(const Vec4& color) {
  return {Sample{color.x}, Sample{color.y}, Sample{color.z}, Sample{color.w}};
}

// A stencil index as `type`, as Mesa's _mesa_pack_stencil_span stores it
// (GL_BYTE keeps the low 7 bits; OSMesa probe, pixel_maps_state.c).
void store_stencil(unsigned char* p, GLenum type, uint32_t index, bool swap) {
  unsigned char bytes[4];
  const int size = scalar_type_bytes(type);
  switch (type) {
    case GL_UNSIGNED_BYTE:
      bytes[0] = static_cast<uint8_t>(index);
      break;
    case GL_BYTE:
      bytes[0] = static_cast<uint8_t>(index & 0x7Fu);
      break;
    case GL_UNSIGNED_SHORT:
    case GL_SHORT: {
      auto v = static_cast<uint16_t>(index);
      std::memcpy(bytes, &v, 2);
      break;
    }
    case GL_FLOAT: {
      auto v = static_cast<float>(index);
      std::memcpy(bytes, &v, 4);
      break;
    }
    default:  // GL_UNSIGNED_INT, GL_INT
      std::memcpy(bytes, &index, 4);
      break;
  }
  if (swap) std::reverse(bytes, bytes + size);
  std::memcpy(p, bytes, static_cast<size_t>(size));
}

// The part of a request inside the framebuffer: request columns [i_begin,
// i_end) and rows [j_begin, j_end), in 64 bits (x + width may overflow).
struct ReadSpan {
  int64_t i_begin, i_end, j_begin, j_end;
};
ReadSpan inside_framebuffer(const pipeline::Framebuffer& framebuffer, const ReadRequest& r) {
  const raster::PixelRect bounds = framebuffer.bounds();
  return {std::max<int64_t>(0, int64_t{bounds.x_begin} - r.x),
          std::min<int64_t>(r.width, int64_t{bounds.x_end} - r.x),
          std::max<int64_t>(0, int64_t{bounds.y_begin} - r.y),
          std::min<int64_t>(r.height, int64_t{bounds.y_end} - r.y)};
}

// GL_STENCIL_INDEX: each row's indices through the stencil transfer (in 8
// bits, as Mesa's), then stored; GL_BITMAP stores a 1 for a non-zero index,
// each byte of the row cleared when its first bit is written.
void pack_stencil(const pipeline::Framebuffer& framebuffer, const ReadRequest& r,
                  const PixelStoreModes& modes, void* pixels, const PixelTransferState& transfer) {
  const ReadSpan span = inside_framebuffer(framebuffer, r);
  const pipeline::StencilTarget& stencil = framebuffer.stencil;
  const PixelLayout layout = pixel_layout(r.format, r.type, r.width, modes);
  auto* bytes = static_cast<unsigned char*>(pixels);
  std::vector<uint32_t> row;
  for (int64_t j = span.j_begin; j < span.j_end; ++j) {
    const auto y = static_cast<size_t>(r.y + j);
    row.clear();
    for (int64_t i = span.i_begin; i < span.i_end; ++i)
      row.push_back(
          stencil.values[y * static_cast<size_t>(stencil.width) + static_cast<size_t>(r.x + i)]);
    transfer_stencil(transfer, row, 8);
    for (int64_t i = span.i_begin; i < span.i_end; ++i) {
      const uint32_t index = row[static_cast<size_t>(i - span.i_begin)];
      if (r.type == GL_BITMAP) {
        const BitAddress a =
            bitmap_address(modes, r.width, static_cast<int>(j), static_cast<int>(i));
        const bool first_bit = i == span.i_begin || a.bit == (modes.lsb_first ? 0 : 7);
        if (first_bit) bytes[a.byte] = 0;
        if (index != 0) bytes[a.byte] = static_cast<uint8_t>(bytes[a.byte] | (1u << a.bit));
        continue;
      }
      store_stencil(bytes + layout.first_pixel + static_cast<size_t>(j) * layout.row_stride +
                        static_cast<size_t>(i) * layout.bytes_per_element,
                    r.type, index, modes.swap_bytes);
    }
  }
}

}  // namespace

const PackedTypeFields* packed_type_fields(GLenum type) {
  static constexpr auto kFields = [] {
    std::array<PackedTypeFields, kPackedTypes.size()> fields{};
    for (size_t i = 0; i < kPackedTypes.size(); ++i) {
      const PackedType& p = kPackedTypes[i];
      fields[i] = {p.type, p.bytes, p.widths, p.fields, p.reversed};
    }
    return fields;
  }();
  for (const PackedTypeFields& p : kFields)
    if (p.type == type) return &p;
  return nullptr;
}

int scalar_type_size(GLenum type) {
  return scalar_type_bytes(type);
}

int format_components(GLenum format) {
  return component_count(format);
}

GLenum validate_read(const Context& context, const ReadRequest& r) {
  if (r.width < 0 || r.height < 0) return GL_INVALID_VALUE;
  int components = component_count(r.format);
  const PackedType* packed = find_packed(r.type);
  if (components == 0) return GL_INVALID_ENUM;
  const bool index_format = r.format == GL_COLOR_INDEX || r.format == GL_STENCIL_INDEX;
  if (r.type == GL_BITMAP ? !index_format : !packed && scalar_type_bytes(r.type) == 0)
    return GL_INVALID_ENUM;
  if (packed) {
    bool rgb = r.format == GL_RGB;  // table 3.8: the 3-field types match RGB only, not BGR
    bool rgba = r.format == GL_RGBA || r.format == GL_BGRA;
    if (!(packed->fields == 3 ? rgb : rgba)) return GL_INVALID_OPERATION;
  }
  if (r.format == GL_COLOR_INDEX) return GL_INVALID_OPERATION;  // an RGBA context has no indices
  if (r.format == GL_STENCIL_INDEX)
    return context.framebuffer.stencil.bits == 0 ? GLenum{GL_INVALID_OPERATION}
                                                 : GLenum{GL_NO_ERROR};
  if (r.format == GL_DEPTH_COMPONENT) {
    if (context.framebuffer.depth.bits == 0) return GL_INVALID_OPERATION;
  } else if (context.state.pixel.read_buffer == GL_NONE) {
    return GL_INVALID_OPERATION;
  }
  return GL_NO_ERROR;
}

BitAddress bitmap_address(const PixelStoreModes& modes, int width, int row, int column) {
  const size_t row_pixels = static_cast<size_t>(modes.row_length > 0 ? modes.row_length : width);
  const size_t alignment_bits = 8 * static_cast<size_t>(modes.alignment);
  const size_t row_bytes =
      (row_pixels + alignment_bits - 1) / alignment_bits * static_cast<size_t>(modes.alignment);
  const size_t bit_index = static_cast<size_t>(modes.skip_pixels) + static_cast<size_t>(column);
  const int bit_in_byte = static_cast<int>(bit_index % 8);
  return {
      (static_cast<size_t>(modes.skip_rows) + static_cast<size_t>(row)) * row_bytes + bit_index / 8,
      modes.lsb_first ? bit_in_byte : 7 - bit_in_byte};
}

PixelLayout pixel_layout(GLenum format, GLenum type, GLsizei width, const PixelStoreModes& modes) {
  PixelLayout layout;
  if (const PackedType* packed = find_packed(type)) {
    layout.bytes_per_element = static_cast<size_t>(packed->bytes);
    layout.elements_per_pixel = 1;
  } else {
    layout.bytes_per_element = static_cast<size_t>(scalar_type_bytes(type));
    layout.elements_per_pixel = component_count(format);
  }
  size_t pixel_bytes = layout.bytes_per_element * static_cast<size_t>(layout.elements_per_pixel);
  size_t row_pixels = static_cast<size_t>(modes.row_length > 0 ? modes.row_length : width);
  size_t alignment = static_cast<size_t>(modes.alignment);
  size_t row_bytes = pixel_bytes * row_pixels;
  // Elements at least as large as the alignment need no padding.
  if (layout.bytes_per_element < alignment)
    row_bytes = (row_bytes + alignment - 1) / alignment * alignment;
  layout.row_stride = row_bytes;
  layout.first_pixel = static_cast<size_t>(modes.skip_rows) * row_bytes +
                       static_cast<size_t>(modes.skip_pixels) * pixel_bytes;
  return layout;
}

void pack_pixels(const pipeline::Framebuffer& framebuffer, const ReadRequest& r,
                 const PixelStoreModes& modes, void* pixels, const PixelTransferState& transfer) {
  if (r.format == GL_STENCIL_INDEX) return pack_stencil(framebuffer, r, modes, pixels, transfer);
  PixelLayout layout = pixel_layout(r.format, r.type, r.width, modes);
  const PackedType* packed = find_packed(r.type);
  size_t pixel_bytes = layout.bytes_per_element * static_cast<size_t>(layout.elements_per_pixel);
  const ReadSpan span = inside_framebuffer(framebuffer, r);
  bool swap = modes.swap_bytes;
  const bool through_float = reads_through_float(framebuffer.color.format, r.type);
  const bool depth = r.format == GL_DEPTH_COMPONENT;
  // Decided once: a transfer that is not the identity reads each row, runs
  // it through the transfer, and converts the results as floats.
  const bool transferring =
      depth ? !depth_transfer_is_identity(transfer) : !color_transfer_is_identity(transfer);
  std::vector<Vec4> colors;
  std::vector<float> depths;
  auto* base = static_cast<unsigned char*>(pixels) + layout.first_pixel;
  for (int64_t j = span.j_begin; j < span.j_end; ++j) {
    unsigned char* row = base + static_cast<size_t>(j) * layout.row_stride;
    int y = static_cast<int>(r.y + j);
    if (transferring) {
      colors.clear();
      depths.clear();
      for (int64_t i = span.i_begin; i < span.i_end; ++i) {
        const int x = static_cast<int>(r.x + i);
        if (depth)
          depths.push_back(pipeline::read_depth(framebuffer.depth, x, y));
        else
          colors.push_back(pipeline::read_color(framebuffer.color, x, y));
      }
      transfer_depths(transfer, depths);
      transfer_colors(transfer, colors);
    }
    for (int64_t i = span.i_begin; i < span.i_end; ++i) {
      int x = static_cast<int>(r.x + i);
      const auto k_row = static_cast<size_t>(i - span.i_begin);
      unsigned char* p = row + static_cast<size_t>(i) * pixel_bytes;
      std::array<Sample, 4> values{};
      int n = 1;
      if (depth)
        values[0] = transferring ? Sample{depths[k_row], 0, 0, true}
                                 : read_depth_sample(framebuffer.depth, x, y);
      else
        n = components_of(r.format,
                          transferring ? float_samples(colors[k_row])
                                       : read_samples(framebuffer.color, x, y, through_float),
                          values);
      if (packed) {
        store_packed(p, *packed, values, swap);
        continue;
      }
      for (int k = 0; k < n; ++k)
        store_scalar(p + static_cast<size_t>(k) * layout.bytes_per_element, r.type,
                     values[static_cast<size_t>(k)], swap);
    }
  }
}

}  // namespace candela::gl
