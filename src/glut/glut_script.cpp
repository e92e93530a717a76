#include "glut/glut_script.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <utility>

#include "glut/glut_state.hpp"

namespace candela::glut {
namespace {

std::string upper(std::string text) {
  for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

constexpr std::pair<const char*, int> kNamedCharacters[] = {
    {"ESC", 27},    {"ESCAPE", 27},   {"ENTER", 13},   {"RETURN", 13}, {"TAB", 9},
    {"SPACE", ' '}, {"BACKSPACE", 8}, {"DELETE", 127}, {"COMMA", ','},
};

constexpr std::pair<const char*, int> kSpecialKeys[] = {
    {"F1", GLUT_KEY_F1},       {"F2", GLUT_KEY_F2},           {"F3", GLUT_KEY_F3},
    {"F4", GLUT_KEY_F4},       {"F5", GLUT_KEY_F5},           {"F6", GLUT_KEY_F6},
    {"F7", GLUT_KEY_F7},       {"F8", GLUT_KEY_F8},           {"F9", GLUT_KEY_F9},
    {"F10", GLUT_KEY_F10},     {"F11", GLUT_KEY_F11},         {"F12", GLUT_KEY_F12},
    {"UP", GLUT_KEY_UP},       {"DOWN", GLUT_KEY_DOWN},       {"LEFT", GLUT_KEY_LEFT},
    {"RIGHT", GLUT_KEY_RIGHT}, {"PAGE_UP", GLUT_KEY_PAGE_UP}, {"PAGE_DOWN", GLUT_KEY_PAGE_DOWN},
    {"HOME", GLUT_KEY_HOME},   {"END", GLUT_KEY_END},         {"INSERT", GLUT_KEY_INSERT},
};

}  // namespace

std::optional<ScriptedKey> parse_key(const std::string& token) {
  ScriptedKey key;
  std::string rest = token;
  for (;;) {
    const std::string head = upper(rest.substr(0, rest.find('+') + 1));
    if (rest.size() > head.size() && head == "SHIFT+")
      key.modifiers |= GLUT_ACTIVE_SHIFT;
    else if (rest.size() > head.size() && head == "CTRL+")
      key.modifiers |= GLUT_ACTIVE_CTRL;
    else if (rest.size() > head.size() && head == "ALT+")
      key.modifiers |= GLUT_ACTIVE_ALT;
    else
      break;
    rest = rest.substr(head.size());
  }
  if (rest.size() == 1) {
    unsigned char c = static_cast<unsigned char>(rest[0]);
    if (key.modifiers & GLUT_ACTIVE_SHIFT) c = static_cast<unsigned char>(std::toupper(c));
    if ((key.modifiers & GLUT_ACTIVE_CTRL) && std::isalpha(c))
      c = static_cast<unsigned char>(std::toupper(c) - 'A' + 1);
    key.code = c;
    return key;
  }
  const std::string name = upper(rest);
  for (const auto& [named, code] : kNamedCharacters)
    if (name == named) {
      key.code = code;
      return key;
    }
  for (const auto& [named, code] : kSpecialKeys)
    if (name == named) {
      key.special = true;
      key.code = code;
      return key;
    }
  return std::nullopt;
}

std::vector<ScriptedKey> parse_key_script(const std::string& text, std::string& error) {
  std::vector<ScriptedKey> keys;
  error.clear();
  if (text.empty()) return keys;
  size_t start = 0;
  for (;;) {
    const size_t end = text.find(',', start);
    const std::string token =
        text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    std::optional<ScriptedKey> key = parse_key(token);
    if (!key) {
      error = token.empty() ? "an empty key (two commas in a row?)" : "'" + token + "'";
      return {};
    }
    keys.push_back(*key);
    if (end == std::string::npos) return keys;
    start = end + 1;
  }
}

std::optional<int> parse_frame_count(const std::string& text) {
  if (text.empty() || !std::all_of(text.begin(), text.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      }))
    return std::nullopt;
  const long value = std::strtol(text.c_str(), nullptr, 10);
  if (value <= 0 || value > 1000000 || text.size() > 7) return std::nullopt;
  return static_cast<int>(value);
}

namespace {
// Where the frame-number directive starts and how long it is ("%d",
// "%04d"); npos when there is none.
std::pair<size_t, size_t> find_frame_directive(const std::string& pattern) {
  for (size_t i = pattern.find('%'); i != std::string::npos; i = pattern.find('%', i + 1)) {
    size_t j = i + 1;
    while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
    if (j < pattern.size() && pattern[j] == 'd' && (j == i + 1 || pattern[i + 1] == '0'))
      return {i, j + 1 - i};
  }
  return {std::string::npos, 0};
}
}  // namespace

bool has_frame_number(const std::string& pattern) {
  return find_frame_directive(pattern).first != std::string::npos;
}

std::string frame_output_path(const std::string& pattern, int frame) {
  const auto [at, length] = find_frame_directive(pattern);
  if (at == std::string::npos) return pattern;
  const int width = length > 2 ? std::atoi(pattern.substr(at + 2, length - 3).c_str()) : 0;
  std::string number = std::to_string(frame);
  if (static_cast<int>(number.size()) < width)
    number.insert(0, static_cast<size_t>(width) - number.size(), '0');
  return pattern.substr(0, at) + number + pattern.substr(at + length);
}

std::string default_output_path(const std::string& title) {
  std::string name = title.empty() ? "glut" : title;
  for (char& c : name)
    if (c == '/' || c == '\\' || c == '\0' || static_cast<unsigned char>(c) < 32) c = '_';
  return name + ".png";
}

std::string window_output_path(const std::string& path, int index, int window_id) {
  if (index == 0) return path;
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  const size_t insert_at =
      dot != std::string::npos && (slash == std::string::npos || dot > slash) ? dot : path.size();
  return path.substr(0, insert_at) + "-window" + std::to_string(window_id) + path.substr(insert_at);
}

}  // namespace candela::glut
