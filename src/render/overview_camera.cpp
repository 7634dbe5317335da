#include "render/overview_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angles.h"

namespace urbanray::render {
namespace {

constexpr double kOverviewAzimuth_deg = 30.0;
constexpr double kOverviewDip_deg = 35.0;
constexpr double kOverviewFov_deg = 60.0;

}  // namespace

Camera overview_camera(const mesh::Mesh& mesh, int width, int height) {
  Vec3 low{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity()};
  Vec3 high = -low;
  for (const Vec3f& v : mesh.vertices) {
    low = {std::min(low.x, double{v.x}), std::min(low.y, double{v.y}),
           std::min(low.z, double{v.z})};
    high = {std::max(high.x, double{v.x}), std::max(high.y, double{v.y}),
            std::max(high.z, double{v.z})};
  }
  if (mesh.vertices.empty()) low = high = Vec3{};
  const Vec3 centre = (low + high) * 0.5;
  const double radius_m = std::max(0.5 * length(high - low), 1.0);
  // The sphere fits where its radius subtends the smaller half-angle of the view.
  const double half_vertical = 0.5 * kOverviewFov_deg * kRadiansPerDegree;
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  const double half_horizontal = std::atan(std::tan(half_vertical) * aspect);
  const double distance_m = radius_m / std::sin(std::min(half_vertical, half_horizontal));
  const double azimuth = kOverviewAzimuth_deg * kRadiansPerDegree,
               dip = kOverviewDip_deg * kRadiansPerDegree;
  const Vec3 forward{std::sin(azimuth) * std::cos(dip), std::cos(azimuth) * std::cos(dip),
                     -std::sin(dip)};
  return Camera{.eye = centre - forward * distance_m,
                .look_at = centre,
                .up = {0.0, 0.0, 1.0},
                .fov_deg = kOverviewFov_deg,
                .width = width,
                .height = height};
}

}  // namespace urbanray::render
