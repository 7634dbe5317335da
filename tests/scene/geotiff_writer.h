// Small north-up GeoTIFFs written with GDAL for the raster and terrain tests: band 1 of
// Float32 values on a grid of square cells, in EPSG:3006 (the Gothenburg rasters' CRS).
#pragma once

#include <filesystem>
#include <functional>

namespace urbanray::scene::testing {

struct TiffGrid {
  int columns = 12;
  int rows = 12;
  double cell_m = 2.0;
  double west_m = 319000.0;
  double north_m = 6400000.0;
};

// Writes value(column, row) (row 0 at the north) into a new file at `path`; false when GDAL
// cannot.
bool write_tiff(const std::filesystem::path& path, const TiffGrid& grid,
                const std::function<double(int, int)>& value);

}  // namespace urbanray::scene::testing
