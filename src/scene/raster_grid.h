// One band of a GeoTIFF raster (DSM, DEM, canopy DSM, land cover), read with GDAL: values on
// a north-up grid with its cell size, corner and coordinate reference system.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/file_location.h"

namespace urbanray::scene {

struct RasterGrid {
  std::string path;
  int columns = 0;
  int rows = 0;
  // The north-west corner (GDAL's origin) and the cell size; rows run south, columns east.
  double west_m = 0.0;
  double north_m = 0.0;
  double cell_x_m = 0.0;
  double cell_y_m = 0.0;            // both > 0
  std::vector<double> values;       // row-major from the north-west cell
  std::vector<std::uint8_t> valid;  // 0 where the band's nodata value is
  std::string crs;                  // "EPSG:3006", or empty when the file names none

  std::size_t index(int column, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(columns) +
           static_cast<std::size_t>(column);
  }
  double south_m() const { return north_m - rows * cell_y_m; }
  double east_m() const { return west_m + columns * cell_x_m; }
  // Whether `other` has the same cells (size, corner and cell size within a millimetre).
  bool same_grid(const RasterGrid& other) const;
};

// Band 1 of the raster. InputError at `where` (the element that names it, `label`) when GDAL
// cannot open it, it is rotated or sheared, or it is empty.
RasterGrid read_raster(const std::filesystem::path& path, const FileLocation& where,
                       const std::string& label);

}  // namespace urbanray::scene
