// Per-patch values of a per-element field: the area-weighted mean of the patch's elements
// (Element::area_m2), so that a patch shows what its surface does as a whole — e.g. the
// absorbed shortwave of a patch that is half window, half brick. With one element per patch
// (material detail off) it is that element's value.
#pragma once

#include <span>
#include <vector>

#include "mesh/element.h"

namespace urbanray::output {

// One value per patch: sum_e (A_e / A) v_e over the patch's elements, A = sum_e A_e; the plain
// mean when the elements' areas sum to zero. A patch of one element gets exactly its value.
// element_values has one value per element.
std::vector<double> area_weighted_patch_means(const mesh::ElementTable& elements,
                                              std::span<const double> element_values);

}  // namespace urbanray::output
