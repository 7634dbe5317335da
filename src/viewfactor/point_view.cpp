#include "viewfactor/point_view.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "viewfactor/hemisphere_sampling.h"
#include "viewfactor/random_stream.h"
#include "viewfactor/tregenza_bin.h"

namespace urbanray::viewfactor {

void orthonormal_frame(const Vec3& n, Vec3& tangent, Vec3& bitangent) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double b = n.x * n.y * a;
  tangent = Vec3{1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x};
  bitangent = Vec3{b, sign + n.y * n.y * a, -n.y};
}

std::vector<PointView> compute_point_views(const mesh::ElementTable& elements,
                                           const rt::RayTracer& tracer,
                                           std::span<const OrientedPoint> points, int rays,
                                           BelowHorizonMiss below_horizon_miss,
                                           std::uint64_t seed) {
  UR_CHECK_GE(rays, 1, "at least one ray per point");
  const auto m = static_cast<std::size_t>(rays);
  std::vector<PointView> views;
  views.reserve(points.size());
  std::vector<rt::Ray> batch(m);
  std::vector<rt::Hit> hits(m);
  std::vector<std::uint32_t> hit_elements;
  for (std::size_t p = 0; p < points.size(); ++p) {
    const OrientedPoint& point = points[p];
    Vec3 tangent, bitangent;
    orthonormal_frame(point.normal, tangent, bitangent);
    RandomStream rng(seed, kPointViewStream, p);
    for (std::size_t r = 0; r < m; ++r) {
      batch[r].origin = to_float(point.position_m);
      batch[r].direction = to_float(stratified_cosine_direction(static_cast<int>(r), rays, rng,
                                                                tangent, bitangent, point.normal));
    }
    std::fill(hits.begin(), hits.end(), rt::Hit{});
    tracer.intersect(batch, hits, rt::Coherence::incoherent);

    PointView view;
    view.sky_patch_weights.assign(kTregenzaPatchCount, 0.0);
    hit_elements.clear();
    const double share = 1.0 / static_cast<double>(m);
    std::size_t sky_rays = 0;
    for (std::size_t r = 0; r < m; ++r) {
      if (hits[r].hit()) {
        hit_elements.push_back(elements.element_at(hits[r].patch_id, hits[r].face_uv_m));
        continue;
      }
      const Vec3 direction = normalize(to_double(batch[r].direction));
      if (direction.z > 0.0) {
        ++sky_rays;
        view.sky_patch_weights[tregenza_patch_of(direction)] += share;
      } else if (below_horizon_miss == BelowHorizonMiss::sky) {
        ++sky_rays;
      } else {
        view.beyond_domain_fraction += share;
      }
    }
    view.sky_view_factor = static_cast<double>(sky_rays) * share;
    view.sky_view_stderr =
        std::sqrt(std::max(0.0, view.sky_view_factor * (1.0 - view.sky_view_factor)) /
                  static_cast<double>(m));
    std::sort(hit_elements.begin(), hit_elements.end());
    for (std::size_t k = 0; k < hit_elements.size();) {
      std::size_t end = k;
      while (end < hit_elements.size() && hit_elements[end] == hit_elements[k]) ++end;
      view.to_element.push_back(hit_elements[k]);
      view.factor.push_back(static_cast<double>(end - k) * share);
      k = end;
    }
    views.push_back(std::move(view));
  }
  return views;
}

}  // namespace urbanray::viewfactor
