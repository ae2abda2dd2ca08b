// embree_tracer.cpp: build an Embree scene from the grid-space triangles and trace it.
#include "embree_tracer.h"

#include "embree_backend.h"

#include <cstring>

#include "common/error.h"
#include "common/portable/ray_triangle.h"

namespace ls {
namespace {

// Every Embree error ends up here; it is recorded (an exception must not cross
// Embree's C frames) and turned into an ls::Error by check_embree().
void record_embree_error(void* user, RTCError code, const char* message) {
  auto* first_error = static_cast<std::string*>(user);
  if (code != RTC_ERROR_NONE && first_error->empty()) *first_error = message ? message : "unknown error";
}

RTCRay to_embree_ray(const ls_ray& r) {
  RTCRay e;
  e.org_x = r.o.x;
  e.org_y = r.o.y;
  e.org_z = r.o.z;
  e.dir_x = r.d.x;
  e.dir_y = r.d.y;
  e.dir_z = r.d.z;
  e.tnear = r.tmin;
  e.tfar = r.tmax;
  e.time = 0.0f;
  e.mask = 0xFFFFFFFFu;
  e.id = 0;
  e.flags = 0;
  return e;
}

}  // namespace

EmbreeTracer::EmbreeTracer(const GridScene& gs, EmbreeHitDistance distance) : grid_scene_(&gs), distance_(distance) {
  // 1. A device, with errors routed to one place.
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw Error("Embree: could not create a device");
  rtcSetDeviceErrorFunction(device_, record_embree_error, &error_);

  // 2. A robust scene: the ground truth must not trade accuracy for speed.
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);

  // 3. One triangle geometry: the snapped vertices (exact floats), 3 per triangle,
  //    so that Embree's primID is our primitive id.
  RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  const size_t n = gs.triangle_count();
  auto* vertices = static_cast<float*>(
      rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * n));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), n));
  for (size_t i = 0; i < 3 * n; ++i) {
    vertices[3 * i + 0] = gs.triangle_vertices[i].x;
    vertices[3 * i + 1] = gs.triangle_vertices[i].y;
    vertices[3 * i + 2] = gs.triangle_vertices[i].z;
    indices[i] = static_cast<unsigned>(i);
  }
  vertex_bytes_ = 3 * n * 3 * sizeof(float);
  index_bytes_ = n * 3 * sizeof(unsigned);

  // 4. Commit the geometry, attach it, build the BVH.
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene_, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene_);
  if (!error_.empty()) throw Error("Embree: " + error_);
}

EmbreeTracer::~EmbreeTracer() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

Hit EmbreeTracer::closest_hit(const ls_ray& ray, TraceCounters& counters) const {
  ++counters.rays;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray = to_embree_ray(ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &rh);
  Hit hit;
  if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
    hit.t = rh.ray.tfar;
    hit.primitive = rh.hit.primID;
    if (distance_ == EmbreeHitDistance::plane) {
      const ls_vec3f* v = &grid_scene_->triangle_vertices[3 * static_cast<size_t>(hit.primitive)];
      hit.t = ls_plane_distance(ray, v[0], v[1], v[2], hit.t);
    }
  }
  return hit;
}

bool EmbreeTracer::occluded(const ls_ray& ray, TraceCounters& counters) const {
  ++counters.rays;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r = to_embree_ray(ray);
  rtcOccluded1(scene_, &context, &r);
  return r.tfar < 0.0f;  // Embree sets tfar to -inf when something blocks the ray
}

std::map<std::string, uint64_t> EmbreeTracer::buffer_bytes() const {
  return {{"embree_vertices", vertex_bytes_}, {"embree_indices", index_bytes_}};
}

// The factory of embree_backend.h.
bool embree_in_build() { return true; }

std::unique_ptr<Tracer> make_embree_tracer(const GridScene& scene) { return std::make_unique<EmbreeTracer>(scene); }

}  // namespace ls
