// The terrain of a scene (<terrain dem=...> or <terrain relief=...>): the ground as a height
// field, and every footprint building set on it.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/scene_description.h"

namespace urbanray::scene {

// Reads the <terrain> (its DEM, or the relief the importer read), gives the scene a ground
// over its extent when it has none, adopts its CRS (which must agree with the scene's), and
// sets every building without a hull on it: base_height_m is raised by the lowest terrain
// height along the footprint (ground_height_m), and a raster building reaches its DSM roof
// height (Building::surface_top_m). Buildings off the terrain stay on z = 0,
// with a warning that counts them. InputError at the element for an unreadable DEM, a
// terrain without triangles, or one that misses the ground rectangle.
void add_terrain(const SceneDescription& description, Scene& scene,
                 std::vector<std::string>* warnings);

}  // namespace urbanray::scene
