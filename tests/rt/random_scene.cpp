#include "random_scene.h"

#include <array>
#include <cmath>
#include <numbers>

#include "test_mesh.h"

namespace urbanray::rt::testing {

Vec3 random_unit_vector(support::Random& random) {
  const double z = random.uniform(-1.0, 1.0);
  const double phi = 2.0 * std::numbers::pi * random.uniform();
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

mesh::Mesh make_random_primitive_mesh(std::uint64_t seed, std::size_t count) {
  support::Random random(seed);
  TestMeshBuilder builder;
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3 centre{random.uniform(-10, 10), random.uniform(-10, 10), random.uniform(-10, 10)};
    const Vec3 normal = random_unit_vector(random);
    const Vec3 helper = std::abs(normal.z) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
    const Vec3 u_axis = normalize(cross(helper, normal));
    const Vec3 v_axis = cross(normal, u_axis);
    const auto face = builder.add_face(make_frame(centre, u_axis, v_axis));
    // A parallelogram (0,0) (a,0) (a+s,b) (s,b) or a triangle (0,0) (a,0) (s,b), b > 0:
    // counter-clockwise and convex.
    const double a = random.uniform(0.5, 3.0);
    const double b = random.uniform(0.5, 3.0);
    const double s = random.uniform(-1.0, 1.0);
    if (random.uniform() < 0.7) {
      const std::array<Vec2, 4> corners = {{{0, 0}, {a, 0}, {a + s, b}, {s, b}}};
      builder.add_patch(face, corners);
    } else {
      const std::array<Vec2, 3> corners = {{{0, 0}, {a, 0}, {s, b}}};
      builder.add_patch(face, corners);
    }
  }
  return builder.take();
}

Vec3 random_point_on_primitive(const mesh::Mesh& mesh, std::uint32_t id, support::Random& random) {
  const std::array<Vec3, 4> c = primitive_corners(mesh, id);
  const bool triangle = mesh.primitives[id][2] == mesh.primitives[id][3];
  const double pick = random.uniform();
  double r1 = random.uniform();
  double r2 = random.uniform();
  if (r1 + r2 > 1.0) {  // fold the unit square onto the triangle u + v <= 1
    r1 = 1.0 - r1;
    r2 = 1.0 - r2;
  }
  const auto on = [&](const Vec3& p, const Vec3& q, const Vec3& r) {
    return p + (q - p) * r1 + (r - p) * r2;
  };
  if (triangle) return on(c[0], c[1], c[2]);
  const double first = length(cross(c[1] - c[0], c[3] - c[0]));
  const double second = length(cross(c[3] - c[2], c[1] - c[2]));
  return pick * (first + second) < first ? on(c[0], c[1], c[3]) : on(c[2], c[3], c[1]);
}

std::vector<Ray> make_random_rays(const mesh::Mesh& mesh, std::uint64_t seed, std::size_t count) {
  support::Random random(seed);
  std::vector<Ray> rays(count);
  for (Ray& ray : rays) {
    const Vec3 origin{random.uniform(-12, 12), random.uniform(-12, 12), random.uniform(-12, 12)};
    Vec3 direction;
    if (random.uniform() < 0.5 && !mesh.primitives.empty()) {
      const auto id = static_cast<std::uint32_t>(random.index(mesh.primitives.size()));
      direction = normalize(random_point_on_primitive(mesh, id, random) - origin);
    } else {
      direction = random_unit_vector(random);
    }
    direction = direction * random.uniform(0.5, 2.0);
    ray.origin = to_float(origin);
    ray.direction = to_float(direction);
    ray.t_min = random.uniform() < 0.8 ? 0.0f : static_cast<float>(random.uniform(0.0, 5.0));
    ray.t_max = random.uniform() < 0.7 ? kInfinity
                                       : ray.t_min + static_cast<float>(random.uniform(0.0, 30.0));
  }
  return rays;
}

}  // namespace urbanray::rt::testing
