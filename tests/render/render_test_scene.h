// The render tests' scene: one 10 m x 8 m x 9 m box on an asphalt ground, its walls laid out
// by a building type made here in code (so that the pictures depend on nothing in resources/):
// windows 2 m x 1.5 m with 2 m gaps, 3 m floors, window fraction 0.8. Per 10 m wall
// (south, north): n = floor(0.8 x 10 / 4) = 2 windows a floor, the 6 m row centred, so
// windows at u in [2, 4) and [6, 8); per 8 m wall: n = floor(6.4 / 4) = 1, at u in [3, 5).
// Floors k = 0, 1, 2 have their window at v in [3k + 0.75, 3k + 2.25). The window texture is
// one colour (kWindowTexel); the base texture a 2 x 2 checker tiled every 1 m.
#pragma once

#include <memory>

#include "materials/building_type.h"
#include "materials/image.h"
#include "mesh/mesh.h"
#include "render/camera.h"
#include "rt/ray_tracer.h"
#include "scene/scene.h"

namespace urbanray::render::testing {

inline constexpr materials::Rgb8 kWindowTexel{40, 90, 160};
inline constexpr materials::Rgb8 kBaseTexelA{178, 84, 60};  // texels (0, 0) and (1, 1)
inline constexpr materials::Rgb8 kBaseTexelB{128, 56, 44};  // texels (1, 0) and (0, 1)

inline constexpr double kBoxLength_m = 10.0;  // along x
inline constexpr double kBoxWidth_m = 8.0;    // along y
inline constexpr double kBoxHeight_m = 9.0;

// The building type (static: it outlives every mesh).
const materials::BuildingType& test_building_type();

struct BoxScene {
  scene::Scene scene;
  mesh::Mesh mesh;
  std::unique_ptr<rt::RayTracer> tracer;         // the default backend
  std::unique_ptr<rt::RayTracer> merged_tracer;  // the same over the merged primitives
};

// The box with corner (0, 0), the ground [-30, 40]^2, 2 m patches, its walls windowed by
// test_building_type(). On the heap: the tracer refers to the mesh beside it.
std::unique_ptr<BoxScene> make_box_scene();

// The tests' view of the box from the south-west, above: its south and west walls, roof and
// the ground around it, 50 degrees field of view, width x height pixels.
inline Camera box_overview_camera(int width, int height) {
  Camera camera;
  camera.eye = {-14.0, -20.0, 12.0};
  camera.look_at = {5.0, 4.0, 3.0};
  camera.fov_deg = 50.0;
  camera.width = width;
  camera.height = height;
  return camera;
}

}  // namespace urbanray::render::testing
