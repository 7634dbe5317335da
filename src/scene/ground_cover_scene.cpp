#include "scene/ground_cover_scene.h"

#include <gdal_alg.h>
#include <gdal_priv.h>
#include <ogr_geometry.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "core/check.h"
#include "core/input_error.h"
#include "core/joined.h"
#include "scene/material_lookup.h"

namespace urbanray::scene {
namespace {

// The material of each type for one <city>: the defaults, then its <cover> entries.
std::map<GroundCoverType, materials::MaterialId> cover_materials(const CityModelDescription& city,
                                                                 materials::MaterialId ground) {
  const materials::MaterialCatalog& catalog = materials::MaterialCatalog::builtin();
  std::map<GroundCoverType, materials::MaterialId> materials;
  for (const GroundCoverMaterial& entry : kGroundCoverMaterials) {
    materials[entry.type] =
        entry.material != nullptr ? catalog.find(entry.material).value_or(ground) : ground;
  }
  for (const auto& entry : city.covers) {
    const std::optional<GroundCoverType> type = ground_cover_type(entry.type.value);
    if (!type) {
      throw InputError(entry.type.where, entry.type.label + ": unknown ground cover type '" +
                                             entry.type.value +
                                             "'; valid: " + joined(ground_cover_type_names()));
    }
    materials[*type] = lookup_material(std::optional<Located<std::string>>(entry.material), ground);
  }
  return materials;
}

// A polygon with holes as GDAL's geometry, moved by `offset`.
std::unique_ptr<OGRPolygon> ogr_polygon(const PolygonWithHoles& polygon, Vec2 offset) {
  auto result = std::make_unique<OGRPolygon>();
  auto add_ring = [&](const std::vector<Vec2>& points) {
    OGRLinearRing ring;
    for (const Vec2& p : points) ring.addPoint(p.x + offset.x, p.y + offset.y);
    ring.closeRings();
    result->addRing(&ring);
  };
  add_ring(polygon.outer);
  for (const auto& hole : polygon.holes) add_ring(hole);
  return result;
}

}  // namespace

void add_ground_covers(const SceneDescription& description, Scene& scene) {
  if (!description.buildings) return;
  // Step 1: every cover with its material, in the input's coordinates.
  struct Burn {
    std::unique_ptr<OGRPolygon> polygon;
    materials::MaterialId material;
  };
  std::vector<Burn> burns;
  for (const CityModelDescription& city : description.buildings->cities) {
    if (city.model.ground_covers.empty()) continue;
    UR_CHECK(scene.ground.has_value(), "a scene with a city model has a ground");
    const auto materials = cover_materials(city, scene.ground->material);
    const Vec2 offset{city.model.reference_m.x, city.model.reference_m.y};
    for (const GroundCover& cover : city.model.ground_covers) {
      for (const PolygonWithHoles& polygon : cover.polygons_m) {
        burns.push_back({ogr_polygon(polygon, offset), materials.at(cover.type)});
      }
    }
  }
  if (burns.empty()) return;
  Ground& ground = *scene.ground;

  // Step 2: the grid they are burnt onto.
  materials::MaterialGrid grid;
  if (ground.land_cover) {
    grid = *ground.land_cover;
  } else {
    const double cell_m = 0.5 * scene.settings.patch_size_m;
    grid.origin_m = {ground.x0_m, ground.y0_m};
    grid.cell_m = {cell_m, cell_m};
    grid.columns = std::max(1, static_cast<int>(std::ceil((ground.x1_m - ground.x0_m) / cell_m)));
    grid.rows = std::max(1, static_cast<int>(std::ceil((ground.y1_m - ground.y0_m) / cell_m)));
    grid.cells.assign(static_cast<std::size_t>(grid.columns) * grid.rows, ground.material);
  }

  // Step 3: GDAL burns burn index + 1 into each cell whose centre a polygon holds, later
  // polygons over earlier ones, on a north-up grid (row 0 at the north).
  GDALAllRegister();
  GDALDriver* memory = GetGDALDriverManager()->GetDriverByName("MEM");
  UR_CHECK(memory != nullptr, "GDAL has its in-memory driver");
  std::unique_ptr<GDALDataset> raster(
      memory->Create("", grid.columns, grid.rows, 1, GDT_UInt32, nullptr));
  UR_CHECK(raster != nullptr, "GDAL makes an in-memory raster");
  double transform[6] = {
      grid.origin_m.x, grid.cell_m.x, 0.0, grid.origin_m.y + grid.rows * grid.cell_m.y, 0.0,
      -grid.cell_m.y};
  raster->SetGeoTransform(transform);
  std::vector<OGRGeometryH> geometries;
  std::vector<double> values;
  geometries.reserve(burns.size());
  values.reserve(burns.size());
  for (std::size_t i = 0; i < burns.size(); ++i) {
    geometries.push_back(OGRGeometry::ToHandle(burns[i].polygon.get()));
    values.push_back(static_cast<double>(i + 1));
  }
  int band = 1;
  const CPLErr burnt = GDALRasterizeGeometries(
      GDALDataset::ToHandle(raster.get()), 1, &band, static_cast<int>(geometries.size()),
      geometries.data(), nullptr, nullptr, values.data(), nullptr, nullptr, nullptr);
  UR_CHECK(burnt == CE_None, "GDAL rasterizes valid polygons");
  std::vector<std::uint32_t> cells(grid.cells.size());
  const CPLErr read =
      raster->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, grid.columns, grid.rows, cells.data(),
                                         grid.columns, grid.rows, GDT_UInt32, 0, 0);
  UR_CHECK(read == CE_None, "GDAL reads back its in-memory raster");
  for (int row = 0; row < grid.rows; ++row) {
    for (int column = 0; column < grid.columns; ++column) {
      const std::uint32_t burn =
          cells[static_cast<std::size_t>(grid.rows - 1 - row) * grid.columns + column];
      if (burn > 0)
        grid.cells[static_cast<std::size_t>(row) * grid.columns + column] =
            burns[burn - 1].material;
    }
  }
  ground.land_cover = std::make_shared<materials::MaterialGrid>(std::move(grid));
}

}  // namespace urbanray::scene
