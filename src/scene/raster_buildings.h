// Buildings from rasters, as SOLWEIG users have them: a DSM (surface heights, buildings
// included) over a DEM (the ground), optionally a land-cover raster that flags building
// cells. Cells rising at least min_height_m above the ground (and flagged as building, with
// land cover) are grouped into regions of one height - 4-connected cells whose heights round
// to the same multiple of height_step_m - and each region is polygonised (GDAL) into a
// footprint with holes, extruded to the region's mean height. Neighbouring regions of
// different heights touch: their shared walls are cut (mesh/shared_walls.h).
#pragma once

#include <optional>
#include <vector>

#include "scene/raster_grid.h"
#include "scene/scene.h"

namespace urbanray::scene {

struct RasterBuildingOptions {
  double min_height_m = 2.0;
  double height_step_m = 1.0;
  std::optional<int> building_class = 2;  // UMEP's land-cover class of buildings
};

struct RasterBuildingReport {
  std::size_t building_cells = 0;
  std::size_t regions = 0;
};

// Buildings with ids first_id, ... in the rasters' coordinates (base at z = 0: heights are
// above the DEM, on the flat ground). `land_cover` may be null. The grids must be the same
// (checked by the caller).
std::vector<Building> raster_buildings(const RasterGrid& dsm, const RasterGrid& dem,
                                       const RasterGrid* land_cover,
                                       const RasterBuildingOptions& options, int first_id,
                                       const FileLocation& where, RasterBuildingReport& report);

}  // namespace urbanray::scene
