// Candela's BVH (src/gi/raytrace/accel.hpp) against Embree (libembree-dev,
// a benchmark-only dependency) on the same rays and threads, and Candela's
// path tracer against POV-Ray's radiosity on the Cornell box (DESIGN.md,
// "Benchmarks print one JSON object per line").
//
// Workloads, on a ≥ 1 M-triangle mesh (an icosphere subdivided 8 times,
// 1.31 M triangles, radially displaced so the BVH has real work):
// - build: BVH build time and memory (Candela's binned SAH and Embree's
//   default build, both on the same threads);
// - primary: one ray per pixel of a 1024² pinhole camera, nearest hit;
// - diffuse: from each primary hit, one cosine-distributed bounce ray
//   (incoherent), nearest hit — the same rays for both.
// Each is timed 7 times, Candela and Embree alternating; the medians are
// printed, and the median ratio candela / embree in rays/s. Both use their single-ray API
// (Accel::intersect, rtcIntersect1) over the same threads (core/
// thread_pool.hpp), and the hits are checked to agree.
//
// Usage: raytrace_bench [--threads N] [--pov SCENE.json [--cornell-only]]
//   [--max-leaf N] [--traversal-cost C] (Candela's SAH options, for tuning)
//   [--simd sse] (Candela's 4-wide SSE traversal instead of AVX2's 8-wide)
// (the Cornell box comparison runs when the scene is given; its POV-Ray
// side when `povray` is on PATH).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "core/thread_pool.hpp"
#include "geom/sphere.hpp"
#include "gi/raytrace/accel.hpp"
#include "gi/raytrace/random.hpp"
#include "json_lines.hpp"

#ifdef CANDELA_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

namespace candela::bench {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double median_seconds(int repeats, const std::function<void()>& run) {
  std::vector<double> times;
  for (int i = 0; i < repeats; ++i) {
    const auto start = Clock::now();
    run();
    times.push_back(seconds_since(start));
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

gi::TriangleGeometry displaced_sphere() {
  geom::Mesh mesh =
      geom::subdivide_sphere(geom::SphereBase::kIcosahedron, 8, geom::SphereNormals::kSmooth)
          .value();
  for (Vec3& p : mesh.positions) {
    const float bump =
        1.0f + 0.08f * std::sin(13.0f * p.x) * std::sin(11.0f * p.y) * std::sin(17.0f * p.z + 1.0f);
    p = p * bump;
  }
  return {std::move(mesh.positions), std::move(mesh.triangles)};
}

std::vector<gi::Ray> primary_rays(int side) {
  std::vector<gi::Ray> rays;
  const Vec3 eye{0.3f, 0.4f, 3.2f};
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(side) * 2.0f - 1.0f;
      const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(side) * 2.0f - 1.0f;
      rays.push_back({eye, normalize(Vec3{u * 0.45f, v * 0.45f, 0.0f} - eye * 0.3f)});
    }
  return rays;
}

// Cosine-distributed bounces off each hit, about the geometric normal.
std::vector<gi::Ray> bounce_rays(const gi::TriangleGeometry& mesh, const std::vector<gi::Ray>& rays,
                                 const std::vector<gi::Hit>& hits) {
  std::vector<gi::Ray> out;
  gi::Random random(5, 6);
  for (size_t i = 0; i < rays.size(); ++i) {
    if (!hits[i].found()) continue;
    const geom::Triangle& t = mesh.triangles[hits[i].primitive];
    Vec3 n = normalize(cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                             mesh.positions[t[2]] - mesh.positions[t[0]]));
    if (dot(n, rays[i].direction) > 0) n = -n;
    const Vec3 p = rays[i].origin + rays[i].direction * hits[i].t;
    const float u1 = random.uniform(), u2 = random.uniform();
    const float r = std::sqrt(u1), phi = 6.2831853f * u2;
    const Vec3 a = std::abs(n.x) > 0.9f ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
    const Vec3 tangent = normalize(cross(a, n)), bitangent = cross(n, tangent);
    const Vec3 d = tangent * (r * std::cos(phi)) + bitangent * (r * std::sin(phi)) +
                   n * std::sqrt(std::max(0.0f, 1.0f - u1));
    out.push_back({p + n * 1e-4f, normalize(d)});
  }
  return out;
}

void parallel_chunks(ThreadPool& pool, size_t count,
                     const std::function<void(size_t, size_t)>& body) {
  constexpr size_t kChunk = 4096;
  const int64_t chunks = static_cast<int64_t>((count + kChunk - 1) / kChunk);
  pool.parallel_for(chunks, [&](int64_t c) {
    const size_t begin = static_cast<size_t>(c) * kChunk;
    body(begin, std::min(count, begin + kChunk));
  });
}

#ifdef CANDELA_HAVE_EMBREE
struct EmbreeScene {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~EmbreeScene() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

void build_embree(EmbreeScene& e, const gi::TriangleGeometry& mesh, int threads) {
  const std::string config = "threads=" + std::to_string(threads);
  e.device = rtcNewDevice(config.c_str());
  e.scene = rtcNewScene(e.device);
  RTCGeometry geometry = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               mesh.positions.size()));
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    for (int k = 0; k < 3; ++k) vertices[3 * i + static_cast<size_t>(k)] = mesh.positions[i][k];
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), mesh.triangles.size()));
  std::memcpy(indices, mesh.triangles.data(), mesh.triangles.size() * 3 * sizeof(unsigned));
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(e.scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(e.scene);
}

void trace_embree(const EmbreeScene& e, ThreadPool& pool, const std::vector<gi::Ray>& rays,
                  std::vector<gi::Hit>& hits) {
  parallel_chunks(pool, rays.size(), [&](size_t begin, size_t end) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (size_t i = begin; i < end; ++i) {
      RTCRayHit rh{};
      rh.ray.org_x = rays[i].origin.x, rh.ray.org_y = rays[i].origin.y,
      rh.ray.org_z = rays[i].origin.z;
      rh.ray.dir_x = rays[i].direction.x, rh.ray.dir_y = rays[i].direction.y,
      rh.ray.dir_z = rays[i].direction.z;
      rh.ray.tnear = rays[i].t_min;
      rh.ray.tfar = rays[i].t_max;
      rh.ray.mask = 0xffffffffu;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(e.scene, &context, &rh);
      gi::Hit& hit = hits[i];
      hit = gi::Hit{};
      if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID)
        hit.t = rh.ray.tfar, hit.primitive = rh.hit.primID;
    }
  });
}
#endif

void trace_candela(const gi::Accel& accel, ThreadPool& pool, const std::vector<gi::Ray>& rays,
                   std::vector<gi::Hit>& hits) {
  parallel_chunks(pool, rays.size(), [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) accel.intersect(rays[i], hits[i]);
  });
}

#ifdef CANDELA_HAVE_EMBREE
// Rays whose hit/no-hit or distance (beyond 1e-4 relative) differ.
size_t disagreements(const std::vector<gi::Hit>& a, const std::vector<gi::Hit>& b) {
  size_t count = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].found() != b[i].found()) {
      ++count;
    } else if (a[i].found() && std::abs(a[i].t - b[i].t) > 1e-4f * std::max(1.0f, a[i].t)) {
      ++count;
    }
  }
  return count;
}
#endif

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// Candela and Embree alternate, repetition by repetition, so a change in
// the machine's load (it is shared) affects both sides of each ratio; the
// medians of the rates and of the per-repetition ratios are printed.
void run_workload(const std::string& name, const std::vector<gi::Ray>& rays, const gi::Accel& accel,
                  ThreadPool& pool, [[maybe_unused]] const void* embree,
                  std::vector<gi::Hit>& candela_hits) {
  constexpr int kRepetitions = 7;
  candela_hits.assign(rays.size(), gi::Hit{});
  const double count = static_cast<double>(rays.size());
  std::vector<double> candela_rates, embree_rates, ratios;
#ifdef CANDELA_HAVE_EMBREE
  std::vector<gi::Hit> embree_hits(rays.size());
  const auto& e = *static_cast<const EmbreeScene*>(embree);
#endif
  for (int r = 0; r < kRepetitions; ++r) {
    auto start = Clock::now();
    trace_candela(accel, pool, rays, candela_hits);
    candela_rates.push_back(count / seconds_since(start) * 1e-6);
#ifdef CANDELA_HAVE_EMBREE
    start = Clock::now();
    trace_embree(e, pool, rays, embree_hits);
    embree_rates.push_back(count / seconds_since(start) * 1e-6);
    ratios.push_back(candela_rates.back() / embree_rates.back());
#endif
  }
  print_json_line(name, "candela", "rays_per_second", median(candela_rates), "Mrays/s");
#ifdef CANDELA_HAVE_EMBREE
  print_json_line(name, "embree", "rays_per_second", median(embree_rates), "Mrays/s");
  print_json_line(name, "candela/embree", "ratio", median(ratios), "x");
  print_json_line(name, "candela/embree", "disagreeing_rays",
                  static_cast<double>(disagreements(candela_hits, embree_hits)), "rays");
#endif
}

}  // namespace

int run_cornell_vs_povray(const char* scene_path, int threads);  // raytrace_bench_povray.cpp

}  // namespace candela::bench

int main(int argc, char** argv) {
  using namespace candela;
  using namespace candela::bench;
  int threads = default_thread_count();
  const char* pov_scene = nullptr;
  bool cornell_only = false;
  for (int i = 1; i < argc; ++i) cornell_only |= std::strcmp(argv[i], "--cornell-only") == 0;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--threads") == 0) threads = std::max(1, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--pov") == 0) pov_scene = argv[i + 1];
  }
  print_json_line("setup", "both", "threads", threads, "threads");
  if (cornell_only && pov_scene) return run_cornell_vs_povray(pov_scene, threads);
  gi::AccelInput input;
  input.meshes.push_back(displaced_sphere());
  input.instances.push_back({});
  const gi::TriangleGeometry& mesh = input.meshes[0];
  print_json_line("mesh", "both", "triangles", static_cast<double>(mesh.triangles.size()),
                  "triangles");
  gi::Accel accel;
  gi::BvhBuildOptions options;
  options.threads = threads;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--max-leaf") == 0) options.max_leaf_size = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--traversal-cost") == 0)
      options.traversal_cost = static_cast<float>(std::atof(argv[i + 1]));
  }
  gi::AccelSimd simd = gi::AccelSimd::kAuto;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--simd") == 0 && std::strcmp(argv[i + 1], "sse") == 0)
      simd = gi::AccelSimd::kSse;
  const double candela_build = median_seconds(3, [&] { accel = gi::Accel(input, options, simd); });
  print_json_line("build", "candela", "seconds", candela_build, "s");
  print_json_line("build", "candela", "memory",
                  static_cast<double>(accel.stats().memory_bytes) / 1048576.0, "MiB");
  print_json_line("build", "candela", "nodes", static_cast<double>(accel.stats().nodes), "nodes");
  print_json_line("build", "candela", "node_width", accel.stats().node_width, "lanes");
  const void* embree_scene = nullptr;
#ifdef CANDELA_HAVE_EMBREE
  EmbreeScene embree;
  const auto embree_start = Clock::now();
  build_embree(embree, mesh, threads);
  print_json_line("build", "embree", "seconds", seconds_since(embree_start), "s");
  embree_scene = &embree;
#endif
  ThreadPool pool(threads);
  const std::vector<gi::Ray> primary = primary_rays(1024);
  std::vector<gi::Hit> hits;
  run_workload("primary", primary, accel, pool, embree_scene, hits);
  const std::vector<gi::Ray> diffuse = bounce_rays(mesh, primary, hits);
  run_workload("diffuse", diffuse, accel, pool, embree_scene, hits);
  if (pov_scene) return run_cornell_vs_povray(pov_scene, threads);
  return 0;
}
