// What GL_VERSION and GL_EXTENSIONS advertise is implemented (DESIGN.md,
// "GL version"): the Khronos headers on this machine (GL/gl.h, GL/glext.h)
// give the functions of each core version and extension, and every function
// of what the context advertises must resolve through OSMesaGetProcAddress
// and be an exported symbol of libcandela-gl. Programs that pick entry
// points by version (GLEW, glad, PyOpenGL) would otherwise call NULL.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "gl/gl_headers.hpp"
#include "gl/gl_version.hpp"

namespace {

// Function names by the header block that declares them: `#ifndef GL_X`
// … `#endif /* GL_X */` in glext.h, and "" for gl.h's unguarded body
// (GL 1.0-1.3 and ARB_imaging together).
using Blocks = std::map<std::string, std::set<std::string>>;

Blocks functions_by_block(const std::string& path) {
  std::ifstream file(path);
  EXPECT_TRUE(file) << "cannot read " << path;
  Blocks blocks;
  const std::regex opening(R"(^#ifndef (GL_[A-Z0-9]+_\w+)\s*$)");
  const std::regex closing(R"(^#endif /\* (GL_[A-Z0-9]+_\w+) \*/)");
  const std::regex declaration(R"(^GLAPI .*APIENTRY (gl[A-Z]\w*) ?\()");
  std::vector<std::string> open;
  std::string line;
  std::smatch match;
  while (std::getline(file, line)) {
    if (std::regex_search(line, match, opening)) {
      open.push_back(match[1]);
    } else if (std::regex_search(line, match, closing)) {
      if (!open.empty() && open.back() == match[1].str()) open.pop_back();
    } else if (std::regex_search(line, match, declaration)) {
      blocks[open.empty() ? "" : open.back()].insert(match[1]);
    }
  }
  return blocks;
}

struct Headers {
  Blocks gl = functions_by_block(CANDELA_KHRONOS_GL_H);
  Blocks glext = functions_by_block(CANDELA_KHRONOS_GLEXT_H);

  // The functions of core version 1.minor: gl.h's body less what glext.h
  // places in a later version or in the optional imaging subset, then
  // glext.h's GL_VERSION_1_2 … blocks.
  std::set<std::string> core(int minor) const {
    std::set<std::string> names = gl.count("") ? gl.at("") : std::set<std::string>{};
    for (int later = 2; later <= 5; ++later)
      for (const std::string& name : block("GL_VERSION_1_" + std::to_string(later)))
        names.erase(name);
    for (const std::string& name : block("GL_ARB_imaging")) names.erase(name);
    for (int version = 2; version <= minor; ++version)
      for (const std::string& name : block("GL_VERSION_1_" + std::to_string(version)))
        names.insert(name);
    return names;
  }

  std::set<std::string> block(const std::string& name) const {
    std::set<std::string> names;
    for (const Blocks* blocks : {&gl, &glext})
      if (auto found = blocks->find(name); found != blocks->end())
        names.insert(found->second.begin(), found->second.end());
    return names;
  }

  bool knows(const std::string& extension) const {
    return gl.count(extension) || glext.count(extension) ||
           header_mentions(CANDELA_KHRONOS_GLEXT_H, extension);
  }

  static bool header_mentions(const std::string& path, const std::string& extension) {
    std::ifstream file(path);
    std::stringstream text;
    text << file.rdbuf();
    return text.str().find("#define " + extension + " 1") != std::string::npos;
  }
};

class AdvertisedApi : public ::testing::Test {
 protected:
  void SetUp() override {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    ASSERT_NE(context_, nullptr);
    ASSERT_TRUE(OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 4, 4));
    library_ = dlopen(CANDELA_GL_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(library_, nullptr) << dlerror();
  }
  void TearDown() override {
    if (library_) dlclose(library_);
    OSMesaDestroyContext(context_);
  }

  static std::string get_string(GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "";
  }

  // Each function resolves through OSMesaGetProcAddress and dlsym.
  void expect_all_resolve(const std::set<std::string>& names, const std::string& what) {
    EXPECT_FALSE(names.empty()) << what << ": the headers declare no function";
    for (const std::string& name : names) {
      EXPECT_NE(OSMesaGetProcAddress(name.c_str()), nullptr)
          << what << " is advertised but OSMesaGetProcAddress(\"" << name << "\") is NULL";
      EXPECT_NE(dlsym(library_, name.c_str()), nullptr)
          << what << " is advertised but libcandela-gl does not export " << name;
    }
  }

  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_ = std::vector<unsigned char>(4 * 4 * 4);
  void* library_ = nullptr;
  Headers headers_;
};

TEST_F(AdvertisedApi, EveryFunctionOfTheAdvertisedVersionResolves) {
  const std::string version = get_string(GL_VERSION);
  int major = 0, minor = 0;
  ASSERT_EQ(std::sscanf(version.c_str(), "%d.%d", &major, &minor), 2) << version;
  EXPECT_EQ(major, candela::gl::kAdvertisedMajorVersion);
  EXPECT_EQ(minor, candela::gl::kAdvertisedMinorVersion);
  ASSERT_EQ(major, 1) << version;
  const std::set<std::string> functions = headers_.core(minor);
  // GL 1.1 alone has some 330 functions: a parse that finds far fewer has
  // misread the header, not proved the library complete.
  EXPECT_GT(functions.size(), 300u);
  expect_all_resolve(functions, "GL " + version.substr(0, version.find(' ')));
}

TEST_F(AdvertisedApi, EveryFunctionOfEachAdvertisedExtensionResolves) {
  std::istringstream extensions(get_string(GL_EXTENSIONS));
  std::set<std::string> listed;
  for (std::string name; extensions >> name;) {
    EXPECT_TRUE(listed.insert(name).second) << name << " is listed twice";
    EXPECT_TRUE(headers_.knows(name)) << name << " is not an extension of the Khronos headers";
    const std::set<std::string> functions = headers_.block(name);
    if (!functions.empty()) expect_all_resolve(functions, name);
  }
  // The string is the table's.
  EXPECT_EQ(listed.size(), candela::gl::advertised_extensions().size());
}

// The core version right above the advertised one is not complete: some
// of its functions are missing, or gl/gl_version.cpp names the features it
// lacks (and then only those: its functions must all be there). When
// neither holds, GL_VERSION should move up a version.
TEST_F(AdvertisedApi, TheNextVersionIsNotCompleteYet) {
  const int next = candela::gl::kAdvertisedMinorVersion + 1;
  size_t missing = 0;
  for (const std::string& name : headers_.core(next))
    if (!OSMesaGetProcAddress(name.c_str())) ++missing;
  const size_t missing_features = candela::gl::features_missing_from_next_version().size();
  EXPECT_TRUE(missing > 0 || missing_features > 0)
      << "every function of GL 1." << next
      << " resolves and no missing feature is listed: advertise it";
  if (missing_features > 0) {
    EXPECT_EQ(missing, 0u) << "GL 1." << next << " misses functions as well as its listed features";
  }
}

}  // namespace
