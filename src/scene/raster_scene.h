// Rasters in a scene: the buildings of each <buildings><raster dsm=... dem=...> (with the
// canopy DSM kept), and the ground's materials from a <landcover raster=...>.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.h"
#include "scene/scene_description.h"

namespace urbanray::scene {

// UMEP's land-cover classes and the materials they take unless <class> says otherwise:
// 1 paved -> asphalt, 2 buildings -> tar_paper, 3 evergreen and 4 deciduous trees -> grass (the
// ground beneath them), 5 grass -> grass, 6 bare soil -> soil, 7 water -> water.
struct LandCoverClass {
  int value;
  const char* name;
  const char* material;
};
inline constexpr LandCoverClass kUmepLandCoverClasses[] = {{1, "paved", "asphalt"},
                                                           {2, "buildings", "tar_paper"},
                                                           {3, "evergreen trees", "grass"},
                                                           {4, "deciduous trees", "grass"},
                                                           {5, "grass", "grass"},
                                                           {6, "bare soil", "soil"},
                                                           {7, "water", "water"}};

// The raster a scene's attribute names (relative to the scene file). InputError at the
// attribute when it is empty, missing or unreadable.
RasterGrid read_scene_raster(const SceneDescription& description, const Located<std::string>& name);

// `crs` (of a raster, a relief: `what`) as the scene's; nothing when it is empty. InputError
// at `where` when the scene's data is in another.
void adopt_crs(Scene& scene, const std::string& crs, const FileLocation& where,
               const std::string& label, std::string_view what);

// Adds the buildings of every <raster> (ids after the scene's), a ground over the first
// raster's extent when the scene has none, its canopy DSM, and its CRS (which must agree with
// the scene's). InputError at the element for missing, unreadable or mismatched rasters.
void add_raster_buildings(const SceneDescription& description, Scene& scene,
                          std::vector<std::string>* warnings);

// The ground's land cover (Ground::land_cover). InputError when the scene has no ground or
// a class names an unknown material; cells of classes neither listed nor UMEP's take the
// ground's material, with a warning that counts them.
void add_land_cover(const SceneDescription& description, Scene& scene,
                    std::vector<std::string>* warnings);

}  // namespace urbanray::scene
