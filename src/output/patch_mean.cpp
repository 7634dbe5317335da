#include "output/patch_mean.h"

#include "core/check.h"

namespace urbanray::output {

std::vector<double> area_weighted_patch_means(const mesh::ElementTable& elements,
                                              std::span<const double> element_values) {
  UR_CHECK_EQ(element_values.size(), elements.elements.size(), "one value per element");
  UR_CHECK(!elements.first_element_of_patch.empty(), "the element table has its patch index");
  const std::size_t patch_count = elements.first_element_of_patch.size() - 1;
  std::vector<double> means(patch_count, 0.0);
  for (std::size_t patch = 0; patch < patch_count; ++patch) {
    const std::uint32_t first = elements.first_element_of_patch[patch];
    const std::uint32_t last = elements.first_element_of_patch[patch + 1];
    UR_CHECK_LT(first, last, "every patch has an element");
    double area_m2 = 0.0;
    for (std::uint32_t e = first; e < last; ++e) area_m2 += elements.elements[e].area_m2;
    // Weights w_e = A_e / A (or 1 / n without area), so that a patch of one element shows
    // exactly that element's value (w = 1).
    const double count = static_cast<double>(last - first);
    double mean = 0.0;
    for (std::uint32_t e = first; e < last; ++e) {
      const double weight = area_m2 > 0.0 ? elements.elements[e].area_m2 / area_m2 : 1.0 / count;
      mean += weight * element_values[e];
    }
    means[patch] = mean;
  }
  return means;
}

}  // namespace urbanray::output
