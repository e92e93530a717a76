// The solution file: a round trip, and every kind of bad file refused with
// a message (never a crash).
#include <gtest/gtest.h>

#include <string>

#include "gi/radiosity/solution_io.hpp"

namespace candela::gi::radiosity {
namespace {

TEST(RadiositySolutionIo, RoundTripKeepsTheMesh) {
  DisplayMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1.5f, -2}};
  mesh.radiance = {{0.1f, 0.2f, 0.3f}, {17, 12, 4}, {0, 0, 0}};
  mesh.triangles = {{0, 1, 2}};
  const Result<DisplayMesh> back =
      solution_from_json(solution_to_json(mesh, R"({"iterations": 3})"), "test");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->positions, mesh.positions);
  EXPECT_EQ(back->radiance, mesh.radiance);
  EXPECT_EQ(back->triangles, mesh.triangles);
}

TEST(RadiositySolutionIo, BadFilesAreRefusedWithAReason) {
  const std::string head = R"({"format": "candela-radiosity", "version": 1, )";
  const std::pair<std::string, std::string> cases[] = {
      {"[1, 2", "not a JSON object"},
      {R"({"format": "other", "version": 1})", "\"format\""},
      {R"({"format": "candela-radiosity", "version": 2})", "version"},
      {head + R"("positions": [0, 0], "radiance": [], "triangles": []})", "triples"},
      {head + R"("positions": [0, 0, 0], "radiance": [1, 1, 1], "triangles": [0, 0, 1]})",
       "vertex index"},
      {head + R"("positions": [0, 0, 0], "radiance": [1, -1, 1], "triangles": []})", "negative"},
      {head + R"("positions": [0, 0, 1e300], "radiance": [1, 1, 1], "triangles": []})",
       "float range"},
      {head + R"("positions": [0, 0, 0], "radiance": [1, 1, 1], "triangles": [0, 0.5, 0]})",
       "vertex index"},
      {head + R"("positions": [0, 0, 0], "radiance": [1, 1, 1, 2, 2, 2], "triangles": []})",
       "differ"},
      {head + R"("positions": "x", "radiance": [], "triangles": []})", "not an array"},
  };
  for (const auto& [text, reason] : cases) {
    const Result<DisplayMesh> result = solution_from_json(text, "bad.json");
    ASSERT_FALSE(result.ok()) << text;
    EXPECT_NE(result.error().find("bad.json"), std::string::npos) << result.error();
    EXPECT_NE(result.error().find(reason), std::string::npos) << result.error();
  }
  EXPECT_FALSE(load_solution("/nonexistent/solution.json").ok());
}

}  // namespace
}  // namespace candela::gi::radiosity
