// Concurrent const calls on one tracer: each thread gets exactly the answers of a lone call.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <thread>
#include <vector>

#include "backend_test.h"
#include "random_scene.h"

namespace urbanray::rt::testing {
namespace {

class ThreadSafetyTest : public BackendTest {};

bool identical(const Hit& a, const Hit& b) {
  return a.patch_id == b.patch_id && a.primitive_id == b.primitive_id &&
         std::memcmp(&a.distance, &b.distance, sizeof(a.distance)) == 0 &&
         a.face_uv_m == b.face_uv_m && a.front == b.front;
}

TEST_P(ThreadSafetyTest, TwoThreadsOnOneTracerGetIdenticalResults) {
  const mesh::Mesh mesh = make_random_primitive_mesh(31, 200);
  const auto tracer = make_tracer(mesh);
  const std::vector<Ray> rays = make_random_rays(mesh, 32, 8000);
  // A backend may trace coherent and incoherent batches with different code (Embree's
  // packet kernels round differently), so each mode has its own lone-call answer.
  const std::array<Coherence, 2> modes = {Coherence::incoherent, Coherence::coherent};
  std::array<std::vector<Hit>, 2> expected_hits;
  std::array<std::vector<std::uint8_t>, 2> expected_occluded;
  for (std::size_t m = 0; m < modes.size(); ++m) {
    expected_hits[m] = intersect_all(*tracer, rays, modes[m]);
    expected_occluded[m] = occluded_all(*tracer, rays, modes[m]);
  }

  constexpr int kRepeats = 3;
  std::vector<std::vector<Hit>> hits(2 * kRepeats);
  std::vector<std::vector<std::uint8_t>> occluded(2 * kRepeats);
  const auto work = [&](int thread) {
    for (int r = 0; r < kRepeats; ++r) {
      const Coherence coherence = modes[r % 2];
      hits[thread * kRepeats + r] = intersect_all(*tracer, rays, coherence);
      occluded[thread * kRepeats + r] = occluded_all(*tracer, rays, coherence);
    }
  };
  std::thread first(work, 0);
  std::thread second(work, 1);
  first.join();
  second.join();

  for (std::size_t run = 0; run < hits.size(); ++run) {
    const std::size_t m = (run % kRepeats) % 2;
    ASSERT_EQ(hits[run].size(), rays.size());
    for (std::size_t i = 0; i < rays.size(); ++i) {
      ASSERT_TRUE(identical(hits[run][i], expected_hits[m][i])) << "run " << run << " ray " << i;
      ASSERT_EQ(occluded[run][i], expected_occluded[m][i]) << "run " << run << " ray " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllBackends, ThreadSafetyTest, ::testing::ValuesIn(built_backends()),
                         backend_name);

}  // namespace
}  // namespace urbanray::rt::testing
