#include "output/patch_mean.h"

#include <vector>

#include <gtest/gtest.h>

#include "output/output_test_meshes.h"

namespace urbanray::output {
namespace {

TEST(PatchMean, AreaWeightedOverThePatchsElements) {
  const mesh::ElementTable elements = testing::two_patch_elements();
  // Patch 0: elements of 1 m2 and 3 m2 -> (1 * 8 + 3 * 4) / 4 = 5; patch 1: its one element.
  EXPECT_EQ(area_weighted_patch_means(elements, std::vector<double>{8.0, 4.0, -2.5}),
            (std::vector<double>{5.0, -2.5}));
}

TEST(PatchMean, ZeroAreaPatchTakesThePlainMean) {
  mesh::ElementTable elements = testing::two_patch_elements();
  elements.elements[0].area_m2 = 0.0;
  elements.elements[1].area_m2 = 0.0;
  EXPECT_EQ(area_weighted_patch_means(elements, std::vector<double>{8.0, 4.0, 1.0}),
            (std::vector<double>{6.0, 1.0}));
}

}  // namespace
}  // namespace urbanray::output
