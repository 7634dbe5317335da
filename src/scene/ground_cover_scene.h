// City objects that cover the ground - roads, railways, squares, land use, plant cover, water
// bodies (CityJSON) - as the ground's materials: each object's area seen from above takes its
// type's material, on the ground's land-cover grid.
#pragma once

#include "scene/scene.h"
#include "scene/scene_description.h"

namespace urbanray::scene {

// The materials ground covers take unless a <cover type=... is=...> says otherwise: Road and
// TransportSquare asphalt, Railway gravel (the track bed), PlantCover grass, WaterBody water;
// LandUse the ground's own material (land use says what the land is for, not what covers it:
// map it by class with <cover>).
struct GroundCoverMaterial {
  GroundCoverType type;
  const char* material;  // nullptr: the ground's material
};
inline constexpr GroundCoverMaterial kGroundCoverMaterials[] = {
    {GroundCoverType::road, "asphalt"},
    {GroundCoverType::railway, "gravel"},
    {GroundCoverType::transport_square, "asphalt"},
    {GroundCoverType::land_use, nullptr},
    {GroundCoverType::plant_cover, "grass"},
    {GroundCoverType::water_body, "water"}};

// Burns the ground covers of every <city> onto the ground's land cover (a <landcover>
// raster's grid when there is one, the covers winning where they lie; else a grid of half a
// patch over the ground). Later objects cover earlier ones. InputError at a <cover> that
// names an unknown type or material.
void add_ground_covers(const SceneDescription& description, Scene& scene);

}  // namespace urbanray::scene
