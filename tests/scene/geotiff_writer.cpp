#include "geotiff_writer.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <vector>

namespace urbanray::scene::testing {

bool write_tiff(const std::filesystem::path& path, const TiffGrid& grid,
                const std::function<double(int, int)>& value) {
  GDALAllRegister();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  if (driver == nullptr) return false;
  GDALDataset* dataset =
      driver->Create(path.string().c_str(), grid.columns, grid.rows, 1, GDT_Float32, nullptr);
  if (dataset == nullptr) return false;
  double transform[6] = {grid.west_m, grid.cell_m, 0, grid.north_m, 0, -grid.cell_m};
  dataset->SetGeoTransform(transform);
  OGRSpatialReference srs;
  srs.importFromEPSG(3006);
  dataset->SetSpatialRef(&srs);
  std::vector<float> cells(static_cast<std::size_t>(grid.columns) * grid.rows);
  for (int row = 0; row < grid.rows; ++row) {
    for (int column = 0; column < grid.columns; ++column) {
      cells[static_cast<std::size_t>(row) * grid.columns + column] =
          static_cast<float>(value(column, row));
    }
  }
  const CPLErr written =
      dataset->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, grid.columns, grid.rows, cells.data(),
                                          grid.columns, grid.rows, GDT_Float32, 0, 0);
  GDALClose(dataset);
  return written == CE_None;
}

}  // namespace urbanray::scene::testing
