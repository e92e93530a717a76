// A GL context: all of its state, the framebuffer it draws into and the
// pipeline that draws. One per OSMesaCreateContext*; reached by the entry
// points through gl/dispatch.hpp, and by nothing else.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "gl/client_state.hpp"
#include "gl/display_list.hpp"
#include "gl/evaluator_state.hpp"
#include "gl/gl_headers.hpp"
#include "gl/render_mode.hpp"
#include "gl/server_state.hpp"
#include "pipeline/accum_buffer.hpp"
#include "pipeline/framebuffer.hpp"
#include "pipeline/multisample.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/vertex.hpp"

namespace candela::gl {

// What the context was created with (OSMesaCreateContextAttribs).
struct ContextConfig {
  GLenum format = OSMESA_RGBA;
  int depth_bits = 0, stencil_bits = 0, accum_bits = 0;
  int samples = 0;      // OSMESA_SAMPLES_CANDELA: 0 (single-sampled), 4 or 8
  bool srgb = false;    // OSMESA_SRGB_CANDELA: an sRGB-capable framebuffer
  bool dither = false;  // OSMESA_DITHER_CANDELA: GL_DITHER dithers
};

// Vertices between glBegin and glEnd (spec §2.6).
struct BeginEndState {
  bool active = false;  // inside glBegin … glEnd
  pipeline::Primitive primitive = pipeline::Primitive::kPoints;
  std::vector<pipeline::VertexInput> vertices;
  // glMaterial between glBegin and glEnd (begin_end.hpp): the materials the
  // primitive's vertices index (VertexInput::material); empty until the
  // first such call, so the common path carries no list.
  std::vector<pipeline::VertexMaterial> materials;
  uint16_t material = 0;            // the index the next vertex gets
  size_t vertices_at_material = 0;  // vertices.size() when `material` was set
  // The primitive is a glEvalMesh2(GL_FILL) row (gl/evaluator_grid.hpp):
  // pipeline::DrawState::evaluator_mesh.
  bool evaluator_mesh = false;
};

// A bound object's parameters as glPushAttrib(GL_TEXTURE_BIT) saw them.
struct SavedTextureParameters {
  std::weak_ptr<TextureObject> object;
  TextureParameters parameters;
};

// The attribute stacks (glPushAttrib / glPushClientAttrib).
struct AttribStackEntry {
  GLbitfield mask = 0;
  ServerState saved;
  GLuint list_base = 0;                 // GL_LIST_BIT (lives in DisplayListState)
  GLenum active_texture = GL_TEXTURE0;  // GL_TEXTURE_BIT (lives in Context)
  // GL_TEXTURE_BIT: the parameters of the objects bound at the push, per
  // unit and target (the objects live in Context::textures).
  std::vector<SavedTextureParameters> texture_parameters;
};
struct ClientAttribStackEntry {
  GLbitfield mask = 0;
  ClientState saved;
};

struct Context {
  explicit Context(const ContextConfig& context_config);

  ContextConfig config;
  GLenum error = GL_NO_ERROR;

  // The framebuffer: OSMesaMakeCurrent binds the caller's colour memory;
  // the depth buffer is ours and follows its size.
  pipeline::Framebuffer framebuffer;
  // Its samples when config.samples > 1 (framebuffer.samples points here
  // once a buffer is bound).
  pipeline::SampleBuffers sample_buffers;
  bool made_current_before = false;  // the first MakeCurrent sets the viewport
  pipeline::Pipeline pipeline;
  // The accumulation buffer (config.accum_bits > 0), sized to the
  // framebuffer on first use by glAccum / glClear (gl/api_accum.cpp).
  pipeline::AccumBuffer accum_buffer;

  ServerState state;
  ClientState client;
  MatrixStack modelview;
  MatrixStack projection{{Mat4::identity()}, kMaxProjectionStackDepth};
  std::array<MatrixStack, pipeline::kMaxTextureUnits> texture_matrices{
      {{{Mat4::identity()}, kMaxTextureStackDepth},
       {{Mat4::identity()}, kMaxTextureStackDepth},
       {{Mat4::identity()}, kMaxTextureStackDepth},
       {{Mat4::identity()}, kMaxTextureStackDepth}}};
  GLenum active_texture = GL_TEXTURE0;
  TextureObjects textures;       // gl/texture_state.hpp, gl/texture_objects.hpp
  EvaluatorMaps evaluator_maps;  // glMap1 / glMap2 (gl/evaluator_state.hpp)
  std::vector<AttribStackEntry> attrib_stack;
  std::vector<ClientAttribStackEntry> client_attrib_stack;

  BeginEndState begin_end;
  // glRenderMode with its selection and feedback state (gl/render_mode.hpp).
  RenderModeState render_mode;
  // glDrawArrays / glDrawElements executed at once gather here, so a draw
  // allocates nothing once the buffer has grown to its size.
  GatheredVertices array_scratch;
  DisplayListState lists;

  // When set, sees every draw (glEnd, glDrawArrays, …) just before the
  // pipeline does: white-box tests check what reaches the pipeline.
  std::function<void(pipeline::Primitive, std::span<const pipeline::VertexInput>)> draw_observer;
};

}  // namespace candela::gl
