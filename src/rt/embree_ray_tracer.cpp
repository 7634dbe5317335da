#include "rt/embree_ray_tracer.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <type_traits>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/check.h"

namespace urbanray::rt {
namespace {

constexpr std::size_t kPacketSize = 16;
// Rays per parallel task: 16 packets, large enough to amortise scheduling, small enough to
// balance two to a few dozen cores on batches of ~10^4 rays.
constexpr std::size_t kRaysPerBlock = 256;

static_assert(sizeof(Vec3f) == 3 * sizeof(float), "Vec3f is three packed floats");
static_assert(sizeof(std::array<std::uint32_t, 4>) == 4 * sizeof(std::uint32_t),
              "a primitive is four packed indices");
// load_packet reads a Ray as eight packed floats: origin, direction, t_min, t_max.
static_assert(sizeof(Ray) == 8 * sizeof(float) && offsetof(Ray, direction) == 12 &&
                  offsetof(Ray, t_min) == 24 && offsetof(Ray, t_max) == 28,
              "a Ray is eight packed floats");

// The valid mask of a 16-wide packet; Embree reads it with aligned 64-byte loads, as it
// does the packet itself.
struct alignas(64) ValidMask {
  std::array<int, kPacketSize> lanes;
};

struct GeometryRelease {
  void operator()(RTCGeometry geometry) const { rtcReleaseGeometry(geometry); }
};
using GeometryHandle = std::unique_ptr<std::remove_pointer_t<RTCGeometry>, GeometryRelease>;

RTCIntersectContext make_context(Coherence coherence) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  // Never mark incoherent rays coherent: it makes Embree 2-4x slower on them.
  context.flags = coherence == Coherence::coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT
                                                   : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  return context;
}

// The fields of a packet that no ray sets and Embree never changes: set once per block.
void init_packet(RTCRay16& packet) {
  std::fill_n(packet.time, kPacketSize, 0.0f);
  std::fill_n(packet.mask, kPacketSize, 0xFFFFFFFFu);
  std::fill_n(packet.flags, kPacketSize, 0u);
  std::fill_n(packet.id, kPacketSize, 0u);
}

// Rays [0, count) of `rays` into lanes [0, count) of the packet (AoS to SoA). RTCRay16 is the
// `ray` member of RTCRayHit16, so one routine serves both queries.
void load_packet(const Ray* rays, std::size_t count, RTCRay16& packet) {
  std::size_t lane = 0;
#if defined(__SSE__)
  // Four rays at a time: two 4x4 transposes of (origin, direction, t_min, t_max).
  for (; lane + 4 <= count; lane += 4) {
    const float* ray = reinterpret_cast<const float*>(rays + lane);
    __m128 a0 = _mm_loadu_ps(ray);      // ox oy oz dx of ray 0
    __m128 a1 = _mm_loadu_ps(ray + 8);  // ... of ray 1
    __m128 a2 = _mm_loadu_ps(ray + 16);
    __m128 a3 = _mm_loadu_ps(ray + 24);
    __m128 b0 = _mm_loadu_ps(ray + 4);  // dy dz t_min t_max of ray 0
    __m128 b1 = _mm_loadu_ps(ray + 12);
    __m128 b2 = _mm_loadu_ps(ray + 20);
    __m128 b3 = _mm_loadu_ps(ray + 28);
    _MM_TRANSPOSE4_PS(a0, a1, a2, a3);
    _MM_TRANSPOSE4_PS(b0, b1, b2, b3);
    _mm_store_ps(packet.org_x + lane, a0);
    _mm_store_ps(packet.org_y + lane, a1);
    _mm_store_ps(packet.org_z + lane, a2);
    _mm_store_ps(packet.dir_x + lane, a3);
    _mm_store_ps(packet.dir_y + lane, b0);
    _mm_store_ps(packet.dir_z + lane, b1);
    _mm_store_ps(packet.tnear + lane, b2);
    _mm_store_ps(packet.tfar + lane, b3);
  }
#endif
  for (; lane < count; ++lane) {
    const Ray& ray = rays[lane];
    packet.org_x[lane] = ray.origin.x;
    packet.org_y[lane] = ray.origin.y;
    packet.org_z[lane] = ray.origin.z;
    packet.dir_x[lane] = ray.direction.x;
    packet.dir_y[lane] = ray.direction.y;
    packet.dir_z[lane] = ray.direction.z;
    packet.tnear[lane] = ray.t_min;
    packet.tfar[lane] = ray.t_max;
  }
}

// Lanes [count, 16) off, holding harmless numbers. Only the last packet of a batch can be
// partial, so the mask never needs switching back on.
void switch_off_tail(std::size_t count, RTCRay16& packet, ValidMask& valid) {
  for (std::size_t lane = count; lane < kPacketSize; ++lane) {
    valid.lanes[lane] = 0;
    packet.org_x[lane] = packet.org_y[lane] = packet.org_z[lane] = 0.0f;
    packet.dir_x[lane] = packet.dir_y[lane] = packet.dir_z[lane] = 0.0f;
    packet.tnear[lane] = 0.0f;
    packet.tfar[lane] = -kInfinity;
  }
}

// A block's scratch: one packet, reused for each of its packets of rays.
template <typename Packet>
struct Scratch {
  Packet packet;  // RTC_ALIGN(64) by its declaration
  ValidMask valid;

  Scratch() {
    if constexpr (std::is_same_v<Packet, RTCRayHit16>) {
      init_packet(packet.ray);
    } else {
      init_packet(packet);
    }
    valid.lanes.fill(-1);
  }
  RTCRay16& ray() {
    if constexpr (std::is_same_v<Packet, RTCRayHit16>) {
      return packet.ray;
    } else {
      return packet;
    }
  }
  // Rays [0, count) into the packet.
  void load(const Ray* rays, std::size_t count) {
    load_packet(rays, count, ray());
    if (count < kPacketSize) switch_off_tail(count, ray(), valid);
  }
};

// Calls trace(scratch, first, count) for every packet of rays [0, ray_count), blocks of
// packets in parallel, each block with its own scratch. Packets are consecutive rays, so
// 4x4 pixel tiles stay together.
template <typename Packet, typename TracePacket>
void for_each_packet(std::size_t ray_count, const TracePacket& trace) {
  const std::size_t block_count = (ray_count + kRaysPerBlock - 1) / kRaysPerBlock;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, block_count),
                    [&](const tbb::blocked_range<std::size_t>& blocks) {
                      Scratch<Packet> scratch;
                      const std::size_t end = std::min(ray_count, blocks.end() * kRaysPerBlock);
                      for (std::size_t first = blocks.begin() * kRaysPerBlock; first < end;
                           first += kPacketSize) {
                        trace(scratch, first, std::min(kPacketSize, end - first));
                      }
                    });
}

}  // namespace

EmbreeRayTracer::EmbreeRayTracer(const mesh::Mesh& mesh, PrimitiveSet set)
    : geometry_(mesh, set), mapper_(geometry_.mapper()) {
  const std::span<const Vec3f> mesh_vertices = geometry_.vertices();
  const std::span<const std::array<std::uint32_t, 4>> primitives = geometry_.primitives();
  scene_.reset(rtcNewScene(device_.handle()));
  // MEDIUM quality and no scene flags: the fastest choice for these scenes
  // (embree-ceiling.md).
  rtcSetSceneBuildQuality(scene_.get(), RTC_BUILD_QUALITY_MEDIUM);
  if (!primitives.empty()) {
    const GeometryHandle geometry(rtcNewGeometry(device_.handle(), RTC_GEOMETRY_TYPE_QUAD));
    rtcSetGeometryBuildQuality(geometry.get(), RTC_BUILD_QUALITY_MEDIUM);
    // Embree may read each vertex with a 16-byte load, i.e. 4 bytes past the last one;
    // buffers it allocates itself are padded for that, so the vertices are copied there.
    void* vertices =
        rtcSetNewGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                sizeof(Vec3f), mesh_vertices.size());
    std::memcpy(vertices, mesh_vertices.data(), mesh_vertices.size() * sizeof(Vec3f));
    // Index buffers have no padding rule: Embree reads the primitives in place.
    rtcSetSharedGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4,
                               primitives.data(), 0, sizeof(primitives[0]), primitives.size());
    rtcCommitGeometry(geometry.get());
    // The one geometry, so geomID 0 and Embree's primID is the primitive's index.
    rtcAttachGeometryByID(scene_.get(), geometry.get(), 0);
  }
  rtcCommitScene(scene_.get());
}

void EmbreeRayTracer::intersect(std::span<const Ray> rays, std::span<Hit> hits,
                                Coherence coherence) const {
  UR_CHECK_EQ(hits.size(), rays.size(), "one hit per ray");
  RTCScene scene = scene_.get();
  const RTCIntersectContext context_template = make_context(coherence);
  for_each_packet<RTCRayHit16>(
      rays.size(), [&](Scratch<RTCRayHit16>& scratch, std::size_t first, std::size_t count) {
        RTCRayHit16& packet = scratch.packet;
        RTCIntersectContext context = context_template;
        scratch.load(rays.data() + first, count);
        std::fill_n(packet.hit.geomID, kPacketSize, RTC_INVALID_GEOMETRY_ID);
        rtcIntersect16(scratch.valid.lanes.data(), scene, &context, &packet);
        // Incoherent hits scatter over the mesh: start the packet's table loads together so
        // that their cache misses overlap. (Coherent packets mostly hit one face.)
        if (coherence == Coherence::incoherent) {
          for (std::size_t lane = 0; lane < count; ++lane) {
            if (packet.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID) {
              mapper_.prefetch(packet.hit.primID[lane]);
            }
          }
        }
        // Face (u, v) only for hits. Embree leaves origin and direction as they were loaded.
        Hit* out = hits.data() + first;
        for (std::size_t lane = 0; lane < count; ++lane) {
          if (packet.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) {
            HitMapper::clear(out[lane]);
          } else {
            mapper_.map({packet.ray.org_x[lane], packet.ray.org_y[lane], packet.ray.org_z[lane]},
                        {packet.ray.dir_x[lane], packet.ray.dir_y[lane], packet.ray.dir_z[lane]},
                        packet.hit.primID[lane], packet.ray.tfar[lane], out[lane]);
          }
        }
      });
}

void EmbreeRayTracer::occluded(std::span<const Ray> rays, std::span<std::uint8_t> occluded,
                               Coherence coherence) const {
  UR_CHECK_EQ(occluded.size(), rays.size(), "one result per ray");
  RTCScene scene = scene_.get();
  const RTCIntersectContext context_template = make_context(coherence);
  for_each_packet<RTCRay16>(rays.size(),
                            [&](Scratch<RTCRay16>& scratch, std::size_t first, std::size_t count) {
                              RTCRay16& packet = scratch.packet;
                              RTCIntersectContext context = context_template;
                              scratch.load(rays.data() + first, count);
                              rtcOccluded16(scratch.valid.lanes.data(), scene, &context, &packet);
                              // Embree marks an occluded ray by setting its tfar to -infinity.
                              for (std::size_t lane = 0; lane < count; ++lane) {
                                occluded[first + lane] = packet.tfar[lane] == -kInfinity ? 1 : 0;
                              }
                            });
}

}  // namespace urbanray::rt
