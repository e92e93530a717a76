// Texture object entry points (OpenGL 1.5 spec §3.8.12, §2.7 for
// glActiveTexture): glGenTextures, glBindTexture, glDeleteTextures,
// glIsTexture, glPrioritizeTextures, glAreTexturesResident and
// glActiveTexture(ARB). The work is in texture_objects.cpp. glGenTextures,
// glDeleteTextures, glIsTexture and glAreTexturesResident are never
// compiled into display lists (§5.4); the others are.
#include <algorithm>
#include <vector>

#include "gl/dispatch.hpp"
#include "gl/texture_objects.hpp"

namespace candela::gl {
namespace {

void prioritize_textures(Context& c, const std::vector<GLuint>& names,
                         const std::vector<float>& priorities) {
  if (reject_inside_begin_end(c)) return;
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == 0) continue;
    const auto found = c.textures.named.find(names[i]);
    if (found == c.textures.named.end()) continue;
    const float p = priorities[i];
    found->second->parameters.priority = p >= 1.0f ? 1.0f : (p > 0.0f ? p : 0.0f);
  }
}

// Every texture is resident (Candela has one memory); GL_TRUE without
// writing `residences`, as Mesa, unless a name is not a texture.
GLboolean are_textures_resident(Context& c, GLsizei n, const GLuint* names) {
  if (reject_inside_begin_end(c)) return GL_FALSE;
  if (n < 0) return record_error(c, GL_INVALID_VALUE), GL_FALSE;
  if (!names) return GL_FALSE;
  for (GLsizei i = 0; i < n; ++i)
    if (!is_texture(c, names[i])) return record_error(c, GL_INVALID_VALUE), GL_FALSE;
  return GL_TRUE;
}

void active_texture(Context& c, GLenum texture) {
  if (reject_inside_begin_end(c)) return;
  if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + pipeline::kMaxTextureUnits)
    return record_error(c, GL_INVALID_ENUM);
  c.active_texture = texture;
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glGenTextures(GLsizei n, GLuint* textures) {
  with_context([=](Context& c) { gen_textures(c, n, textures); });
}
void glBindTexture(GLenum target, GLuint texture) {
  submit([=](Context& c) { bind_texture(c, target, texture); });
}
void glDeleteTextures(GLsizei n, const GLuint* textures) {
  with_context([=](Context& c) { delete_textures(c, n, textures); });
}
GLboolean glIsTexture(GLuint texture) {
  GLboolean result = GL_FALSE;
  with_context([&](Context& c) {
    if (reject_inside_begin_end(c)) return;
    result = is_texture(c, texture) ? GL_TRUE : GL_FALSE;
  });
  return result;
}
void glPrioritizeTextures(GLsizei n, const GLuint* textures, const GLclampf* priorities) {
  Context* context = entry_context();
  if (!context) return;
  if (n < 0) return submit([](Context& c) { record_error(c, GL_INVALID_VALUE); });
  if (!textures || !priorities) return;
  std::vector<GLuint> names(textures, textures + n);
  std::vector<float> values(priorities, priorities + n);
  submit([names = std::move(names), values = std::move(values)](Context& c) {
    prioritize_textures(c, names, values);
  });
}
GLboolean glAreTexturesResident(GLsizei n, const GLuint* textures, GLboolean* residences) {
  static_cast<void>(residences);
  GLboolean result = GL_FALSE;
  with_context([&](Context& c) { result = are_textures_resident(c, n, textures); });
  return result;
}
void glActiveTexture(GLenum texture) {
  submit([=](Context& c) { active_texture(c, texture); });
}
void glActiveTextureARB(GLenum texture) {
  glActiveTexture(texture);
}

}  // extern "C"
