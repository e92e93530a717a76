// The main loop's settings as plain values: key names, frame counts,
// output path patterns.
#include "glut/glut_script.hpp"

#include <gtest/gtest.h>

#include "glut/glut_state.hpp"

namespace candela::glut {
namespace {

TEST(GlutScript, KeysByNameCharacterAndModifier) {
  auto key = [](const char* token) { return parse_key(token).value_or(ScriptedKey{true, -1, -1}); };
  EXPECT_EQ(key("a").code, 'a');
  EXPECT_FALSE(key("a").special);
  EXPECT_EQ(key("ESC").code, 27);
  EXPECT_EQ(key("esc").code, 27);
  EXPECT_EQ(key("ENTER").code, 13);
  EXPECT_EQ(key("COMMA").code, ',');
  EXPECT_EQ(key("SPACE").code, ' ');
  EXPECT_TRUE(key("F1").special);
  EXPECT_EQ(key("F12").code, GLUT_KEY_F12);
  EXPECT_EQ(key("UP").code, GLUT_KEY_UP);
  EXPECT_EQ(key("page_down").code, GLUT_KEY_PAGE_DOWN);
  EXPECT_EQ(key("SHIFT+a").code, 'A');
  EXPECT_EQ(key("SHIFT+a").modifiers, GLUT_ACTIVE_SHIFT);
  EXPECT_EQ(key("CTRL+c").code, 3);  // the control character
  EXPECT_EQ(key("ALT+CTRL+F2").modifiers, GLUT_ACTIVE_ALT | GLUT_ACTIVE_CTRL);
  EXPECT_EQ(key("+").code, '+');
  EXPECT_FALSE(parse_key("F13"));
  EXPECT_FALSE(parse_key(""));
  EXPECT_FALSE(parse_key("SHIFT+"));
}

TEST(GlutScript, KeyListsAndTheirErrors) {
  std::string error;
  EXPECT_EQ(parse_key_script("a,b,ESC,F1,UP", error).size(), 5u);
  EXPECT_TRUE(error.empty());
  EXPECT_TRUE(parse_key_script("", error).empty());
  EXPECT_TRUE(error.empty());
  EXPECT_TRUE(parse_key_script("a,NOPE,b", error).empty());
  EXPECT_EQ(error, "'NOPE'");
  parse_key_script("a,,b", error);
  EXPECT_NE(error.find("empty key"), std::string::npos);
}

TEST(GlutScript, FrameCounts) {
  EXPECT_EQ(parse_frame_count("1"), 1);
  EXPECT_EQ(parse_frame_count("240"), 240);
  EXPECT_FALSE(parse_frame_count("0"));
  EXPECT_FALSE(parse_frame_count("-3"));
  EXPECT_FALSE(parse_frame_count("3x"));
  EXPECT_FALSE(parse_frame_count(""));
  EXPECT_FALSE(parse_frame_count("99999999999999999999"));
}

TEST(GlutScript, OutputPaths) {
  EXPECT_EQ(frame_output_path("out/f%d.png", 12), "out/f12.png");
  EXPECT_EQ(frame_output_path("f%04d.png", 7), "f0007.png");
  EXPECT_EQ(frame_output_path("100%.png", 7), "100%.png");
  EXPECT_FALSE(has_frame_number("still.png"));
  EXPECT_TRUE(has_frame_number("a%03d.png"));
  EXPECT_EQ(default_output_path("My Scene"), "My Scene.png");
  EXPECT_EQ(default_output_path("a/b"), "a_b.png");
  EXPECT_EQ(default_output_path(""), "glut.png");
  EXPECT_EQ(window_output_path("dir.v2/out.png", 0, 1), "dir.v2/out.png");
  EXPECT_EQ(window_output_path("dir.v2/out.png", 1, 3), "dir.v2/out-window3.png");
  EXPECT_EQ(window_output_path("dir.v2/out", 1, 3), "dir.v2/out-window3");
}

}  // namespace
}  // namespace candela::glut
