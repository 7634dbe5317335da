#include "viewfactor/sunlit_fraction.h"

#include "viewfactor/view_factors.h"

namespace urbanray::viewfactor {

SunlitFractions sunlit_fractions(const SamplePoints& samples, const mesh::ElementTable& elements,
                                 const rt::RayTracer& tracer,
                                 std::span<const Vec3> sun_directions) {
  SunlitFractions result;
  result.element_count = elements.elements.size();
  result.fraction.assign(result.element_count * sun_directions.size(), 0.0);
  const std::vector<SamplePoint>& points = samples.points;

  std::vector<rt::Ray> rays;
  std::vector<std::uint8_t> blocked;
  std::vector<std::size_t> ray_point;  // the point each shadow ray starts from
  for (std::size_t s = 0; s < sun_directions.size(); ++s) {
    const Vec3 sun = sun_directions[s];
    rays.clear();
    ray_point.clear();
    for (std::size_t p = 0; p < points.size(); ++p) {
      // Behind the surface: unlit without a ray.
      if (dot(points[p].normal, sun) <= 0.0) continue;
      rt::Ray ray;
      ray.origin = to_float(points[p].position_m +
                            points[p].normal * ray_origin_offset_m(points[p].position_m));
      ray.direction = to_float(sun);
      rays.push_back(ray);
      ray_point.push_back(p);
    }
    blocked.assign(rays.size(), 0);
    tracer.occluded(rays, blocked, rt::Coherence::incoherent);
    double* lit = result.fraction.data() + s * result.element_count;
    for (std::size_t k = 0; k < rays.size(); ++k) {
      if (blocked[k] == 0) lit[points[ray_point[k]].element_id] += 1.0;
    }
    for (std::size_t e = 0; e < result.element_count; ++e) {
      const std::uint32_t count = samples.points_per_element[e];
      lit[e] = count == 0 ? 0.0 : lit[e] / static_cast<double>(count);
    }
  }
  return result;
}

}  // namespace urbanray::viewfactor
