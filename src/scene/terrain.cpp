#include "scene/terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/check.h"

namespace urbanray::scene {
namespace {

// Twice the signed area of the triangle seen from above: positive when counter-clockwise.
double twice_area_from_above(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
}

}  // namespace

Terrain::Terrain(std::vector<Vec3> vertices_m, std::vector<Triangle> triangles, std::string source)
    : vertices_m_(std::move(vertices_m)), source_(std::move(source)) {
  triangles_.reserve(triangles.size());
  for (Triangle t : triangles) {
    UR_CHECK(t[0] < vertices_m_.size() && t[1] < vertices_m_.size() && t[2] < vertices_m_.size(),
             "terrain triangles index its vertices");
    const double twice_area =
        twice_area_from_above(vertices_m_[t[0]], vertices_m_[t[1]], vertices_m_[t[2]]);
    if (!(std::abs(twice_area) > 0.0)) continue;  // vertical or degenerate: no ground
    if (twice_area < 0.0) std::swap(t[1], t[2]);
    triangles_.push_back(t);
  }
  build_index();
}

void Terrain::build_index() {
  lower_m_ = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  upper_m_ = {-lower_m_.x, -lower_m_.y};
  double edge_sum_m = 0.0;
  for (const Triangle& t : triangles_) {
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = vertices_m_[t[k]];
      const Vec3& q = vertices_m_[t[(k + 1) % 3]];
      lower_m_ = {std::min(lower_m_.x, p.x), std::min(lower_m_.y, p.y)};
      upper_m_ = {std::max(upper_m_.x, p.x), std::max(upper_m_.y, p.y)};
      edge_sum_m += std::hypot(q.x - p.x, q.y - p.y);
    }
  }
  bucket_start_.assign(1, 0);
  bucket_triangles_.clear();
  if (triangles_.empty()) {
    bucket_columns_ = bucket_rows_ = 0;
    spacing_m_ = 0.0;
    return;
  }
  spacing_m_ = edge_sum_m / (3.0 * static_cast<double>(triangles_.size()));

  // About one triangle per bucket, buckets as square as the bounds allow.
  const double width_m = std::max(upper_m_.x - lower_m_.x, 1e-9);
  const double height_m = std::max(upper_m_.y - lower_m_.y, 1e-9);
  const double side_m = std::sqrt(width_m * height_m / static_cast<double>(triangles_.size()));
  bucket_columns_ = std::clamp(static_cast<int>(std::ceil(width_m / side_m)), 1, 4096);
  bucket_rows_ = std::clamp(static_cast<int>(std::ceil(height_m / side_m)), 1, 4096);
  bucket_size_m_ = {width_m / bucket_columns_, height_m / bucket_rows_};

  // Counting sort of (bucket, triangle) pairs: two passes over the triangles' bucket ranges.
  const std::size_t buckets = static_cast<std::size_t>(bucket_columns_) * bucket_rows_;
  std::vector<std::uint32_t> count(buckets + 1, 0);
  auto for_each_bucket = [&](const Triangle& t, auto&& visit) {
    const Vec3& a = vertices_m_[t[0]];
    const Vec3& b = vertices_m_[t[1]];
    const Vec3& c = vertices_m_[t[2]];
    const int c0 = bucket_column(std::min({a.x, b.x, c.x}));
    const int c1 = bucket_column(std::max({a.x, b.x, c.x}));
    const int r0 = bucket_row(std::min({a.y, b.y, c.y}));
    const int r1 = bucket_row(std::max({a.y, b.y, c.y}));
    for (int r = r0; r <= r1; ++r) {
      for (int col = c0; col <= c1; ++col)
        visit(static_cast<std::size_t>(r) * bucket_columns_ + col);
    }
  };
  for (const Triangle& t : triangles_) for_each_bucket(t, [&](std::size_t b) { ++count[b + 1]; });
  for (std::size_t b = 0; b < buckets; ++b) count[b + 1] += count[b];
  bucket_start_ = count;
  bucket_triangles_.resize(count.back());
  for (std::uint32_t i = 0; i < triangles_.size(); ++i) {
    for_each_bucket(triangles_[i], [&](std::size_t b) { bucket_triangles_[count[b]++] = i; });
  }
}

int Terrain::bucket_column(double x_m) const {
  return std::clamp(static_cast<int>((x_m - lower_m_.x) / bucket_size_m_.x), 0,
                    bucket_columns_ - 1);
}

int Terrain::bucket_row(double y_m) const {
  return std::clamp(static_cast<int>((y_m - lower_m_.y) / bucket_size_m_.y), 0, bucket_rows_ - 1);
}

std::optional<double> Terrain::height_at(Vec2 point_m) const {
  if (triangles_.empty() || !(point_m.x >= lower_m_.x && point_m.x <= upper_m_.x &&
                              point_m.y >= lower_m_.y && point_m.y <= upper_m_.y)) {
    return std::nullopt;
  }
  const std::size_t bucket =
      static_cast<std::size_t>(bucket_row(point_m.y)) * bucket_columns_ + bucket_column(point_m.x);
  for (std::uint32_t k = bucket_start_[bucket]; k < bucket_start_[bucket + 1]; ++k) {
    const Triangle& t = triangles_[bucket_triangles_[k]];
    const Vec3& a = vertices_m_[t[0]];
    const Vec3& b = vertices_m_[t[1]];
    const Vec3& c = vertices_m_[t[2]];
    // Barycentric coordinates seen from above; a point on a shared edge belongs to both
    // triangles, which agree there. The tolerance keeps points on edges from falling through
    // the crack that rounding opens between two triangles.
    const double area = twice_area_from_above(a, b, c);
    const Vec3 p{point_m.x, point_m.y, 0.0};
    const double wa = twice_area_from_above(p, b, c) / area;
    const double wb = twice_area_from_above(a, p, c) / area;
    const double wc = 1.0 - wa - wb;
    constexpr double kEdgeTolerance = 1e-9;
    if (wa >= -kEdgeTolerance && wb >= -kEdgeTolerance && wc >= -kEdgeTolerance) {
      return wa * a.z + wb * b.z + wc * c.z;
    }
  }
  return std::nullopt;
}

std::vector<std::optional<double>> Terrain::heights_along(Vec2 a_m, Vec2 b_m) const {
  const double step_m = 0.5 * spacing_m_;
  const double length_m = std::hypot(b_m.x - a_m.x, b_m.y - a_m.y);
  const int steps = step_m > 0.0 ? std::max(1, static_cast<int>(std::ceil(length_m / step_m))) : 1;
  std::vector<std::optional<double>> heights;
  heights.reserve(static_cast<std::size_t>(steps) + 1);
  for (int k = 0; k <= steps; ++k) {
    const double s = static_cast<double>(k) / steps;
    heights.push_back(height_at({a_m.x + (b_m.x - a_m.x) * s, a_m.y + (b_m.y - a_m.y) * s}));
  }
  return heights;
}

std::optional<double> Terrain::lowest_along(std::span<const Vec2> ring_m) const {
  std::optional<double> lowest;
  for (std::size_t i = 0; i < ring_m.size(); ++i) {
    for (const std::optional<double>& z :
         heights_along(ring_m[i], ring_m[(i + 1) % ring_m.size()])) {
      if (z) lowest = lowest ? std::min(*lowest, *z) : *z;
    }
  }
  return lowest;
}

Terrain Terrain::moved_by(const Vec3& offset_m) const {
  Terrain moved = *this;
  for (Vec3& p : moved.vertices_m_) p = p + offset_m;
  moved.build_index();
  return moved;
}

Terrain terrain_from_dem(const RasterGrid& dem) {
  const int columns = dem.columns;
  const int rows = dem.rows;
  // Corner (i, j): i = 0 ... columns west to east, j = 0 ... rows north to south.
  auto corner_index = [&](int i, int j) {
    return static_cast<std::uint32_t>(j * (columns + 1) + i);
  };
  auto valid = [&](int column, int row) {
    return column >= 0 && row >= 0 && column < columns && row < rows &&
           dem.valid[dem.index(column, row)] != 0;
  };
  auto value = [&](int column, int row) { return dem.values[dem.index(column, row)]; };
  // A corner's height: bilinear in the centres of the 2 x 2 cells nearest it - the mean of the
  // four around an inner corner, extrapolated half a cell at the raster's edge - so that a
  // DEM of a plane gives that plane up to its edges; where one of those cells has no value,
  // the mean of the valid cells around the corner.
  auto corner_height = [&](int i, int j) {
    if (columns >= 2 && rows >= 2) {
      const int c0 = std::clamp(i - 1, 0, columns - 2), r0 = std::clamp(j - 1, 0, rows - 2);
      if (valid(c0, r0) && valid(c0 + 1, r0) && valid(c0, r0 + 1) && valid(c0 + 1, r0 + 1)) {
        const double t = i - c0 - 0.5, u = j - r0 - 0.5;  // position between the centres
        return (1 - u) * ((1 - t) * value(c0, r0) + t * value(c0 + 1, r0)) +
               u * ((1 - t) * value(c0, r0 + 1) + t * value(c0 + 1, r0 + 1));
      }
    }
    double sum = 0.0;
    int count = 0;
    for (int row = j - 1; row <= j; ++row) {
      for (int column = i - 1; column <= i; ++column) {
        if (!valid(column, row)) continue;
        sum += value(column, row);
        ++count;
      }
    }
    return count > 0 ? sum / count : 0.0;
  };
  std::vector<Vec3> vertices;
  vertices.reserve(static_cast<std::size_t>(columns + 1) * (rows + 1));
  for (int j = 0; j <= rows; ++j) {
    for (int i = 0; i <= columns; ++i) {
      vertices.push_back(
          {dem.west_m + i * dem.cell_x_m, dem.north_m - j * dem.cell_y_m, corner_height(i, j)});
    }
  }
  std::vector<Terrain::Triangle> triangles;
  triangles.reserve(static_cast<std::size_t>(columns) * rows * 2);
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      if (!dem.valid[dem.index(column, row)]) continue;
      // North-west, north-east, south-east, south-west corners; cut along the SW-NE diagonal.
      const std::uint32_t nw = corner_index(column, row), ne = corner_index(column + 1, row);
      const std::uint32_t se = corner_index(column + 1, row + 1),
                          sw = corner_index(column, row + 1);
      triangles.push_back({sw, se, ne});
      triangles.push_back({sw, ne, nw});
    }
  }
  return Terrain(std::move(vertices), std::move(triangles), dem.path);
}

}  // namespace urbanray::scene
