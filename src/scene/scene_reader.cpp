#include "scene/scene_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "core/mat.hpp"
#include "core/transform.hpp"
#include "geom/sphere.hpp"
#include "scene/mesh_import.hpp"
#include "scene/scene_json.hpp"

namespace candela::scene {
namespace {

// A bound on what one scene may tessellate to, so that memory stays
// bounded whatever the file asks (20 M triangles are ~1.5 GB as meshes).
constexpr double kMaxSceneTriangles = 20e6;
constexpr float kMinExtent = 1e-12f;

bool is_zero(Vec3 v) {
  return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f;
}

float positive(JsonObject& object, const std::string& key, float fallback) {
  return object.number(key, fallback, kMinExtent, kMaxCoordinate);
}

Vec3 nonzero_vector(JsonObject& object, const std::string& key, Vec3 fallback, bool required) {
  if (required) object.require(key);
  const Vec3 v = object.vec3(key, fallback);
  if (is_zero(v)) fail_at(object.path_of(key), "must not be the zero vector");
  return v;
}

Mat4 read_matrix(const Json& value, const std::string& path) {
  if (!value.is_array() || value.size() != 4)
    fail_at(path, "expected 4 rows of 4 numbers (row-major), got " + json_type_phrase(value));
  Mat4 m;
  for (size_t row = 0; row < 4; ++row) {
    const std::string row_path = path + "[" + std::to_string(row) + "]";
    const Json& r = value[row];
    if (!r.is_array() || r.size() != 4) fail_at(row_path, "expected a row of 4 numbers");
    for (size_t col = 0; col < 4; ++col)
      m(static_cast<int>(row), static_cast<int>(col)) = read_number(
          r[col], row_path + "[" + std::to_string(col) + "]", -kMaxCoordinate, kMaxCoordinate);
  }
  if (m(3, 0) != 0.0f || m(3, 1) != 0.0f || m(3, 2) != 0.0f || m(3, 3) != 1.0f)
    fail_at(path, "the last row must be [0, 0, 0, 1] (an affine transform)");
  return m;
}

// translate · rotate · scale (scale applies first), or a 4×4 matrix.
Mat4 read_transform(JsonObject& object) {
  const bool parts = object.has("translate") || object.has("rotate") || object.has("scale");
  Mat4 m = Mat4::identity();
  if (const Json* matrix = object.find("matrix")) {
    if (parts) fail_at(object.path_of("matrix"), "cannot be combined with translate/rotate/scale");
    m = read_matrix(*matrix, object.path_of("matrix"));
  } else {
    Vec3 factors{1.0f, 1.0f, 1.0f};
    if (const Json* s = object.find("scale")) {
      factors = s->is_number()
                    ? Vec3{1, 1, 1} * read_number(*s, object.path_of("scale"), -1e6f, 1e6f)
                    : read_vec3(*s, object.path_of("scale"), -1e6f, 1e6f);
    }
    Mat4 rotation = Mat4::identity();
    if (const Json* r = object.find("rotate")) {
      JsonObject axis_angle(object.context(), *r, object.path_of("rotate"));
      const Vec3 axis = nonzero_vector(axis_angle, "axis", {}, true);
      const float angle = axis_angle.number("angle", 0.0f, -1e6f, 1e6f);
      axis_angle.finish();
      rotation = rotate(angle, axis);
    }
    const Vec3 offset = object.vec3("translate", {});
    m = translate(offset) * rotation * scale(factors);
  }
  const float det = determinant(upper_left(m));
  if (!std::isfinite(det) || std::fabs(det) < 1e-30f)
    fail_at(object.path(), "the transform is singular (a zero scale?)");
  return m;
}

Material read_material(JsonObject& m, const std::string& name) {
  Material material;
  material.name = name;
  const Vec3 diffuse = m.color("diffuse", {0.8f, 0.8f, 0.8f});
  // Unlike GL's 0.2 grey, the ambient colour follows the diffuse one unless
  // given (what glColorMaterial(GL_AMBIENT_AND_DIFFUSE) programs do).
  const Vec3 ambient = m.color("ambient", m.has("diffuse") ? diffuse : Vec3{0.2f, 0.2f, 0.2f});
  const Vec3 specular = m.color("specular", {});
  const Vec3 emission = m.color("emission", {});
  const float opacity = m.number("opacity", 1.0f, 0.0f, 1.0f);
  material.phong.ambient = {ambient, 1.0f};
  material.phong.diffuse = {diffuse, opacity};
  material.phong.specular = {specular, 1.0f};
  material.phong.emission = {emission, 1.0f};
  material.phong.shininess = m.number("shininess", 0.0f, 0.0f, 1000.0f);
  material.reflectance = m.color("reflectance", {}, 1.0f);
  material.transmittance = m.color("transmittance", {}, 1.0f);
  material.ior = m.number("ior", 1.0f, 0.1f, 10.0f);
  material.reflectivity = m.color("reflectivity", min(diffuse, Vec3{1.0f, 1.0f, 1.0f}), 1.0f);
  m.finish();
  return material;
}

double estimated_triangles(const Shape& shape) {
  struct Count {
    double operator()(const Sphere& s) const { return 20.0 * std::pow(4.0, s.subdivision); }
    double operator()(const Box& b) const { return 12.0 * b.segments * b.segments; }
    double operator()(const Quad& q) const { return 2.0 * q.segments * q.segments; }
    double operator()(const Plane& p) const { return 2.0 * p.segments * p.segments; }
    double operator()(const Disk& d) const { return d.segments; }
    double operator()(const Cylinder& c) const { return 4.0 * c.segments; }
    double operator()(const TriangleMesh& m) const {
      return m.mesh ? static_cast<double>(m.mesh->triangles.size()) : 0.0;
    }
  };
  return std::visit(Count{}, shape);
}

class SceneReader {
 public:
  SceneReader(std::string base_directory, const ReadOptions& options)
      : base_directory_(std::move(base_directory)) {
    context_.strict = options.strict;
  }

  Scene read(const Json& root) {
    JsonObject top(context_, root, "");
    top.find("$schema");
    scene_.description = top.string("description", "");
    if (const Json* camera = top.find("camera")) read_camera(*camera);
    scene_.background = top.color("background", scene_.background);
    scene_.ambient = top.color("ambient", scene_.ambient);
    if (const Json* materials = top.find("materials")) read_materials(*materials);
    if (const Json* lights = top.find("lights")) read_lights(*lights);
    if (const Json* objects = top.find("objects")) read_objects(*objects);
    top.finish();
    return std::move(scene_);
  }

  std::vector<std::string>& warnings() { return context_.warnings; }

 private:
  void read_camera(const Json& value) {
    JsonObject c(context_, value, "camera");
    Camera& camera = scene_.camera;
    camera.eye = c.vec3("eye", camera.eye);
    camera.target = c.vec3("target", camera.target);
    camera.up = nonzero_vector(c, "up", camera.up, false);
    if (camera.eye == camera.target) fail_at(c.path_of("target"), "equals the eye position");
    if (is_zero(cross(camera.target - camera.eye, camera.up)))
      fail_at(c.path_of("up"), "is parallel to the viewing direction");
    camera.fov_y = c.number("fov_y", camera.fov_y, 0.01f, 179.0f);
    if (const Json* box = c.find("orthographic"))
      read_orthographic(*box, c.path_of("orthographic"));
    camera.near = c.number("near", 0.0f, 0.0f, kMaxCoordinate);
    camera.far = c.number("far", 0.0f, 0.0f, kMaxCoordinate);
    if (camera.far > 0.0f && camera.near >= camera.far)
      fail_at(c.path_of("far"), "must be greater than near");
    if (const Json* size = c.find("size")) read_size(*size, c.path_of("size"));
    c.finish();
  }

  void read_orthographic(const Json& box, const std::string& path) {
    if (!box.is_array() || box.size() != 4)
      fail_at(path, "expected [left, right, bottom, top], got " + json_type_phrase(box));
    float v[4];
    for (size_t i = 0; i < 4; ++i)
      v[i] = read_number(box[i], path + "[" + std::to_string(i) + "]", -kMaxCoordinate,
                         kMaxCoordinate);
    if (!(v[0] < v[1]) || !(v[2] < v[3])) fail_at(path, "needs left < right and bottom < top");
    Camera& camera = scene_.camera;
    camera.projection = Projection::kOrthographic;
    camera.left = v[0], camera.right = v[1], camera.bottom = v[2], camera.top = v[3];
  }

  void read_size(const Json& size, const std::string& path) {
    if (!size.is_array() || size.size() != 2)
      fail_at(path, "expected [width, height], got " + json_type_phrase(size));
    long long sides[2];
    for (size_t i = 0; i < 2; ++i) {
      const std::string side_path = path + "[" + std::to_string(i) + "]";
      if (!size[i].is_number_integer()) fail_at(side_path, "expected an integer number of pixels");
      sides[i] = size[i].get<long long>();
      if (sides[i] < 1 || sides[i] > kMaxImageSide)
        fail_at(side_path, std::to_string(sides[i]) + " pixels is out of range [1, " +
                               std::to_string(kMaxImageSide) + "]");
    }
    if (sides[0] * sides[1] > kMaxImagePixels)
      fail_at(path, "more than " + std::to_string(kMaxImagePixels) + " pixels");
    scene_.camera.size = {static_cast<int>(sides[0]), static_cast<int>(sides[1])};
  }

  void read_materials(const Json& value) {
    JsonObject materials(context_, value, "materials");
    for (auto it = value.begin(); it != value.end(); ++it) {
      materials.find(it.key());
      JsonObject m(context_, it.value(), materials.path_of(it.key()));
      material_index_[it.key()] = scene_.materials.size();
      scene_.materials.push_back(read_material(m, it.key()));
    }
  }

  void read_lights(const Json& value) {
    if (!value.is_array()) fail_at("lights", "expected an array, got " + json_type_phrase(value));
    if (value.size() > kMaxSceneLights)
      fail_at("lights", "more than " + std::to_string(kMaxSceneLights) + " lights");
    for (size_t i = 0; i < value.size(); ++i)
      read_light(value[i], "lights[" + std::to_string(i) + "]");
  }

  void read_light(const Json& value, const std::string& path) {
    JsonObject l(context_, value, path);
    Light light;
    const std::string type = l.string("type", "");
    light.name = l.string("name", path);
    light.ambient = l.color("ambient", {});
    if (type == "point" || type == "spot") {
      light.type = type == "point" ? LightType::kPoint : LightType::kSpot;
      l.require("position");
      light.position = l.vec3("position", {});
    } else if (type == "directional") {
      light.type = LightType::kDirectional;
      light.direction = nonzero_vector(l, "direction", {}, true);
    } else if (type == "area") {
      light.type = LightType::kArea;
      read_area_light(l, light);
    } else {
      fail_at(l.path_of("type"),
              (type.empty() ? std::string("missing") : "unknown light type '" + type + "'") +
                  " (expected point, directional, spot or area)");
    }
    const Vec3 fallback = light.type == LightType::kArea ? light.emission : Vec3{1, 1, 1};
    light.diffuse = l.color("diffuse", fallback);
    light.specular = l.color("specular", fallback);
    light.attenuation = l.vec3("attenuation", light.attenuation, 0.0f, 1e6f);
    if (is_zero(light.attenuation)) fail_at(l.path_of("attenuation"), "must not be all zero");
    if (light.type == LightType::kSpot) {
      light.spot_direction = nonzero_vector(l, "spot_direction", {}, true);
      light.spot_cutoff = l.number("spot_cutoff", 30.0f, 0.0f, 90.0f);
      light.spot_exponent = l.number("spot_exponent", 0.0f, 0.0f, 128.0f);
    }
    l.finish();
    scene_.lights.push_back(light);
  }

  // An area light is an emissive quad among the objects, and a point light
  // at its centre for the rasterizer.
  void read_area_light(JsonObject& l, Light& light) {
    l.require("corner");
    light.corner = l.vec3("corner", {});
    light.edge_u = nonzero_vector(l, "edge_u", {}, true);
    light.edge_v = nonzero_vector(l, "edge_v", {}, true);
    if (is_zero(cross(light.edge_u, light.edge_v)))
      fail_at(l.path_of("edge_v"), "is parallel to edge_u");
    l.require("emission");
    light.emission = l.color("emission", {});
    light.position = light.corner + (light.edge_u + light.edge_v) * 0.5f;
    Material material;
    material.name = light.name;
    material.phong.ambient = {0, 0, 0, 1};
    material.phong.diffuse = {0, 0, 0, 1};
    material.phong.emission = {light.emission, 1.0f};
    material.reflectivity = {};
    Object object;
    object.name = light.name;
    object.shape = Quad{light.corner, light.edge_u, light.edge_v, 1};
    object.material = scene_.materials.size();
    scene_.materials.push_back(material);
    add_object(std::move(object), l.path());
  }

  void read_objects(const Json& value) {
    if (!value.is_array()) fail_at("objects", "expected an array, got " + json_type_phrase(value));
    for (size_t i = 0; i < value.size(); ++i)
      read_object(value[i], "objects[" + std::to_string(i) + "]");
  }

  void read_object(const Json& value, const std::string& path) {
    JsonObject o(context_, value, path);
    const std::string type = o.string("type", "");
    if (type == "mesh") {
      read_mesh_object(o);
      return;
    }
    Object object;
    object.name = o.string("name", path);
    object.shape = read_shape(o, type);
    object.transform = read_transform(o);
    object.material = read_material_reference(o);
    o.finish();
    add_object(std::move(object), path);
  }

  Shape read_shape(JsonObject& o, const std::string& type) {
    if (type == "sphere") {
      Sphere s;
      s.center = o.vec3("center", s.center);
      s.radius = positive(o, "radius", s.radius);
      s.subdivision = o.integer("subdivision", s.subdivision, 0, geom::kMaxSphereSubdivisionLevel);
      return s;
    }
    if (type == "box") {
      Box b;
      b.min = o.vec3("min", b.min);
      b.max = o.vec3("max", b.max);
      if (!(b.min.x < b.max.x && b.min.y < b.max.y && b.min.z < b.max.z))
        fail_at(o.path_of("max"), "must be greater than min on every axis");
      b.segments = o.integer("segments", b.segments, 1, 256);
      return b;
    }
    if (type == "quad") {
      Quad q;
      q.corner = o.vec3("corner", q.corner);
      q.edge_u = nonzero_vector(o, "edge_u", q.edge_u, false);
      q.edge_v = nonzero_vector(o, "edge_v", q.edge_v, false);
      if (is_zero(cross(q.edge_u, q.edge_v))) fail_at(o.path_of("edge_v"), "is parallel to edge_u");
      q.segments = o.integer("segments", q.segments, 1, 256);
      return q;
    }
    if (type == "plane") {
      Plane p;
      p.point = o.vec3("point", p.point);
      p.normal = nonzero_vector(o, "normal", p.normal, false);
      p.size = positive(o, "size", p.size);
      p.segments = o.integer("segments", p.segments, 1, 256);
      return p;
    }
    if (type == "disk") {
      Disk d;
      d.center = o.vec3("center", d.center);
      d.normal = nonzero_vector(o, "normal", d.normal, false);
      d.radius = positive(o, "radius", d.radius);
      d.segments = o.integer("segments", d.segments, 3, 4096);
      return d;
    }
    if (type == "cylinder") {
      Cylinder c;
      c.base = o.vec3("base", c.base);
      c.top = o.vec3("top", c.top);
      if (c.base == c.top) fail_at(o.path_of("top"), "equals base");
      c.radius = positive(o, "radius", c.radius);
      c.capped = o.boolean("capped", c.capped);
      c.segments = o.integer("segments", c.segments, 3, 4096);
      return c;
    }
    fail_at(o.path_of("type"),
            (type.empty() ? std::string("missing") : "unknown object type '" + type + "'") +
                " (expected sphere, box, quad, plane, disk, cylinder or mesh)");
  }

  // A mesh file becomes one object per material it uses; a `material` in
  // the scene replaces the file's materials.
  void read_mesh_object(JsonObject& o) {
    const std::string file = o.string("file", "");
    if (file.empty()) fail_at(o.path_of("file"), "missing (the mesh file to import)");
    const std::string name = o.string("name", o.path());
    const Mat4 transform = read_transform(o);
    const bool override_material = o.has("material");
    const size_t material = read_material_reference(o);
    o.finish();
    namespace fs = std::filesystem;
    fs::path resolved =
        fs::path(file).is_absolute() ? fs::path(file) : fs::path(base_directory_) / file;
    Result<ImportedMesh> imported = import_mesh_file(resolved.string());
    if (!imported) fail_at(o.path_of("file"), imported.error());
    for (ImportedPart& part : imported->parts) {
      Object object;
      object.name = name + (part.name.empty() ? "" : "/" + part.name);
      object.shape =
          TriangleMesh{std::make_shared<const geom::Mesh>(std::move(part.mesh)), resolved.string()};
      object.transform = transform;
      if (override_material) {
        object.material = material;
      } else {
        object.material = scene_.materials.size();
        scene_.materials.push_back(part.material);
      }
      add_object(std::move(object), o.path());
    }
    // glTF lights come in the file's coordinates; the object's transform places them.
    for (Light light : imported->lights) {
      if (scene_.lights.size() >= kMaxSceneLights)
        fail_at(o.path_of("file"), "more than " + std::to_string(kMaxSceneLights) + " lights");
      light.position = transform_point(transform, light.position).xyz();
      light.direction = transform_vector(transform, light.direction);
      light.spot_direction = transform_vector(transform, light.spot_direction);
      scene_.lights.push_back(light);
    }
    for (const std::string& warning : imported->warnings)
      context_.warnings.push_back(o.path_of("file") + ": " + warning);
  }

  size_t read_material_reference(JsonObject& o) {
    const Json* reference = o.find("material");
    if (reference == nullptr) return default_material_index();
    if (reference->is_string()) {
      auto it = material_index_.find(reference->get<std::string>());
      if (it == material_index_.end())
        fail_at(o.path_of("material"),
                "no material named '" + reference->get<std::string>() + "' in materials");
      return it->second;
    }
    JsonObject inline_material(context_, *reference, o.path_of("material"));
    scene_.materials.push_back(read_material(inline_material, o.path_of("material")));
    return scene_.materials.size() - 1;
  }

  size_t default_material_index() {
    if (!default_material_) {
      default_material_ = scene_.materials.size();
      scene_.materials.push_back(default_material());
    }
    return *default_material_;
  }

  void add_object(Object object, const std::string& path) {
    if (scene_.objects.size() >= kMaxSceneObjects)
      fail_at(path, "more than " + std::to_string(kMaxSceneObjects) + " objects");
    triangles_ += estimated_triangles(object.shape);
    if (triangles_ > kMaxSceneTriangles)
      fail_at(path, "the scene would tessellate to more than " +
                        std::to_string(static_cast<long long>(kMaxSceneTriangles)) + " triangles");
    scene_.objects.push_back(std::move(object));
  }

  JsonReadContext context_;
  std::string base_directory_;
  Scene scene_;
  std::map<std::string, size_t> material_index_;
  std::optional<size_t> default_material_;
  double triangles_ = 0.0;
};

// The deepest nesting of arrays and objects in `text` stops being read at
// `limit`, so a file of a million '[' is refused before it is parsed into
// a million nested values (memory stays bounded).
bool nests_deeper_than(std::string_view text, int limit) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) return true;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return false;
}

// nlohmann's messages start with "[json.exception.parse_error.101] ".
std::string without_exception_tag(const std::string& message) {
  const size_t tag_end = message.find("] ");
  return tag_end == std::string::npos ? message : message.substr(tag_end + 2);
}

}  // namespace

Result<LoadedScene> parse_scene(std::string_view text, const std::string& source_name,
                                const std::string& base_directory, const ReadOptions& options) {
  constexpr int kMaxNesting = 64;  // scenes nest 5 deep; this is generous
  if (nests_deeper_than(text, kMaxNesting))
    return Error{source_name + ": arrays and objects nest deeper than " +
                 std::to_string(kMaxNesting) + " levels"};
  Json root;
  try {
    root = Json::parse(text.begin(), text.end());
  } catch (const Json::exception& error) {
    return Error{source_name + ": malformed JSON: " + without_exception_tag(error.what())};
  }
  SceneReader reader(base_directory, options);
  LoadedScene loaded;
  try {
    loaded.scene = reader.read(root);
  } catch (const SceneJsonError& error) {
    return Error{source_name + ": " + error.what()};
  }
  loaded.scene.source = source_name;
  for (std::string& warning : reader.warnings())
    loaded.warnings.push_back(source_name + ": " + warning);
  return loaded;
}

Result<LoadedScene> read_scene_file(const std::string& path, const ReadOptions& options) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (error || !fs::exists(status)) return Error{path + ": no such file"};
  if (!fs::is_regular_file(status)) return Error{path + ": not a regular file"};
  const auto bytes = fs::file_size(path, error);
  if (error) return Error{path + ": cannot read: " + error.message()};
  if (bytes > kMaxSceneFileBytes)
    return Error{path + ": larger than " + std::to_string(kMaxSceneFileBytes >> 20) +
                 " MiB; not a scene file?"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open for reading"};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{path + ": read error"};
  const fs::path parent = fs::path(path).parent_path();
  return parse_scene(text.str(), path, parent.empty() ? "." : parent.string(), options);
}

}  // namespace candela::scene
