#include "viewfactor/view_factors.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/check.h"
#include "viewfactor/hemisphere_sampling.h"
#include "viewfactor/point_outcome.h"
#include "viewfactor/random_stream.h"
#include "viewfactor/tregenza_bin.h"

namespace urbanray::viewfactor {

double ray_origin_offset_m(const Vec3& position_m) {
  const double largest =
      std::max({std::abs(position_m.x), std::abs(position_m.y), std::abs(position_m.z)});
  // float epsilon is 1.2e-7; 32 ulps of the largest coordinate keep the lift above rounding.
  return 1e-4 + 32.0 * 1.2e-7 * largest;
}

ViewFactors compute_view_factors(const mesh::Mesh& mesh, const mesh::ElementTable& elements,
                                 const rt::RayTracer& tracer, const ViewFactorSettings& settings,
                                 std::uint64_t seed) {
  UR_CHECK(settings.rays_per_point >= 1, "at least one ray per sample point");
  ViewFactors result;
  result.samples = make_sample_points(mesh, elements, settings.sample_grid_n, seed);
  const std::vector<SamplePoint>& points = result.samples.points;
  const int m = settings.rays_per_point;
  const auto m_size = static_cast<std::size_t>(m);

  SkyViewAccumulator sky(result.samples.points_per_element, m);
  ElementFactorAccumulator factors(result.samples.points_per_element, m);

  // Whole points per batch, so a point's rays are traced together.
  const std::size_t points_per_batch = std::max<std::size_t>(1, settings.rays_per_batch / m_size);
  std::vector<rt::Ray> rays;
  std::vector<rt::Hit> hits;
  PointOutcome outcome;
  for (std::size_t first = 0; first < points.size(); first += points_per_batch) {
    const std::size_t last = std::min(points.size(), first + points_per_batch);
    rays.resize((last - first) * m_size);
    hits.assign(rays.size(), rt::Hit{});
    for (std::size_t p = first; p < last; ++p) {
      const SamplePoint& point = points[p];
      const mesh::FaceFrame& frame = mesh.face_of_patch(point.patch_id).frame;
      RandomStream rng(seed, kHemisphereStream, p);
      const Vec3f origin =
          to_float(point.position_m + point.normal * ray_origin_offset_m(point.position_m));
      for (int r = 0; r < m; ++r) {
        rt::Ray& ray = rays[(p - first) * m_size + static_cast<std::size_t>(r)];
        ray.origin = origin;
        ray.direction = to_float(
            stratified_cosine_direction(r, m, rng, frame.u_axis, frame.v_axis, point.normal));
      }
    }
    tracer.intersect(rays, hits, rt::Coherence::incoherent);
    result.rays_traced += rays.size();

    for (std::size_t p = first; p < last; ++p) {
      outcome.clear(points[p].element_id, m);
      for (std::size_t r = 0; r < m_size; ++r) {
        const std::size_t k = (p - first) * m_size + r;
        const rt::Hit& hit = hits[k];
        if (hit.hit()) {
          outcome.hit_elements.push_back(elements.element_at(hit.patch_id, hit.face_uv_m));
          continue;
        }
        const Vec3 direction = to_double(rays[k].direction);
        if (direction.z > 0.0) {
          ++outcome.sky_rays;
          outcome.sky_bins.push_back(tregenza_patch_of(normalize(direction)));
        } else if (settings.below_horizon_miss == BelowHorizonMiss::sky) {
          ++outcome.sky_rays;
        } else {
          ++outcome.beyond_domain_rays;
        }
      }
      sky.add(outcome);
      factors.add(outcome);
    }
  }
  result.sky = sky.finish();
  result.factors = factors.finish();
  return result;
}

}  // namespace urbanray::viewfactor
