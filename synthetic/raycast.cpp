// Embree 3 behind tb::RayCaster: one shared device for the process, one
// committed scene per caster, single-ray queries from any thread.
#include "synthetic/raycast.hpp"

#include <Eigen/Geometry>
#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"

namespace tb {

namespace {

// One device for the whole process: creating a device starts Embree's
// task system and costs milliseconds; devices are thread-safe, and every
// caster's scene can live in the same one.
RTCDevice shared_device() {
  static RTCDevice device = [] {
    // Without `verbose` Embree prints nothing; the error callback turns
    // asynchronous errors into a message we can read in tests.
    // max_isa=avx2: Embree picks its kernels by the CPU, and its AVX-512
    // kernels hit grazing rays differently in the last bits, so the same
    // seed gave other depth-camera scans on an AVX-512 machine (the crop
    // hash test: every depth-camera preset). Capped, every x86-64 CPU with
    // AVX2 traces the same rays (CPUs without AVX2 still differ).
    RTCDevice d = rtcNewDevice("max_isa=avx2");
    if (d == nullptr) fail("raycast: Embree device creation failed");
    return d;
  }();
  return device;
}

void check_device(const char* what) {
  const RTCError e = rtcGetDeviceError(shared_device());
  if (e != RTC_ERROR_NONE) fail(fmt::format("raycast: Embree error {} in {}", static_cast<int>(e), what));
}

}  // namespace

struct RayCaster::Impl {
  RTCScene scene = nullptr;
  std::vector<Vec3> normals;  // per face, unit (zero when degenerate)
  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
  }
};

RayCaster::RayCaster(const Scene& scene) : scene_(&scene), impl_(std::make_unique<Impl>()) {
  scene.validate();
  const auto& mesh = scene.mesh;
  if (mesh.vertices.size() > std::numeric_limits<std::uint32_t>::max() / 2)
    fail_input(fmt::format("raycast: {} vertices is more than Embree indexes", mesh.vertices.size()));

  RTCDevice device = shared_device();
  impl_->scene = rtcNewScene(device);
  // Robust mode: watertight traversal, so a ray through a shared edge of two
  // faces never slips between them (a hole in a leaf that is not there).
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  // Built once, queried by hundreds of thousands of rays per view: the
  // higher-quality (spatial split) build pays for itself.
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);

  impl_->normals.resize(mesh.faces.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    const Vec3 n = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    const double len = n.norm();
    impl_->normals[f] = len > 0 ? Vec3(n / len) : Vec3::Zero();
  }

  if (!mesh.faces.empty()) {
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                           3 * sizeof(float), mesh.vertices.size()));
    auto* ib = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(std::uint32_t), mesh.faces.size()));
    if (vb == nullptr || ib == nullptr) {
      rtcReleaseGeometry(geom);
      check_device("buffer allocation");
      fail("raycast: Embree buffer allocation failed");
    }
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
      for (int k = 0; k < 3; ++k) vb[3 * i + k] = static_cast<float>(mesh.vertices[i][k]);
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
      for (int k = 0; k < 3; ++k) ib[3 * f + k] = static_cast<std::uint32_t>(mesh.faces[f][k]);
    rtcCommitGeometry(geom);
    rtcAttachGeometry(impl_->scene, geom);
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(impl_->scene);
  check_device("scene build");
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

std::size_t RayCaster::face_count() const noexcept { return impl_->normals.size(); }

Vec3 RayCaster::face_normal(std::int32_t face) const { return impl_->normals[static_cast<std::size_t>(face)]; }

void RayCaster::nearest_packet(const float origin[3], const float* dx, const float* dy, const float* dz,
                               const float* t_far, int count, std::int32_t* faces, float* distances) const {
  if (count < 0 || count > kPacket) fail_usage(fmt::format("raycast: a packet holds 0 to {} rays, got {}", kPacket, count));
  alignas(64) int valid[kPacket];
  alignas(64) RTCRayHit16 rh;
  for (int r = 0; r < kPacket; ++r) {
    const bool on = r < count;
    valid[r] = on ? -1 : 0;
    rh.ray.org_x[r] = origin[0];
    rh.ray.org_y[r] = origin[1];
    rh.ray.org_z[r] = origin[2];
    rh.ray.dir_x[r] = on ? dx[r] : 0.0f;
    rh.ray.dir_y[r] = on ? dy[r] : 0.0f;
    rh.ray.dir_z[r] = on ? dz[r] : 1.0f;
    rh.ray.tnear[r] = 0.0f;
    rh.ray.tfar[r] = on ? t_far[r] : 0.0f;
    rh.ray.time[r] = 0.0f;
    rh.ray.mask[r] = 0xFFFFFFFFu;
    rh.ray.id[r] = static_cast<unsigned>(r);
    rh.ray.flags[r] = 0;
    rh.hit.geomID[r] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID[r] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][r] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect16(valid, impl_->scene, &context, &rh);
  for (int r = 0; r < count; ++r) {
    if (rh.hit.geomID[r] == RTC_INVALID_GEOMETRY_ID) {
      faces[r] = -1;
    } else {
      faces[r] = static_cast<std::int32_t>(rh.hit.primID[r]);
      distances[r] = rh.ray.tfar[r];
    }
  }
}

namespace {

// Embree takes float; an infinite t_far stays infinite, a finite one is
// rounded outwards so that a hit exactly at t_far is not lost to rounding.
float to_far(double t) { return std::isinf(t) ? std::numeric_limits<float>::infinity() : std::nextafter(static_cast<float>(t), std::numeric_limits<float>::infinity()); }

void fill_ray(const Ray& ray, RTCRay& r) {
  r.org_x = static_cast<float>(ray.origin.x());
  r.org_y = static_cast<float>(ray.origin.y());
  r.org_z = static_cast<float>(ray.origin.z());
  r.dir_x = static_cast<float>(ray.direction.x());
  r.dir_y = static_cast<float>(ray.direction.y());
  r.dir_z = static_cast<float>(ray.direction.z());
  r.tnear = static_cast<float>(ray.t_near);
  r.tfar = to_far(ray.t_far);
  r.time = 0.0f;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
}

}  // namespace

RayHit RayCaster::intersect(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  fill_ray(ray, rh.ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  RayHit out;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
  out.face = static_cast<std::int32_t>(rh.hit.primID);
  out.distance = rh.ray.tfar;
  out.u = rh.hit.u;
  out.v = rh.hit.v;
  out.normal = impl_->normals[rh.hit.primID];
  return out;
}

bool RayCaster::occluded(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  RTCRay r;
  fill_ray(ray, r);
  rtcOccluded1(impl_->scene, &context, &r);
  // Embree marks an occluded ray by setting tfar to -inf.
  return r.tfar < 0.0f;
}

void RayCaster::intersect(std::span<const Ray> rays, std::span<RayHit> hits) const {
  if (rays.size() != hits.size())
    fail_usage(fmt::format("raycast: {} rays but room for {} hits", rays.size(), hits.size()));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.size(), 1024), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) hits[i] = intersect(rays[i]);
  });
}

}  // namespace tb
