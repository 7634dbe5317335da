// Random cities of box buildings, the test and benchmark scenes of the ray tracers (and the
// city of docs/ray-tracing.md).
#pragma once

#include <cstddef>
#include <cstdint>

#include "scene/scene.h"

namespace urbanray::support {

// building_count boxes 5-60 m long and wide and 5-150 m tall (uniform), every second one
// rotated by a uniform angle in [0, 90) degrees, the others axis-aligned, standing at z = 0
// with centres uniform on a square ground sized so that the boxes cover about 30% of it
// (boxes may overlap each other and stick out past the ground's edge). Default materials.
// The same arguments give the same scene on every platform.
scene::Scene make_random_box_city(std::size_t building_count, std::uint64_t seed,
                                  double patch_size_m);

}  // namespace urbanray::support
