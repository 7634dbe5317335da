// The ground as a height field: a triangulated surface z(x, y), from a DEM raster (a SOLWEIG
// DEM) or a city model's TIN relief (CityJSON TINRelief). Buildings stand on it; the mesh
// cuts it into ground faces (mesh/terrain_faces.h). Without one the ground is the plane z = 0.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/vec.h"
#include "scene/raster_grid.h"

namespace urbanray::scene {

class Terrain {
 public:
  using Triangle = std::array<std::uint32_t, 3>;  // indices into vertices_m()

  // Triangles whose projection onto the plane z = 0 has no area are dropped; the others are
  // ordered counter-clockwise seen from above (their normals point up). `source` names where
  // the terrain came from, for messages ("DEM.tif", "tin_01 of DenHaag.city.json").
  Terrain(std::vector<Vec3> vertices_m, std::vector<Triangle> triangles, std::string source);

  const std::vector<Vec3>& vertices_m() const { return vertices_m_; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  const std::string& source() const { return source_; }
  bool empty() const { return triangles_.empty(); }

  // The bounding box seen from above.
  Vec2 lower_m() const { return lower_m_; }
  Vec2 upper_m() const { return upper_m_; }
  // The mean horizontal length of the triangles' edges: the terrain's resolution, the step at
  // which outlines are sampled against it.
  double spacing_m() const { return spacing_m_; }

  // The height of the surface above (x, y): the plane of the triangle that holds the point
  // (linear interpolation between its vertices). None outside every triangle.
  std::optional<double> height_at(Vec2 point_m) const;

  // The heights along the segment a -> b at n + 1 evenly spaced points from a to b, n the
  // fewest steps no longer than half the spacing (at least 1): the profile of the ground along
  // a wall, none where a point is off the terrain.
  std::vector<std::optional<double>> heights_along(Vec2 a_m, Vec2 b_m) const;

  // The lowest height of the terrain along a closed ring (heights_along each edge): where a
  // building with this footprint meets the ground. None when no point of the ring is over the
  // terrain.
  std::optional<double> lowest_along(std::span<const Vec2> ring_m) const;

  // The same terrain with every vertex moved by `offset_m` (the scene's move to its local
  // origin).
  Terrain moved_by(const Vec3& offset_m) const;

 private:
  void build_index();
  // The bucket column and row holding x and y (clamped to the grid).
  int bucket_column(double x_m) const;
  int bucket_row(double y_m) const;

  std::vector<Vec3> vertices_m_;
  std::vector<Triangle> triangles_;
  std::string source_;
  Vec2 lower_m_, upper_m_;
  double spacing_m_ = 0.0;
  // A uniform grid of buckets over the bounding box; each lists the triangles whose bounding
  // box overlaps it (about one triangle per bucket).
  int bucket_columns_ = 0, bucket_rows_ = 0;
  Vec2 bucket_size_m_;
  std::vector<std::uint32_t> bucket_start_;  // bucket b's triangles: [start[b], start[b + 1])
  std::vector<std::uint32_t> bucket_triangles_;
};

// The terrain of a DEM: one vertex at each corner of the raster's cells, bilinear in the
// nearest cell centres (a DEM of a plane gives that plane, to the raster's edge), two
// triangles per cell with a valid value. Nodata cells leave holes. Coordinates are the
// raster's.
Terrain terrain_from_dem(const RasterGrid& dem);

}  // namespace urbanray::scene
