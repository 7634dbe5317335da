// Same seed -> bit-identical results, whatever the number of threads; another seed differs.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include "view_factor_scenes.h"
#include "viewfactor/view_factors.h"

namespace urbanray::viewfactor {
namespace {

ViewFactors run(const testing::Prepared& p, std::uint64_t seed) {
  ViewFactorSettings settings;
  settings.rays_per_batch = 4096;  // several batches
  return compute_view_factors(*p.mesh, p.elements, *p.tracer, settings, seed);
}

TEST(ViewFactorDeterminism, SameSeedGivesIdenticalResultsForAnyThreadCount) {
  const auto p = testing::prepare(testing::street_canyon(1.0, 2.0, 12.0));
  const ViewFactors reference = run(p, 11);
  testing::expect_identical(reference, run(p, 11));
  {
    const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    testing::expect_identical(reference, run(p, 11));
  }
  {
    const tbb::global_control two_threads(tbb::global_control::max_allowed_parallelism, 2);
    testing::expect_identical(reference, run(p, 11));
  }
}

TEST(ViewFactorDeterminism, BatchSizeDoesNotChangeResults) {
  const auto p = testing::prepare(testing::street_canyon(1.0, 2.0, 12.0));
  ViewFactorSettings one_point_batches;
  one_point_batches.rays_per_batch = 1;
  testing::expect_identical(
      run(p, 11), compute_view_factors(*p.mesh, p.elements, *p.tracer, one_point_batches, 11));
}

TEST(ViewFactorDeterminism, AnotherSeedGivesOtherSamples) {
  const auto p = testing::prepare(testing::street_canyon(1.0, 2.0, 12.0));
  EXPECT_NE(run(p, 11).factors.factor, run(p, 12).factors.factor);
}

}  // namespace
}  // namespace urbanray::viewfactor
