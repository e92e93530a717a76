// The headless main loop's environment (DESIGN.md, "Headless GLUT"):
// CANDELA_GLUT_FRAMES, CANDELA_GLUT_OUTPUT, CANDELA_GLUT_KEYS, parsed into
// plain values so they are tested without running a loop.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace candela::glut {

// One scripted key press: a character for the keyboard callback or a
// GLUT_KEY_* code for the special callback, with GLUT_ACTIVE_* modifiers.
struct ScriptedKey {
  bool special = false;
  int code = 0;
  int modifiers = 0;
};

// "a", "A", "7", "ESC", "ENTER", "TAB", "SPACE", "BACKSPACE", "DELETE",
// "COMMA" (the separator itself), "F1"…"F12", "UP", "DOWN", "LEFT", "RIGHT",
// "PAGE_UP", "PAGE_DOWN", "HOME", "END", "INSERT", each optionally prefixed
// by "SHIFT+", "CTRL+", "ALT+" (names are case-insensitive; a single
// character is taken as it is). CTRL+letter delivers the control character,
// as X11 GLUT does. Empty when the token is not a key.
std::optional<ScriptedKey> parse_key(const std::string& token);

// The comma-separated list; on a bad token, `error` names it and the
// result is empty.
std::vector<ScriptedKey> parse_key_script(const std::string& text, std::string& error);

// Positive frame count; empty on anything else.
std::optional<int> parse_frame_count(const std::string& text);

// The path of `frame` for an output pattern: the first "%d" (or "%0Nd")
// becomes the frame number; a pattern without one is returned unchanged.
std::string frame_output_path(const std::string& pattern, int frame);
bool has_frame_number(const std::string& pattern);

// "<title>.png", with characters that cannot appear in a file name
// replaced by '_' (and "glut" for an empty title).
std::string default_output_path(const std::string& title);

// The path of the `index`th top-level window (0 = the first created):
// the first writes to `path`; later ones insert "-window<ID>" before the
// extension, so no two windows overwrite each other.
std::string window_output_path(const std::string& path, int index, int window_id);

}  // namespace candela::glut
