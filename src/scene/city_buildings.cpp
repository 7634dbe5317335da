#include "scene/city_buildings.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/check.h"
#include "scene/footprint.h"
#include "scene/material_lookup.h"

namespace urbanray::scene {
namespace {

// The footprint <cityConfiguration> and sensor checks use: the outline, seen from above, of
// the building's largest floor, counter-clockwise; its bounding rectangle when it has no
// floor whose outline is simple.
std::vector<Vec2> footprint_of(const std::vector<HullPolygon>& hull) {
  std::vector<Vec2> best;
  double best_area = 0.0;
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi{-lo.x, -lo.y};
  for (const HullPolygon& polygon : hull) {
    for (const Vec3& p : polygon.outer_m) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    if (polygon.kind != HullSurfaceKind::floor) continue;
    std::vector<Vec2> ring;
    for (const Vec3& p : polygon.outer_m) ring.push_back({p.x, p.y});
    ring = without_repeated_points(ring);
    const double area = std::abs(signed_area(ring));
    if (ring.size() < 3 || area <= best_area || find_edge_contact(ring)) continue;
    if (signed_area(ring) < 0) std::reverse(ring.begin(), ring.end());
    best = std::move(ring);
    best_area = area;
  }
  if (!best.empty()) return best;
  return {{lo.x, lo.y}, {hi.x, lo.y}, {hi.x, hi.y}, {lo.x, hi.y}};
}

}  // namespace

std::vector<Building> city_buildings(const CityModelDescription& city, int first_id,
                                     CityHeights heights, std::vector<std::string>* warnings) {
  const CityModel& model = city.model;
  const materials::MaterialCatalog& catalog = materials::MaterialCatalog::builtin();
  const materials::MaterialId wall = lookup_material(city.material, catalog.default_wall());
  const materials::MaterialId roof = lookup_material(city.roof_material, catalog.default_roof());
  std::map<std::string, materials::MaterialId> mapped;
  for (const auto& entry : city.materials) {
    mapped[entry.model_name.value] = lookup_material(entry.material, wall);
  }
  std::map<std::string, std::size_t> unmapped;  // model material -> polygons

  // Step 1: the lowest point of each whole building (a part counts with its parent).
  auto group_of = [](const ModelBuilding& b) {
    return b.parent_id.empty() ? b.attributes.source_id : b.parent_id;
  };
  std::map<std::string, double> lowest_m;
  for (const ModelBuilding& b : model.buildings) {
    double low = std::numeric_limits<double>::infinity();
    for (const HullPolygon& polygon : b.hull) {
      for (const Vec3& p : polygon.outer_m) low = std::min(low, p.z);
    }
    auto [it, inserted] = lowest_m.emplace(group_of(b), low);
    if (!inserted) it->second = std::min(it->second, low);
  }

  // Step 2: each building in input coordinates (reference + point), set on the flat ground or
  // as modelled.
  std::vector<Building> buildings;
  buildings.reserve(model.buildings.size());
  int id = first_id;
  for (const ModelBuilding& b : model.buildings) {
    const Vec3 shift{
        model.reference_m.x, model.reference_m.y,
        heights == CityHeights::as_modelled ? model.reference_m.z : -lowest_m.at(group_of(b))};
    Building building;
    building.id = id++;
    building.where = city.where;
    building.attributes = b.attributes;
    building.wall_material = wall;
    building.roof_material = roof;
    double top_m = -std::numeric_limits<double>::infinity();
    for (const HullPolygon& polygon : b.hull) {
      HullPolygon placed = polygon;
      if (const auto it = mapped.find(polygon.source_material); it != mapped.end()) {
        placed.material = it->second;
      } else if (!polygon.source_material.empty()) {
        ++unmapped[polygon.source_material];
      }
      for (Vec3& p : placed.outer_m) {
        p = p + shift;
        top_m = std::max(top_m, p.z);
      }
      for (auto& hole : placed.holes_m) {
        for (Vec3& p : hole) p = p + shift;
      }
      building.hull.push_back(std::move(placed));
    }
    // The part's own base: where its lowest point is, above its building's lowest.
    double base_m = std::numeric_limits<double>::infinity();
    for (const HullPolygon& polygon : building.hull) {
      for (const Vec3& p : polygon.outer_m) base_m = std::min(base_m, p.z);
    }
    building.base_height_m = heights == CityHeights::on_flat_ground && base_m < 1e-9 ? 0.0 : base_m;
    building.height_m = top_m - building.base_height_m;
    UR_CHECK_GT(building.height_m, 0.0, "a cleaned hull has area, so extent in height");
    building.footprint_m = footprint_of(building.hull);
    buildings.push_back(std::move(building));
  }
  if (!unmapped.empty() && warnings) {
    std::string names;
    for (const auto& [name, count] : unmapped) {
      names += (names.empty() ? "" : ", ") + name + " (" + std::to_string(count) + ")";
    }
    warnings->push_back(city.where.to_string() + ": " + city.label +
                        ": model materials without a <material obj=... is=...> in the scene "
                        "take the wall and roof materials: " +
                        names);
  }
  return buildings;
}

int next_free_building_id(const std::vector<Building>& buildings) {
  int next = 1;
  for (const Building& building : buildings) next = std::max(next, building.id + 1);
  return next;
}

Ground ground_over(const FileLocation& where, Vec2 lower_m, Vec2 upper_m) {
  Ground ground;
  ground.where = where;
  ground.material = materials::MaterialCatalog::builtin().default_ground();
  ground.x0_m = lower_m.x;
  ground.y0_m = lower_m.y;
  ground.x1_m = upper_m.x;
  ground.y1_m = upper_m.y;
  return ground;
}

Ground ground_around(const std::vector<Building>& buildings, const FileLocation& where) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  // The margin: the tallest top above the lowest base (on the flat ground, the tallest
  // building's height).
  double highest_top_m = 0.0, lowest_base_m = 0.0;
  if (!buildings.empty()) {
    highest_top_m = -std::numeric_limits<double>::infinity();
    lowest_base_m = std::numeric_limits<double>::infinity();
  }
  for (const Building& building : buildings) {
    for (const Vec2& p : building.footprint_m) {
      x0 = std::min(x0, p.x);
      y0 = std::min(y0, p.y);
      x1 = std::max(x1, p.x);
      y1 = std::max(y1, p.y);
    }
    for (const HullPolygon& polygon : building.hull) {
      for (const Vec3& p : polygon.outer_m) {
        x0 = std::min(x0, p.x);
        y0 = std::min(y0, p.y);
        x1 = std::max(x1, p.x);
        y1 = std::max(y1, p.y);
      }
    }
    highest_top_m = std::max(highest_top_m, building.top_m());
    lowest_base_m = std::min(lowest_base_m, building.base_height_m);
  }
  const double margin_m = std::max(highest_top_m - lowest_base_m, 0.0);
  return ground_over(where, {x0 - margin_m, y0 - margin_m}, {x1 + margin_m, y1 + margin_m});
}

}  // namespace urbanray::scene
