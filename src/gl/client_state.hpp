// The GL client state (spec §6.1.14, "client" attributes): vertex arrays and
// pixel storage modes, saved by glPushClientAttrib.
#pragma once

#include <cstdint>
#include <vector>

#include "gl/gl_headers.hpp"
#include "pipeline/vertex.hpp"

namespace candela::gl {

// One client-side array (glVertexPointer and friends, spec §2.8).
struct ArrayPointer {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;
  const void* pointer = nullptr;
};

// GL_CLIENT_VERTEX_ARRAY_BIT.
struct VertexArrayState {
  ArrayPointer vertex;
  ArrayPointer normal{false, 3, GL_FLOAT, 0, nullptr};
  ArrayPointer color;
  std::array<ArrayPointer, pipeline::kMaxTextureUnits> texcoord;
  ArrayPointer edge_flag{false, 1, GL_UNSIGNED_BYTE, 0, nullptr};
  ArrayPointer secondary_color{false, 3, GL_FLOAT, 0, nullptr};  // GL 1.4 glSecondaryColorPointer
  ArrayPointer fog_coord{false, 1, GL_FLOAT, 0, nullptr};        // GL 1.4 glFogCoordPointer
  // glIndexPointer: colour indices, read by nothing in an RGBA context.
  ArrayPointer index{false, 1, GL_FLOAT, 0, nullptr};
  GLenum client_active_texture = GL_TEXTURE0;
};

// glPixelStore parameters for one direction (spec §3.6.1, table 3.1).
struct PixelStoreModes {
  bool swap_bytes = false;
  bool lsb_first = false;
  GLint row_length = 0;
  GLint skip_rows = 0;
  GLint skip_pixels = 0;
  GLint alignment = 4;
  GLint image_height = 0;
  GLint skip_images = 0;
};

// GL_CLIENT_PIXEL_STORE_BIT.
struct PixelStoreState {
  PixelStoreModes pack;
  PixelStoreModes unpack;
};

// Vertices read out of the client arrays for one draw (vertex_array_fetch.hpp),
// with a mask of the attributes that came from arrays (kFrom*Array bits).
struct GatheredVertices {
  uint32_t from_arrays = 0;
  std::vector<pipeline::VertexInput> vertices;  // empty when the vertex array is disabled
};

struct ClientState {
  VertexArrayState arrays;
  PixelStoreState pixel_store;
};

}  // namespace candela::gl
