#include "scene/raster_buildings.h"

#include <gdal_alg.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

#include "core/check.h"
#include "materials/material_catalog.h"
#include "scene/footprint.h"

namespace urbanray::scene {
namespace {

// A ring without the points where it goes straight on (polygonised rings have one at every
// cell corner), and without its closing point.
std::vector<Vec2> without_collinear_points(const std::vector<Vec2>& ring) {
  std::vector<Vec2> points = without_repeated_points(ring);
  std::vector<Vec2> kept;
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 previous = points[(i + n - 1) % n];
    const Vec2 next = points[(i + 1) % n];
    if (cross(points[i] - previous, next - points[i]) != 0.0) kept.push_back(points[i]);
  }
  return kept;
}

std::vector<Vec2> ring_points(const OGRLinearRing& ring) {
  std::vector<Vec2> points;
  points.reserve(static_cast<std::size_t>(ring.getNumPoints()));
  for (int i = 0; i < ring.getNumPoints(); ++i) points.push_back({ring.getX(i), ring.getY(i)});
  return without_collinear_points(points);
}

}  // namespace

std::vector<Building> raster_buildings(const RasterGrid& dsm, const RasterGrid& dem,
                                       const RasterGrid* land_cover,
                                       const RasterBuildingOptions& options, int first_id,
                                       const FileLocation& where, RasterBuildingReport& report) {
  UR_CHECK(dsm.same_grid(dem), "the DSM and DEM share a grid (checked by the caller)");
  const int columns = dsm.columns;
  const int rows = dsm.rows;
  const std::size_t cells = dsm.values.size();

  // Step 1: building cells and their height level.
  std::vector<std::int64_t> level(cells, -1);
  std::vector<double> height(cells, 0.0);
  for (std::size_t i = 0; i < cells; ++i) {
    if (!dsm.valid[i] || !dem.valid[i]) continue;
    const double h = dsm.values[i] - dem.values[i];
    if (!(h >= options.min_height_m)) continue;
    if (land_cover != nullptr && options.building_class &&
        (!land_cover->valid[i] || std::lround(land_cover->values[i]) != *options.building_class))
      continue;
    height[i] = h;
    level[i] = std::llround(h / options.height_step_m);
    ++report.building_cells;
  }

  // Step 2: regions, 4-connected cells of one level (a flood fill with an explicit stack).
  std::vector<std::int32_t> label(cells, 0);
  std::vector<double> sum_height(1, 0.0), sum_surface(1, 0.0);
  std::vector<std::size_t> count(1, 0);
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < cells; ++start) {
    if (level[start] < 0 || label[start] != 0) continue;
    const auto region = static_cast<std::int32_t>(sum_height.size());
    sum_height.push_back(0.0);
    sum_surface.push_back(0.0);
    count.push_back(0);
    label[start] = region;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      sum_height[region] += height[i];
      sum_surface[region] += dsm.values[i];
      ++count[region];
      const int column = static_cast<int>(i % columns);
      const int row = static_cast<int>(i / columns);
      const int dc[4] = {1, -1, 0, 0};
      const int dr[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int c = column + dc[k];
        const int r = row + dr[k];
        if (c < 0 || r < 0 || c >= columns || r >= rows) continue;
        const std::size_t j = dsm.index(c, r);
        if (label[j] == 0 && level[j] == level[i]) {
          label[j] = region;
          stack.push_back(j);
        }
      }
    }
  }
  report.regions = sum_height.size() - 1;

  // Step 3: the labels polygonised (GDAL, 4-connected), in the rasters' coordinates.
  GDALAllRegister();
  GDALDriver* memory = GetGDALDriverManager()->GetDriverByName("MEM");
  GDALDriver* vector_memory = GetGDALDriverManager()->GetDriverByName("Memory");
  UR_CHECK(memory != nullptr && vector_memory != nullptr, "GDAL has its in-memory drivers");
  std::unique_ptr<GDALDataset> labels(memory->Create("", columns, rows, 1, GDT_Int32, nullptr));
  double transform[6] = {dsm.west_m, dsm.cell_x_m, 0.0, dsm.north_m, 0.0, -dsm.cell_y_m};
  labels->SetGeoTransform(transform);
  GDALRasterBand* band = labels->GetRasterBand(1);
  UR_CHECK(band->RasterIO(GF_Write, 0, 0, columns, rows, label.data(), columns, rows, GDT_Int32, 0,
                          0) == CE_None,
           "an in-memory raster takes its cells");
  std::unique_ptr<GDALDataset> polygons(vector_memory->Create("", 0, 0, 0, GDT_Unknown, nullptr));
  OGRLayer* layer = polygons->CreateLayer("regions", nullptr, wkbPolygon, nullptr);
  OGRFieldDefn field("region", OFTInteger);
  layer->CreateField(&field);
  // The label band is its own mask: label 0 (no building) makes no polygon.
  UR_CHECK(GDALPolygonize(band, band, layer, 0, nullptr, nullptr, nullptr) == CE_None,
           "GDAL polygonises an in-memory raster");

  // Step 4: one extruded building per polygon.
  std::vector<Building> buildings;
  const materials::MaterialCatalog& catalog = materials::MaterialCatalog::builtin();
  int id = first_id;
  layer->ResetReading();
  for (auto& feature : *layer) {
    const int region = feature->GetFieldAsInteger(0);
    const OGRGeometry* geometry = feature->GetGeometryRef();
    if (region <= 0 || geometry == nullptr || wkbFlatten(geometry->getGeometryType()) != wkbPolygon)
      continue;
    const OGRPolygon* polygon = geometry->toPolygon();
    Building building;
    building.id = id++;
    building.where = where;
    building.attributes.source_id = "raster region " + std::to_string(region);
    building.height_m = sum_height[region] / static_cast<double>(count[region]);
    building.attributes.measured_height_m = building.height_m;
    building.surface_top_m = sum_surface[region] / static_cast<double>(count[region]);
    building.wall_material = catalog.default_wall();
    building.roof_material = catalog.default_roof();
    building.footprint_m = ring_points(*polygon->getExteriorRing());
    if (signed_area(building.footprint_m) < 0)
      std::reverse(building.footprint_m.begin(), building.footprint_m.end());
    for (int h = 0; h < polygon->getNumInteriorRings(); ++h) {
      std::vector<Vec2> hole = ring_points(*polygon->getInteriorRing(h));
      if (signed_area(hole) > 0) std::reverse(hole.begin(), hole.end());
      if (hole.size() >= 3) building.footprint_holes_m.push_back(std::move(hole));
    }
    if (building.footprint_m.size() >= 3) buildings.push_back(std::move(building));
  }
  return buildings;
}

}  // namespace urbanray::scene
