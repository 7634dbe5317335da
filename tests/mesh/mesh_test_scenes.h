// Scenes for the mesh tests, filled in directly as scene::Scene structs (no XML).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/vec.h"
#include "scene/scene.h"

namespace urbanray::mesh::testing {

// A box building: corner (x, y), length along its rotated x axis, width along its rotated y
// axis, rotated counter-clockwise by rotation_deg about the corner; roof u axis = rotation.
scene::Building box_building(int id, Vec2 corner_m, double length_m, double width_m,
                             double height_m, double rotation_deg = 0.0,
                             double base_height_m = 0.0);

// A building with a given counter-clockwise footprint.
scene::Building footprint_building(int id, std::vector<Vec2> footprint_m, double height_m,
                                   double base_height_m = 0.0);

scene::Ground ground(double x0_m, double y0_m, double x1_m, double y1_m);

scene::Surface surface(std::string name, std::vector<Vec3> polygon_m);

scene::Scene make_scene(double patch_size_m, std::vector<scene::Building> buildings,
                        std::vector<scene::Surface> surfaces = {},
                        std::optional<scene::Ground> ground = std::nullopt);

// A random star-shaped simple polygon, counter-clockwise: `vertex_count` vertices at
// increasing random angles around `center`, at radii in [0.2, 1] * radius_m.
std::vector<Vec2> random_star_polygon(std::uint64_t seed, std::size_t vertex_count, Vec2 center,
                                      double radius_m);

}  // namespace urbanray::mesh::testing
