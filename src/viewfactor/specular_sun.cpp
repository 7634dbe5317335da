#include "viewfactor/specular_sun.h"

#include <algorithm>

#include "core/check.h"
#include "viewfactor/view_factors.h"

namespace urbanray::viewfactor {

SpecularSunReflection::SpecularSunReflection(const SamplePoints& samples,
                                             const mesh::ElementTable& elements,
                                             std::span<const double> specular_reflectance)
    : samples_(samples),
      elements_(elements),
      specular_reflectance_(specular_reflectance.begin(), specular_reflectance.end()) {
  UR_CHECK_EQ(specular_reflectance.size(), elements.elements.size(),
              "one specular reflectance per element");
  for (std::size_t p = 0; p < samples.points.size(); ++p) {
    const double rho_s = specular_reflectance_[samples.points[p].element_id];
    UR_CHECK(rho_s >= 0.0 && rho_s <= 1.0, "specular reflectance in [0, 1]");
    if (rho_s > 0.0) mirror_points_.push_back(static_cast<std::uint32_t>(p));
  }
}

std::uint64_t SpecularSunReflection::trace(const rt::RayTracer& tracer, Vec3 sun,
                                           std::span<double> irradiance_per_dni) const {
  UR_CHECK_EQ(irradiance_per_dni.size(), elements_.elements.size(), "one value per element");
  std::fill(irradiance_per_dni.begin(), irradiance_per_dni.end(), 0.0);
  if (mirror_points_.empty()) return 0;
  const std::vector<SamplePoint>& points = samples_.points;

  // Step 1: shadow rays from the points that face the sun.
  std::vector<std::uint32_t> facing;
  std::vector<rt::Ray> rays;
  for (const std::uint32_t p : mirror_points_) {
    if (dot(points[p].normal, sun) <= 0.0) continue;
    rt::Ray ray;
    ray.origin = to_float(points[p].position_m +
                          points[p].normal * ray_origin_offset_m(points[p].position_m));
    ray.direction = to_float(sun);
    rays.push_back(ray);
    facing.push_back(p);
  }
  std::vector<std::uint8_t> blocked(rays.size(), 0);
  if (!rays.empty()) tracer.occluded(rays, blocked, rt::Coherence::incoherent);
  std::uint64_t traced = rays.size();

  // Step 2: mirror rays from the lit ones, r = 2 (n . s) n - s.
  std::vector<std::uint32_t> lit;
  std::vector<rt::Ray> mirror_rays;
  for (std::size_t k = 0; k < facing.size(); ++k) {
    if (blocked[k] != 0) continue;
    const SamplePoint& point = points[facing[k]];
    const Vec3 mirror = point.normal * (2.0 * dot(point.normal, sun)) - sun;
    rt::Ray ray;
    ray.origin = to_float(point.position_m + point.normal * ray_origin_offset_m(point.position_m));
    ray.direction = to_float(normalize(mirror));
    mirror_rays.push_back(ray);
    lit.push_back(facing[k]);
  }
  std::vector<rt::Hit> hits(mirror_rays.size());
  if (!mirror_rays.empty()) tracer.intersect(mirror_rays, hits, rt::Coherence::incoherent);
  traced += mirror_rays.size();

  // Step 3: each landed ray's power onto the element it hit, in point order.
  for (std::size_t k = 0; k < lit.size(); ++k) {
    if (!hits[k].hit()) continue;  // to the sky
    const SamplePoint& point = points[lit[k]];
    const mesh::Element& source = elements_.elements[point.element_id];
    const std::uint32_t target = elements_.element_at(hits[k].patch_id, hits[k].face_uv_m);
    const double power_per_dni = specular_reflectance_[point.element_id] * dot(point.normal, sun) *
                                 source.area_m2 /
                                 static_cast<double>(samples_.points_per_element[point.element_id]);
    irradiance_per_dni[target] += power_per_dni / elements_.elements[target].area_m2;
  }
  return traced;
}

}  // namespace urbanray::viewfactor
