// compute_view_factors and sunlit_fractions, parallel and vectorised, give bit for bit what
// the plain serial algorithm gives: one point after another, its M rays drawn by
// stratified_cosine_direction, traced, binned by tregenza_patch_of and fed to the
// accumulators of sky_view.h and element_factors.h; one shadow ray per point and sun. On a
// box city with its ground, a street canyon and a table of two elements per patch, for 1
// and 2 threads.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <vector>

#include "materials/building_type_registry.h"
#include "support/random_city.h"
#include "view_factor_scenes.h"
#include "viewfactor/hemisphere_sampling.h"
#include "viewfactor/random_stream.h"
#include "viewfactor/sunlit_fraction.h"
#include "viewfactor/tregenza_bin.h"
#include "viewfactor/view_factors.h"

namespace urbanray::viewfactor {
namespace {

// The serial algorithm, point by point.
ViewFactors serial_view_factors(const mesh::Mesh& mesh, const mesh::ElementTable& elements,
                                const rt::RayTracer& tracer, const ViewFactorSettings& settings,
                                std::uint64_t seed) {
  ViewFactors result;
  result.samples = make_sample_points(mesh, elements, settings.sample_grid_n, seed);
  const int m = settings.rays_per_point;
  SkyViewAccumulator sky(result.samples.points_per_element, m);
  ElementFactorAccumulator factors(result.samples.points_per_element, m);
  std::vector<rt::Ray> rays(static_cast<std::size_t>(m));
  std::vector<rt::Hit> hits(rays.size());
  PointOutcome outcome;
  for (std::size_t p = 0; p < result.samples.points.size(); ++p) {
    const SamplePoint& point = result.samples.points[p];
    const mesh::FaceFrame& frame = mesh.face_of_patch(point.patch_id).frame;
    RandomStream rng(seed, kHemisphereStream, p);
    const Vec3f origin =
        to_float(point.position_m + point.normal * ray_origin_offset_m(point.position_m));
    for (int r = 0; r < m; ++r) {
      rays[static_cast<std::size_t>(r)] =
          rt::Ray{origin, to_float(stratified_cosine_direction(r, m, rng, frame.u_axis,
                                                               frame.v_axis, point.normal))};
    }
    tracer.intersect(rays, hits, rt::Coherence::incoherent);
    result.rays_traced += rays.size();
    outcome.clear(point.element_id, m);
    for (std::size_t r = 0; r < rays.size(); ++r) {
      if (hits[r].hit()) {
        outcome.hit_elements.push_back(elements.element_at(hits[r].patch_id, hits[r].face_uv_m));
        continue;
      }
      const Vec3 direction = to_double(rays[r].direction);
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
  result.sky = sky.finish();
  result.factors = factors.finish();
  return result;
}

// Every patch split into two elements of half its area; element_at puts every point in the
// first, so the second has no points (and must get empty, zero estimates).
// Two elements of the patch's own material per patch: the faces' layouts are uniform, so
// element_at gives every point the first of them.
mesh::ElementTable two_elements_per_patch(const mesh::Mesh& mesh) {
  mesh::ElementTable table;
  table.mesh = &mesh;
  table.first_element_of_patch.push_back(0);
  for (const mesh::Patch& patch : mesh.patches) {
    for (int k = 0; k < 2; ++k) {
      mesh::Element element;
      element.id = static_cast<std::uint32_t>(table.elements.size());
      element.patch_id = patch.id;
      element.material = patch.material;
      element.area_fraction = 0.5;
      element.area_m2 = 0.5 * patch.area_m2;
      table.elements.push_back(element);
    }
    table.first_element_of_patch.push_back(static_cast<std::uint32_t>(table.elements.size()));
  }
  return table;
}

void expect_matches_serial(const testing::Prepared& p, const mesh::ElementTable& elements,
                           const ViewFactorSettings& settings, std::uint64_t seed) {
  const ViewFactors reference = serial_view_factors(*p.mesh, elements, *p.tracer, settings, seed);
  for (const std::size_t threads : {std::size_t{1}, std::size_t{2}}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    SCOPED_TRACE(threads);
    testing::expect_identical(reference,
                              compute_view_factors(*p.mesh, elements, *p.tracer, settings, seed));
  }
}

TEST(SerialReference, BoxCityWithGroundMatchesTheSerialAlgorithm) {
  const auto p = testing::prepare(support::make_random_box_city(4, 3, 4.0));
  ViewFactorSettings settings;
  settings.sample_grid_n = 1;
  settings.rays_per_point = 16;
  expect_matches_serial(p, p.elements, settings, 21);
}

TEST(SerialReference, StreetCanyonWithMissesAsSkyAndPartStrataMatchesTheSerialAlgorithm) {
  const auto p = testing::prepare(testing::street_canyon(1.0, 2.0, 6.0, 0.5));
  ViewFactorSettings settings;
  settings.sample_grid_n = 3;
  settings.rays_per_point = 37;  // 36 stratified, 1 not
  settings.rays_per_batch = 500;
  settings.below_horizon_miss = BelowHorizonMiss::sky;
  expect_matches_serial(p, p.elements, settings, 4);
}

TEST(SerialReference, PatchesOfTwoElementsMatchTheSerialAlgorithm) {
  const auto p = testing::prepare(testing::street_canyon(1.0, 2.0, 4.0));
  ViewFactorSettings settings;  // 4 x 4 points, 64 rays
  expect_matches_serial(p, two_elements_per_patch(*p.mesh), settings, 8);
}

TEST(SerialReference, DetailedElementsOfWindowedWallsMatchTheSerialAlgorithm) {
  // A box city whose buildings take the shipped building types in turn, with material
  // detail: hits on split patches find their element through the windows' layout.
  scene::Scene scene = support::make_random_box_city(4, 3, 4.0);
  const materials::BuildingTypeRegistry& types = materials::BuildingTypeRegistry::standard();
  scene.building_types = &types;
  for (std::size_t b = 0; b < scene.buildings.size(); ++b) {
    const materials::BuildingTypeId id{static_cast<std::uint16_t>((3 * b) % types.size())};
    scene.buildings[b].building_type = id;
    scene.buildings[b].wall_material = types.type(id).base_material;
  }
  const auto p = testing::prepare(scene);
  const mesh::ElementTable detailed = mesh::detailed_elements(*p.mesh);
  ASSERT_GT(detailed.elements.size(), p.elements.elements.size());
  ViewFactorSettings settings;
  settings.sample_grid_n = 1;  // elements without a stratified point get one inside them
  settings.rays_per_point = 16;
  expect_matches_serial(p, detailed, settings, 9);
}

TEST(SerialReference, SunlitFractionsMatchTheSerialAlgorithm) {
  const auto p = testing::prepare(support::make_random_box_city(4, 3, 4.0));
  const SamplePoints samples = make_sample_points(*p.mesh, p.elements, 2, 6);
  const std::vector<Vec3> suns{normalize(Vec3{0.3, 0.2, 0.9}), normalize(Vec3{-0.6, 0.5, 0.3}),
                               Vec3{0, 0, -1}, normalize(Vec3{0.1, -0.9, 0.05})};
  // One shadow ray per point facing the sun, traced one at a time.
  const std::size_t n = p.elements.elements.size();
  std::vector<double> expected(n * suns.size(), 0.0);
  for (std::size_t s = 0; s < suns.size(); ++s) {
    for (const SamplePoint& point : samples.points) {
      if (dot(point.normal, suns[s]) <= 0.0) continue;
      const rt::Ray ray{
          to_float(point.position_m + point.normal * ray_origin_offset_m(point.position_m)),
          to_float(suns[s])};
      std::uint8_t blocked = 0;
      p.tracer->occluded({&ray, 1}, {&blocked, 1}, rt::Coherence::incoherent);
      if (blocked == 0) expected[s * n + point.element_id] += 1.0;
    }
    for (std::size_t e = 0; e < n; ++e) {
      const std::uint32_t count = samples.points_per_element[e];
      expected[s * n + e] = count == 0 ? 0.0 : expected[s * n + e] / static_cast<double>(count);
    }
  }
  for (const std::size_t threads : {std::size_t{1}, std::size_t{2}}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const SunlitFractions lit = sunlit_fractions(samples, p.elements, *p.tracer, suns);
    EXPECT_EQ(lit.element_count, n);
    EXPECT_EQ(lit.fraction, expected) << threads << " threads";
  }
}

}  // namespace
}  // namespace urbanray::viewfactor
