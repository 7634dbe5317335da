#include "scene/raster_grid.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <memory>

#include "core/input_error.h"

namespace urbanray::scene {

bool RasterGrid::same_grid(const RasterGrid& other) const {
  constexpr double kTolerance_m = 1e-3;
  return columns == other.columns && rows == other.rows &&
         std::abs(west_m - other.west_m) < kTolerance_m &&
         std::abs(north_m - other.north_m) < kTolerance_m &&
         std::abs(cell_x_m - other.cell_x_m) < kTolerance_m &&
         std::abs(cell_y_m - other.cell_y_m) < kTolerance_m;
}

RasterGrid read_raster(const std::filesystem::path& path, const FileLocation& where,
                       const std::string& label) {
  GDALAllRegister();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  std::unique_ptr<GDALDataset> dataset(
      GDALDataset::Open(path.string().c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  CPLPopErrorHandler();
  if (!dataset) {
    throw InputError(where, label + ": GDAL cannot open the raster " + path.string() + " (" +
                                CPLGetLastErrorMsg() + ")");
  }
  double transform[6] = {};
  if (dataset->GetGeoTransform(transform) != CE_None || transform[2] != 0.0 ||
      transform[4] != 0.0 || !(transform[1] > 0.0) || !(transform[5] < 0.0)) {
    throw InputError(where, label + ": " + path.string() +
                                " is not a north-up raster with a geotransform (rotated, sheared "
                                "or south-up rasters are not read)");
  }
  RasterGrid grid;
  grid.path = path.string();
  grid.columns = dataset->GetRasterXSize();
  grid.rows = dataset->GetRasterYSize();
  grid.west_m = transform[0];
  grid.north_m = transform[3];
  grid.cell_x_m = transform[1];
  grid.cell_y_m = -transform[5];
  if (grid.columns <= 0 || grid.rows <= 0 || dataset->GetRasterCount() < 1) {
    throw InputError(where, label + ": " + path.string() + " has no cells");
  }
  if (const OGRSpatialReference* srs = dataset->GetSpatialRef()) {
    const char* authority = srs->GetAuthorityName(nullptr);
    const char* code = srs->GetAuthorityCode(nullptr);
    if (authority != nullptr && code != nullptr) grid.crs = std::string(authority) + ":" + code;
  }
  GDALRasterBand* band = dataset->GetRasterBand(1);
  grid.values.resize(static_cast<std::size_t>(grid.columns) * grid.rows);
  if (band->RasterIO(GF_Read, 0, 0, grid.columns, grid.rows, grid.values.data(), grid.columns,
                     grid.rows, GDT_Float64, 0, 0) != CE_None) {
    throw InputError(where, label + ": cannot read the cells of " + path.string());
  }
  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  grid.valid.assign(grid.values.size(), 1);
  for (std::size_t i = 0; i < grid.values.size(); ++i) {
    if (!std::isfinite(grid.values[i]) || (has_nodata && grid.values[i] == nodata))
      grid.valid[i] = 0;
  }
  return grid;
}

}  // namespace urbanray::scene
