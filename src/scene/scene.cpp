#include "scene/scene.hpp"

namespace candela::scene {

const char* shape_type_name(const Shape& shape) {
  struct Name {
    const char* operator()(const Sphere&) const { return "sphere"; }
    const char* operator()(const Box&) const { return "box"; }
    const char* operator()(const Quad&) const { return "quad"; }
    const char* operator()(const Plane&) const { return "plane"; }
    const char* operator()(const Disk&) const { return "disk"; }
    const char* operator()(const Cylinder&) const { return "cylinder"; }
    const char* operator()(const TriangleMesh&) const { return "mesh"; }
  };
  return std::visit(Name{}, shape);
}

const char* light_type_name(LightType type) {
  switch (type) {
    case LightType::kPoint:
      return "point";
    case LightType::kDirectional:
      return "directional";
    case LightType::kSpot:
      return "spot";
    case LightType::kArea:
      return "area";
  }
  return "?";
}

Material default_material() {
  Material material;
  material.name = "default";
  material.reflectivity = {0.8f, 0.8f, 0.8f};
  return material;
}

}  // namespace candela::scene
