// The ceiling: raw Embree 3 on the same mesh and the same rays as rt_bench.cpp, with nothing
// of urbanray's in the timed loop. Its own device and scene (one quad geometry, MEDIUM
// quality, no scene flags), the rays prebuilt as RTCRayHit16 / RTCRay16 packets, blocks of
// 16 packets in parallel with TBB, rtcIntersect16 / rtcOccluded16. Each packet's tfar (and
// geomID) is reset before it is traced again: the least any caller must do.
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

#include "bench_cities.h"
#include "bench_registry.h"
#include "viewfactor_bench.h"

namespace urbanray::bench {
namespace {

constexpr std::size_t kPacketSize = 16;
constexpr std::size_t kPacketsPerBlock = 16;

void throw_on_error(void* /*user*/, RTCError error, const char* message) {
  throw std::runtime_error("Embree error " + std::to_string(static_cast<int>(error)) + ": " +
                           message);
}

// A device and a committed scene of the mesh's quads.
class RawScene {
 public:
  explicit RawScene(const mesh::Mesh& mesh) {
    device_ = rtcNewDevice("");
    if (device_ == nullptr) throw std::runtime_error("cannot create the Embree device");
    rtcSetDeviceErrorFunction(device_, throw_on_error, nullptr);
    scene_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_MEDIUM);
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_QUAD);
    rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_MEDIUM);
    void* vertices = rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                             3 * sizeof(float), mesh.vertices.size());
    std::memcpy(vertices, mesh.vertices.data(), mesh.vertices.size() * 3 * sizeof(float));
    void* indices = rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4,
                                            4 * sizeof(std::uint32_t), mesh.primitives.size());
    std::memcpy(indices, mesh.primitives.data(),
                mesh.primitives.size() * 4 * sizeof(std::uint32_t));
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(scene_);
  }
  ~RawScene() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  RawScene(const RawScene&) = delete;
  RawScene& operator=(const RawScene&) = delete;

  RTCScene scene() const { return scene_; }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

const RawScene& raw_scene(std::size_t building_count) {
  static std::map<std::size_t, std::unique_ptr<RawScene>> scenes;
  auto& scene = scenes[building_count];
  if (!scene) scene = std::make_unique<RawScene>(bench_city(building_count).mesh);
  return *scene;
}

// Embree reads a 16-wide valid mask with aligned 64-byte loads.
struct alignas(64) ValidMask {
  std::array<int, kPacketSize> lanes;
};

// Rays as packets, built once outside the timed loop.
struct Packets {
  std::vector<RTCRayHit16> packets;
  std::vector<ValidMask> valid;
  std::vector<std::array<float, kPacketSize>> tfar;  // each packet's t_max, to reset
};

Packets make_packets(const std::vector<rt::Ray>& rays) {
  Packets result;
  const std::size_t count = (rays.size() + kPacketSize - 1) / kPacketSize;
  result.packets.resize(count);
  result.valid.resize(count);
  result.tfar.resize(count);
  for (std::size_t p = 0; p < count; ++p) {
    RTCRayHit16& packet = result.packets[p];
    std::memset(&packet, 0, sizeof(packet));
    for (std::size_t lane = 0; lane < kPacketSize; ++lane) {
      const std::size_t i = p * kPacketSize + lane;
      const bool active = i < rays.size();
      const rt::Ray ray = active ? rays[i] : rt::Ray{};
      packet.ray.org_x[lane] = ray.origin.x;
      packet.ray.org_y[lane] = ray.origin.y;
      packet.ray.org_z[lane] = ray.origin.z;
      packet.ray.dir_x[lane] = ray.direction.x;
      packet.ray.dir_y[lane] = ray.direction.y;
      packet.ray.dir_z[lane] = ray.direction.z;
      packet.ray.tnear[lane] = ray.t_min;
      packet.ray.tfar[lane] = ray.t_max;
      packet.ray.mask[lane] = 0xFFFFFFFFu;
      packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
      result.valid[p].lanes[lane] = active ? -1 : 0;
      result.tfar[p][lane] = ray.t_max;
    }
  }
  return result;
}

template <typename TracePacket>
void for_each_packet_block(std::size_t packet_count, const TracePacket& trace) {
  const std::size_t blocks = (packet_count + kPacketsPerBlock - 1) / kPacketsPerBlock;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      const std::size_t end =
                          std::min(packet_count, range.end() * kPacketsPerBlock);
                      for (std::size_t p = range.begin() * kPacketsPerBlock; p < end; ++p) trace(p);
                    });
}

void run_intersect(benchmark::State& state, const std::vector<rt::Ray>& rays,
                   RTCIntersectContextFlags flags) {
  const auto building_count = static_cast<std::size_t>(state.range(0));
  const RTCScene scene = raw_scene(building_count).scene();
  Packets packets = make_packets(rays);
  for (auto _ : state) {
    for_each_packet_block(packets.packets.size(), [&](std::size_t p) {
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      context.flags = flags;
      RTCRayHit16& packet = packets.packets[p];
      std::copy_n(packets.tfar[p].data(), kPacketSize, packet.ray.tfar);
      std::fill_n(packet.hit.geomID, kPacketSize, RTC_INVALID_GEOMETRY_ID);
      rtcIntersect16(packets.valid[p].lanes.data(), scene, &context, &packet);
    });
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rays.size()));
}

}  // namespace

void BM_RawEmbree_WallRays_Occluded(benchmark::State& state) {
  const auto building_count = static_cast<std::size_t>(state.range(0));
  const std::vector<rt::Ray>& rays = bench_city(building_count).wall_rays;
  const RTCScene scene = raw_scene(building_count).scene();
  Packets packets = make_packets(rays);
  for (auto _ : state) {
    for_each_packet_block(packets.packets.size(), [&](std::size_t p) {
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
      RTCRay16& packet = packets.packets[p].ray;
      std::copy_n(packets.tfar[p].data(), kPacketSize, packet.tfar);
      rtcOccluded16(packets.valid[p].lanes.data(), scene, &context, &packet);
    });
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rays.size()));
}

void BM_RawEmbree_WallRays_ClosestHit(benchmark::State& state) {
  run_intersect(state, bench_city(static_cast<std::size_t>(state.range(0))).wall_rays,
                RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT);
}

void BM_RawEmbree_CameraRays_ClosestHit(benchmark::State& state) {
  run_intersect(state, bench_city(static_cast<std::size_t>(state.range(0))).camera_rays,
                RTC_INTERSECT_CONTEXT_FLAG_COHERENT);
}

void BM_RawEmbree_ViewFactorRays_ClosestHit(benchmark::State& state) {
  run_intersect(state, view_factor_rays(view_factor_sampling_of(state)),
                RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT);
}

}  // namespace urbanray::bench
