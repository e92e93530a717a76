// The entry-point table is the one list of exported functions: every
// gl*/OSMesa* symbol libcandela-gl exports (glu* excepted) is in it, and every row names
// a distinct function.
#include "gl/entry_points.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <string>

namespace candela::gl {
namespace {

std::set<std::string> exported_symbols() {
  std::set<std::string> names;
  std::string command = std::string("nm -D --defined-only ") + CANDELA_GL_LIBRARY;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return names;
  char line[512];
  while (std::fgets(line, sizeof line, pipe)) {
    char address[64], type[8], name[400];
    if (std::sscanf(line, "%63s %7s %399s", address, type, name) == 3 && type[0] == 'T')
      names.insert(name);
  }
  pclose(pipe);
  return names;
}

TEST(EntryPoints, TableListsEveryExportedFunction) {
  std::set<std::string> exported = exported_symbols();
  ASSERT_FALSE(exported.empty()) << "could not run nm on " << CANDELA_GL_LIBRARY;
  std::set<std::string> listed;
  std::set<OSMESAproc> addresses;
  for (const EntryPoint& entry : entry_points()) {
    EXPECT_TRUE(listed.insert(entry.name).second) << "listed twice: " << entry.name;
    EXPECT_TRUE(addresses.insert(entry.address).second) << "same address: " << entry.name;
    EXPECT_EQ(find_entry_point(entry.name), entry.address);
  }
  for (const std::string& name : exported) {
    // GLU functions are exported too, but they are a library over GL, not
    // GL entry points: OSMesaGetProcAddress does not hand them out.
    const bool glu = name.rfind("glu", 0) == 0;
    if ((name.rfind("gl", 0) == 0 && !glu) || name.rfind("OSMesa", 0) == 0) {
      EXPECT_TRUE(listed.count(name)) << name << " is exported but not in entry_points.cpp";
    }
  }
  for (const std::string& name : listed)
    EXPECT_TRUE(exported.count(name)) << name << " is listed but not exported";
}

}  // namespace
}  // namespace candela::gl
