#include "gl/display_lists.hpp"

#include <algorithm>
#include <cstring>

#include "gl/dispatch.hpp"

namespace candela::gl {
namespace {

// The first of `range` consecutive unused names: after the highest name in
// use when that fits, otherwise the first gap (Mesa's free key block search).
GLuint find_free_names(const DisplayListState& lists, GLuint range) {
  GLuint highest = 0;
  for (const auto& entry : lists.lists) highest = std::max(highest, entry.first);
  if (highest <= UINT32_MAX - range) return highest + 1;
  GLuint run_start = 1, run_length = 0;
  for (GLuint name = 1; name != 0; ++name) {  // wraps to 0 after UINT32_MAX
    if (lists.lists.contains(name)) {
      run_length = 0;
      run_start = name + 1;
    } else if (++run_length == range) {
      return run_start;
    }
  }
  return 0;
}

// Mesa converts a GL_FLOAT name with a C cast; x86 turns out-of-range values
// and NaN into INT_MIN. The same here, without the undefined behaviour.
GLuint float_name_to_offset(float value) {
  if (!(value > -2147483649.0f && value < 2147483648.0f)) return 0x80000000u;
  return static_cast<GLuint>(static_cast<int32_t>(value));
}

GLuint big_endian_bytes(const GLubyte* bytes, int count) {
  GLuint value = 0;
  for (int i = 0; i < count; ++i) value = (value << 8) | bytes[i];
  return value;
}

template <class T>
T load(const void* base, GLsizei index) {
  T value;
  std::memcpy(&value, static_cast<const char*>(base) + sizeof(T) * static_cast<size_t>(index),
              sizeof(T));
  return value;
}

}  // namespace

GLuint gen_lists(Context& context, GLsizei range) {
  if (reject_inside_begin_end(context)) return 0;
  if (range < 0) {
    record_error(context, GL_INVALID_VALUE);
    return 0;
  }
  if (range == 0) return 0;
  DisplayListState& lists = context.lists;
  const GLuint first = find_free_names(lists, static_cast<GLuint>(range));
  if (first == 0) {
    record_error(context, GL_OUT_OF_MEMORY);
    return 0;
  }
  for (GLuint i = 0; i < static_cast<GLuint>(range); ++i) lists.lists[first + i];
  return first;
}

void new_list(Context& context, GLuint name, GLenum mode) {
  // The order of the checks is Mesa's (probed with combined errors).
  if (reject_inside_begin_end(context)) return;
  DisplayListState& lists = context.lists;
  if (lists.is_compiling()) return record_error(context, GL_INVALID_OPERATION);
  if (name == 0) return record_error(context, GL_INVALID_VALUE);
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE)
    return record_error(context, GL_INVALID_ENUM);
  lists.compiling_name = name;
  lists.compile_mode = mode;
  lists.compiling.commands.clear();
}

void end_list(Context& context) {
  if (reject_inside_begin_end(context)) return;
  DisplayListState& lists = context.lists;
  if (!lists.is_compiling()) return record_error(context, GL_INVALID_OPERATION);
  lists.lists[lists.compiling_name] = std::move(lists.compiling);
  lists.compiling = DisplayList{};
  lists.compiling_name = 0;
  lists.compile_mode = 0;
}

void delete_lists(Context& context, GLuint first, GLsizei range) {
  if (reject_inside_begin_end(context)) return;
  if (range < 0) return record_error(context, GL_INVALID_VALUE);
  auto& stored = context.lists.lists;
  const GLuint count = static_cast<GLuint>(range);
  if (count <= stored.size()) {
    for (GLuint i = 0; i < count; ++i) stored.erase(first + i);
    return;
  }
  // A range wider than the lists in use: visit the lists instead of the names.
  std::erase_if(stored, [&](const auto& entry) { return entry.first - first < count; });
}

bool is_list(Context& context, GLuint name) {
  if (reject_inside_begin_end(context)) return false;
  return name != 0 && context.lists.lists.contains(name);
}

void call_list(Context& context, GLuint name) {
  DisplayListState& lists = context.lists;
  if (lists.call_depth >= kMaxListNesting) return;
  auto found = lists.lists.find(name);
  if (found == lists.lists.end()) return;
  // Playback cannot erase or add lists: the commands that would (glNewList,
  // glDeleteLists, glGenLists, …) are executed at compile time, never
  // recorded (§5.4), so this reference stays valid while the list runs —
  // also when it calls itself.
  const std::vector<ListCommand>& commands = found->second.commands;
  ++lists.call_depth;
  for (const ListCommand& command : commands) command(context);
  --lists.call_depth;
}

void call_lists(Context& context, const std::vector<GLuint>& offsets) {
  for (GLuint offset : offsets) call_list(context, context.lists.list_base + offset);
}

void set_list_base(Context& context, GLuint base) {
  if (reject_inside_begin_end(context)) return;
  context.lists.list_base = base;
}

std::optional<int> call_lists_element_size(GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
      return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
    case GL_2_BYTES:
      return 2;
    case GL_3_BYTES:
      return 3;
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT:
    case GL_4_BYTES:
      return 4;
    default:
      return std::nullopt;
  }
}

std::vector<GLuint> decode_call_lists(GLsizei count, GLenum type, const void* names) {
  std::vector<GLuint> offsets(static_cast<size_t>(std::max(count, 0)));
  const auto* bytes = static_cast<const GLubyte*>(names);
  for (GLsizei i = 0; i < count; ++i) {
    GLuint& offset = offsets[static_cast<size_t>(i)];
    switch (type) {
      case GL_BYTE:
        offset = static_cast<GLuint>(static_cast<GLint>(load<GLbyte>(names, i)));
        break;
      case GL_UNSIGNED_BYTE:
        offset = load<GLubyte>(names, i);
        break;
      case GL_SHORT:
        offset = static_cast<GLuint>(static_cast<GLint>(load<GLshort>(names, i)));
        break;
      case GL_UNSIGNED_SHORT:
        offset = load<GLushort>(names, i);
        break;
      case GL_INT:
        offset = static_cast<GLuint>(load<GLint>(names, i));
        break;
      case GL_UNSIGNED_INT:
        offset = load<GLuint>(names, i);
        break;
      case GL_FLOAT:
        offset = float_name_to_offset(load<GLfloat>(names, i));
        break;
      case GL_2_BYTES:
        offset = big_endian_bytes(bytes + 2 * static_cast<size_t>(i), 2);
        break;
      case GL_3_BYTES:
        offset = big_endian_bytes(bytes + 3 * static_cast<size_t>(i), 3);
        break;
      default:  // GL_4_BYTES
        offset = big_endian_bytes(bytes + 4 * static_cast<size_t>(i), 4);
        break;
    }
  }
  return offsets;
}

}  // namespace candela::gl
