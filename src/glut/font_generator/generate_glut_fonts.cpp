// Build-time generator of GLUT's font data (src/glut/glut_font.hpp): reads
// X11 bitmap fonts (PCF, gzip-compressed, through FreeType) and Hershey
// stroke fonts (James Hurt's JHF text format) and writes a C++ source
// file defining the BitmapFont and StrokeFont tables.
//
//   generate_glut_fonts OUTPUT.cpp
//       bitmap VARIABLE NAME FILE.pcf.gz
//       stroke VARIABLE NAME FILE.jhf proportional|mono ...
//
// Exit status 0, or 1 with a message naming the file and the reason.
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& reason) {
  throw std::runtime_error(file + ": " + reason);
}

// GLUT's fonts cover ISO 8859-1 less its control characters.
bool is_printable(int code) {
  return (code >= 32 && code < 127) || code >= 160;
}

// ---- Bitmap fonts -------------------------------------------------------

void write_bitmap_font(std::ostream& out, const std::string& variable, const std::string& name,
                       const std::string& file) {
  FT_Library library;
  if (FT_Init_FreeType(&library)) fail(file, "FreeType does not start");
  FT_Face face;
  if (FT_New_Face(library, file.c_str(), 0, &face)) fail(file, "not a font FreeType reads");
  if (face->num_fixed_sizes < 1 || FT_Select_Size(face, 0))
    fail(file, "not a bitmap font (no fixed size)");
  const long ascent = face->size->metrics.ascender >> 6;
  const long descent = -(face->size->metrics.descender >> 6);
  std::ostringstream glyphs, bits;
  size_t offset = 0;
  for (int code = 0; code < 256; ++code) {
    const FT_UInt index = is_printable(code) ? FT_Get_Char_Index(face, FT_ULong(code)) : 0;
    if (index == 0 || FT_Load_Glyph(face, index, FT_LOAD_RENDER | FT_LOAD_MONOCHROME)) {
      glyphs << "{},";
      continue;
    }
    const FT_GlyphSlot slot = face->glyph;
    const FT_Bitmap& bitmap = slot->bitmap;
    if (bitmap.pixel_mode != FT_PIXEL_MODE_MONO && bitmap.rows > 0)
      fail(file, "glyph " + std::to_string(code) + " is not a 1-bit bitmap");
    const unsigned row_bytes = (bitmap.width + 7) / 8;
    const long advance = slot->advance.x >> 6;
    if (bitmap.width > 255 || bitmap.rows > 255 || advance > 255 || advance < 0)
      fail(file, "glyph " + std::to_string(code) + " is too large");
    // glBitmap rows run bottom to top; FreeType's top to bottom.
    for (int row = int(bitmap.rows) - 1; row >= 0; --row)
      for (unsigned byte = 0; byte < row_bytes; ++byte)
        bits << unsigned(bitmap.buffer[row * bitmap.pitch + int(byte)]) << ",";
    glyphs << "{" << bitmap.width << "," << bitmap.rows << "," << -slot->bitmap_left << ","
           << int(bitmap.rows) - slot->bitmap_top << "," << advance << "," << offset << "},";
    offset += row_bytes * bitmap.rows;
  }
  out << "constexpr uint8_t " << variable << "Bits[] = {" << bits.str() << "0};\n";
  out << "}  // namespace\n";
  out << "const BitmapFont " << variable << "{\"" << name << "\", " << ascent + descent << ", {{"
      << glyphs.str() << "}}, " << variable << "Bits};\n";
  out << "namespace {\n";
  FT_Done_Face(face);
  FT_Done_FreeType(library);
}

// ---- Stroke fonts -------------------------------------------------------

// JHF: per glyph a 5-character number, a 3-character count of coordinate
// pairs (the first pair being the left and right bounds), then the pairs,
// each coordinate a character offset from 'R', y down; " R" lifts the pen.
struct HersheyGlyph {
  int left = 0, right = 0;
  std::vector<std::vector<std::pair<int, int>>> strips;
};

std::vector<HersheyGlyph> read_hershey(const std::string& file) {
  std::ifstream in(file);
  if (!in) fail(file, "cannot be read");
  std::vector<HersheyGlyph> glyphs;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.size() < 8) continue;
    const int pairs = std::stoi(line.substr(5, 3));
    std::string data = line.substr(8);
    while (int(data.size()) < 2 * pairs && std::getline(in, line)) data += line;  // wrapped
    if (pairs < 1 || int(data.size()) < 2 * pairs)
      fail(file + ":" + std::to_string(line_number), "glyph shorter than its count");
    HersheyGlyph glyph;
    glyph.left = data[0] - 'R';
    glyph.right = data[1] - 'R';
    glyph.strips.emplace_back();
    for (int i = 1; i < pairs; ++i) {
      const char x = data[size_t(2 * i)], y = data[size_t(2 * i + 1)];
      if (x == ' ' && y == 'R') {
        glyph.strips.emplace_back();
        continue;
      }
      glyph.strips.back().emplace_back(x - 'R', y - 'R');
    }
    glyphs.push_back(std::move(glyph));
  }
  return glyphs;
}

// A float literal C++ accepts ("0.0f", not "0f").
std::string float_literal(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.9g", value);
  std::string literal = text;
  if (literal.find_first_of(".e") == std::string::npos) literal += ".0";
  return literal + "f";
}

// GLUT's scale: Hershey capitals span 21 units (y −12 to the baseline at 9)
// and GLUT's 100; the glyph cell spans 32 units, y −16 to 16.
constexpr double kScale = 100.0 / 21.0;
constexpr int kBaseline = 9;
constexpr int kMonoCell = 22;  // the widest Roman Simplex glyphs' advance

void write_stroke_font(std::ostream& out, const std::string& variable, const std::string& name,
                       const std::string& file, bool mono) {
  const std::vector<HersheyGlyph> hershey = read_hershey(file);
  if (hershey.size() != 96) fail(file, "expected 96 glyphs (ASCII 32 to 127)");
  std::ostringstream glyphs, strips, points;
  size_t strip_count = 0, point_count = 0;
  for (int code = 0; code < 32; ++code) glyphs << "{},";
  for (size_t i = 0; i < hershey.size(); ++i) {
    const HersheyGlyph& g = hershey[i];
    const int width = g.right - g.left;
    const double shift = mono ? (kMonoCell - width) / 2.0 : 0.0;
    const size_t first_strip = strip_count;
    for (const auto& strip : g.strips) {
      if (strip.size() < 2) continue;
      strips << "{" << point_count << "," << strip.size() << "},";
      for (auto [x, y] : strip)
        points << "{" << float_literal((x - g.left + shift) * kScale) << ","
               << float_literal((kBaseline - y) * kScale) << "},";
      point_count += strip.size();
      ++strip_count;
    }
    glyphs << "{" << float_literal((mono ? kMonoCell : width) * kScale) << "," << first_strip << ","
           << strip_count - first_strip << "},";
  }
  for (int code = 128; code < 256; ++code) glyphs << "{},";
  out << "constexpr StrokeStrip " << variable << "Strips[] = {" << strips.str() << "};\n";
  out << "constexpr StrokePoint " << variable << "Points[] = {" << points.str() << "};\n";
  out << "}  // namespace\n";
  out << "const StrokeFont " << variable << "{\"" << name << "\", " << float_literal(32 * kScale)
      << ", {{" << glyphs.str() << "}}, " << variable << "Strips, " << variable << "Points};\n";
  out << "namespace {\n";
}

void generate(int argc, char** argv) {
  std::ostringstream out;
  out << "// Generated by src/glut/font_generator/generate_glut_fonts.cpp: do not edit.\n"
      << "#include \"glut/glut_font.hpp\"\n\nnamespace candela::glut {\nnamespace {\n";
  for (int i = 2; i < argc;) {
    const std::string kind = argv[i];
    if (kind == "bitmap" && i + 3 < argc) {
      write_bitmap_font(out, argv[i + 1], argv[i + 2], argv[i + 3]);
      i += 4;
    } else if (kind == "stroke" && i + 4 < argc) {
      write_stroke_font(out, argv[i + 1], argv[i + 2], argv[i + 3],
                        std::string(argv[i + 4]) == "mono");
      i += 5;
    } else {
      fail(argv[0], "bad arguments at '" + kind + "'");
    }
  }
  out << "}  // namespace\n}  // namespace candela::glut\n";
  const std::string temporary = std::string(argv[1]) + ".tmp";
  {
    std::ofstream file(temporary);
    file << out.str();
    if (!file) fail(temporary, "cannot be written");
  }
  if (std::rename(temporary.c_str(), argv[1]) != 0) fail(argv[1], "cannot be written");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) fail(argv[0], "usage: generate_glut_fonts OUTPUT.cpp (bitmap|stroke ...)...");
    generate(argc, argv);
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "generate_glut_fonts: %s\n", error.what());
    return 1;
  }
}
