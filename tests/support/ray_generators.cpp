#include "support/ray_generators.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/check.h"
#include "support/random.h"

namespace urbanray::support {
namespace {

constexpr std::size_t kTileSize = 4;

// A point uniform by area on triangle (a, b, c) from two uniform numbers: Osada et al.,
// "Shape Distributions", ACM TOG 21(4), 2002, eq. 1.
Vec3 point_on_triangle(const Vec3& a, const Vec3& b, const Vec3& c, double r1, double r2) {
  const double s = std::sqrt(r1);
  return a * (1.0 - s) + b * (s * (1.0 - r2)) + c * (s * r2);
}

double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * length(cross(b - a, c - a));
}

// A point uniform by area on a primitive, split as Embree splits quads: (v0, v1, v3) and
// (v2, v3, v1); a quad with v2 == v3 is the triangle (v0, v1, v2).
Vec3 point_on_primitive(const mesh::Mesh& mesh, const std::array<std::uint32_t, 4>& primitive,
                        Random& random) {
  const Vec3 v0 = to_double(mesh.vertices[primitive[0]]);
  const Vec3 v1 = to_double(mesh.vertices[primitive[1]]);
  const Vec3 v2 = to_double(mesh.vertices[primitive[2]]);
  const Vec3 v3 = to_double(mesh.vertices[primitive[3]]);
  const double pick = random.uniform();
  const double r1 = random.uniform();
  const double r2 = random.uniform();
  if (primitive[2] == primitive[3]) return point_on_triangle(v0, v1, v2, r1, r2);
  const double first_area = triangle_area(v0, v1, v3);
  const double total_area = first_area + triangle_area(v2, v3, v1);
  return pick * total_area < first_area ? point_on_triangle(v0, v1, v3, r1, r2)
                                        : point_on_triangle(v2, v3, v1, r1, r2);
}

// A cosine-weighted direction about frame.normal by Malley's method: a point uniform on the
// unit disk in the (u, v) plane, lifted to the hemisphere (Pharr, Jakob and Humphreys,
// Physically Based Rendering, 3rd ed., section 13.6.3).
Vec3 cosine_weighted_direction(const mesh::FaceFrame& frame, Random& random) {
  const double r = std::sqrt(random.uniform());
  const double phi = 2.0 * std::numbers::pi * random.uniform();
  const double x = r * std::cos(phi);
  const double y = r * std::sin(phi);
  const double z = std::sqrt(std::max(0.0, 1.0 - x * x - y * y));
  return normalize(frame.u_axis * x + frame.v_axis * y + frame.normal * z);
}

}  // namespace

std::vector<rt::Ray> hemisphere_rays_from_walls(const mesh::Mesh& mesh, std::size_t count,
                                                std::uint64_t seed) {
  std::vector<std::uint32_t> wall_patches;
  for (const mesh::Patch& patch : mesh.patches) {
    if (patch.kind == mesh::SurfaceKind::wall && patch.primitive_count > 0) {
      wall_patches.push_back(patch.id);
    }
  }
  UR_CHECK(!wall_patches.empty(), "the mesh has wall patches");

  Random random(seed);
  std::vector<rt::Ray> rays(count);
  for (rt::Ray& ray : rays) {
    const mesh::Patch& patch = mesh.patches[wall_patches[random.index(wall_patches.size())]];
    const std::uint32_t primitive =
        patch.first_primitive + static_cast<std::uint32_t>(random.index(patch.primitive_count));
    const Vec3 point = point_on_primitive(mesh, mesh.primitives[primitive], random);
    ray.origin = to_float(point);
    ray.direction = to_float(cosine_weighted_direction(mesh.face_of_patch(patch.id).frame, random));
    ray.t_min = kWallRayTMin;
    ray.t_max = rt::kInfinity;
  }
  return rays;
}

std::vector<rt::Ray> camera_rays(const Vec3& eye, const Vec3& target, std::size_t width,
                                 std::size_t height, double vertical_fov_deg) {
  const Vec3 forward = normalize(target - eye);
  const Vec3 world_up{0.0, 0.0, 1.0};
  UR_CHECK_GT(length(cross(forward, world_up)), 1e-9,
              "the camera does not look straight up or down");
  const Vec3 right = normalize(cross(forward, world_up));
  const Vec3 up = cross(right, forward);
  const double half_height = std::tan(0.5 * vertical_fov_deg * std::numbers::pi / 180.0);
  const double half_width = half_height * static_cast<double>(width) / static_cast<double>(height);

  std::vector<rt::Ray> rays;
  rays.reserve(width * height);
  for (std::size_t tile_y = 0; tile_y < height; tile_y += kTileSize) {
    for (std::size_t tile_x = 0; tile_x < width; tile_x += kTileSize) {
      for (std::size_t y = tile_y; y < std::min(height, tile_y + kTileSize); ++y) {
        for (std::size_t x = tile_x; x < std::min(width, tile_x + kTileSize); ++x) {
          // Pixel centre in [-1, 1]^2, x to the right, y up (row 0 at the top).
          const double sx = 2.0 * (static_cast<double>(x) + 0.5) / static_cast<double>(width) - 1.0;
          const double sy =
              1.0 - 2.0 * (static_cast<double>(y) + 0.5) / static_cast<double>(height);
          rt::Ray ray;
          ray.origin = to_float(eye);
          ray.direction =
              to_float(normalize(forward + right * (sx * half_width) + up * (sy * half_height)));
          rays.push_back(ray);
        }
      }
    }
  }
  return rays;
}

}  // namespace urbanray::support
