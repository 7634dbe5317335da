#include "scene/terrain_scene.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <memory>
#include <unordered_map>

#include "core/input_error.h"
#include "scene/city_buildings.h"
#include "scene/raster_scene.h"

namespace urbanray::scene {
namespace {

// The relief's triangles with their shared corners as shared vertices (a TIN lists each
// triangle's corners again), so that the mesh sees which triangles are neighbours.
Terrain terrain_of_relief(const TerrainDescription& description) {
  struct PointKey {
    std::uint64_t x, y, z;
    bool operator==(const PointKey&) const = default;
  };
  struct PointHash {
    std::size_t operator()(const PointKey& k) const {
      return std::hash<std::uint64_t>{}(k.x ^ (k.y * 0x9E3779B97F4A7C15ull) ^
                                        (k.z * 0xC2B2AE3D27D4EB4Full));
    }
  };
  std::unordered_map<PointKey, std::uint32_t, PointHash> index_of;
  std::vector<Vec3> vertices;
  std::vector<Terrain::Triangle> triangles;
  triangles.reserve(description.relief_triangles.size());
  for (const auto& triangle : description.relief_triangles) {
    Terrain::Triangle t{};
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = triangle[k];
      // + 0.0 makes -0 and 0 one key.
      const PointKey key{std::bit_cast<std::uint64_t>(p.x + 0.0),
                         std::bit_cast<std::uint64_t>(p.y + 0.0),
                         std::bit_cast<std::uint64_t>(p.z + 0.0)};
      const auto [it, inserted] =
          index_of.emplace(key, static_cast<std::uint32_t>(vertices.size()));
      if (inserted) vertices.push_back(p);
      t[k] = it->second;
    }
    triangles.push_back(t);
  }
  return Terrain(std::move(vertices), std::move(triangles), description.relief_source);
}

}  // namespace

void add_terrain(const SceneDescription& description, Scene& scene,
                 std::vector<std::string>* warnings) {
  if (!description.terrain) return;
  const TerrainDescription& element = *description.terrain;
  std::shared_ptr<const Terrain> terrain;
  if (element.dem) {
    const RasterGrid dem = read_scene_raster(description, *element.dem);
    adopt_crs(scene, dem.crs, element.where, "<terrain dem=...>", "raster");
    terrain = std::make_shared<Terrain>(terrain_from_dem(dem));
  } else {
    adopt_crs(scene, element.relief_crs, element.where, "<terrain relief=...>", "relief");
    terrain = std::make_shared<Terrain>(terrain_of_relief(element));
  }
  if (terrain->empty()) {
    throw InputError(element.where, "<terrain>: " + terrain->source() +
                                        " has no triangles with an area seen from above");
  }
  if (!scene.ground) {
    scene.ground = ground_over(element.where, terrain->lower_m(), terrain->upper_m());
  } else if (!(scene.ground->x0_m < terrain->upper_m().x &&
               terrain->lower_m().x < scene.ground->x1_m &&
               scene.ground->y0_m < terrain->upper_m().y &&
               terrain->lower_m().y < scene.ground->y1_m)) {
    throw InputError(element.where,
                     "<terrain>: " + terrain->source() +
                         " lies outside the ground's rectangle; give a <ground> over the terrain "
                         "(or none: the terrain's extent is the ground)");
  }
  scene.ground->terrain = terrain;

  std::size_t off_terrain = 0;
  for (Building& building : scene.buildings) {
    // A city building keeps the model's heights (its floors on the ground say where it meets
    // the terrain); a footprint building's base is above the ground it stands on.
    if (!building.hull.empty()) continue;
    const std::optional<double> lowest_m = terrain->lowest_along(building.footprint_m);
    if (!lowest_m) {
      ++off_terrain;
      continue;
    }
    building.ground_height_m = *lowest_m;
    building.base_height_m += *lowest_m;
    // A raster building keeps its roof where the DSM has it, however the ground slopes
    // under it (its cells' mean height above the DEM would put the roof lower on a slope).
    if (building.surface_top_m && *building.surface_top_m - building.base_height_m > 0.0)
      building.height_m = *building.surface_top_m - building.base_height_m;
  }
  if (off_terrain > 0 && warnings) {
    warnings->push_back(element.where.to_string() + ": <terrain>: " + std::to_string(off_terrain) +
                        " buildings stand outside the terrain and stay on z = 0");
  }
}

}  // namespace urbanray::scene
