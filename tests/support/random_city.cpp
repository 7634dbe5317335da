#include "support/random_city.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "materials/material_catalog.h"
#include "support/random.h"

namespace urbanray::support {
namespace {

constexpr double kMinWidth_m = 5.0;
constexpr double kMaxWidth_m = 60.0;
constexpr double kMinHeight_m = 5.0;
constexpr double kMaxHeight_m = 150.0;
constexpr double kGroundCover = 0.3;
// A unit square about the origin, counter-clockwise seen from above.
constexpr std::array<Vec2, 4> kUnitCorners = {{{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}};

}  // namespace

scene::Scene make_random_box_city(std::size_t building_count, std::uint64_t seed,
                                  double patch_size_m) {
  const auto& catalog = materials::MaterialCatalog::builtin();
  scene::Scene scene;
  scene.name = "random_box_city_" + std::to_string(building_count) + "_" + std::to_string(seed);
  scene.settings.patch_size_m = patch_size_m;
  scene.settings.seed = seed;

  // Mean footprint area E[length] * E[width] (independent draws) over the cover fraction.
  const double mean_width_m = 0.5 * (kMinWidth_m + kMaxWidth_m);
  const double ground_area_m2 = static_cast<double>(std::max<std::size_t>(building_count, 1)) *
                                mean_width_m * mean_width_m / kGroundCover;
  const double half_side_m = 0.5 * std::sqrt(ground_area_m2);
  scene::Ground ground;
  ground.material = catalog.default_ground();
  ground.x0_m = ground.y0_m = -half_side_m;
  ground.x1_m = ground.y1_m = half_side_m;
  scene.ground = ground;

  // Centres keep half a mean box width from the edge, so that most boxes stand wholly on
  // the ground.
  const double centre_range_m = std::max(0.0, half_side_m - 0.5 * mean_width_m);
  Random random(seed);
  scene.buildings.reserve(building_count);
  for (std::size_t i = 0; i < building_count; ++i) {
    const double length_m = random.uniform(kMinWidth_m, kMaxWidth_m);
    const double width_m = random.uniform(kMinWidth_m, kMaxWidth_m);
    const double height_m = random.uniform(kMinHeight_m, kMaxHeight_m);
    const double rotation_deg = i % 2 == 1 ? random.uniform(0.0, 90.0) : 0.0;
    const Vec2 centre{random.uniform(-centre_range_m, centre_range_m),
                      random.uniform(-centre_range_m, centre_range_m)};

    scene::Building building;
    building.id = static_cast<int>(i + 1);
    building.height_m = height_m;
    building.roof_u_axis_deg = rotation_deg;
    building.wall_material = catalog.default_wall();
    building.roof_material = catalog.default_roof();
    // Corners counter-clockwise seen from above: the rectangle [-L/2, L/2] x [-W/2, W/2]
    // rotated counter-clockwise by rotation_deg about its centre.
    const double angle = rotation_deg * std::numbers::pi / 180.0;
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    for (const Vec2& corner : kUnitCorners) {
      const double lx = corner.x * length_m;
      const double ly = corner.y * width_m;
      building.footprint_m.push_back({centre.x + c * lx - s * ly, centre.y + s * lx + c * ly});
    }
    scene.buildings.push_back(std::move(building));
  }
  return scene;
}

}  // namespace urbanray::support
