// What a surface looks like at a point, for the visual renderer: the linear RGB reflectance
// at (patch, face u, v), read through the face's layout (materials/face_layout.h), the same
// call the physics makes, so the picture shows the materials the simulation used. Textures
// are mipmapped (render/mip_texture.h): a lookup names the footprint of its ray on the
// surface and reads the level whose texels are that size.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/vec.h"
#include "materials/building_type.h"
#include "materials/image.h"
#include "materials/surface_textures.h"
#include "mesh/mesh.h"
#include "render/mip_texture.h"
#include "render/srgb.h"

namespace urbanray::render {

class SurfaceAppearance {
 public:
  // The mesh and the textures must outlive this.
  explicit SurfaceAppearance(const mesh::Mesh& mesh, const materials::SurfaceTextures& textures =
                                                         materials::SurfaceTextures::standard());

  // On a wall of a building type, with material_detail: the window texture stretched over
  // each window (the layout's window (s, t)), the base texture tiled in metres where the wall
  // is the type's own base material; without material_detail the base texture (or material)
  // all over, windows left out, as the physics' uniform wall. Anywhere else (roofs, the
  // ground, untyped walls, a base material that replaces the type's): the material's surface
  // texture (materials/surface_textures.h) tiled every kSurfaceTextureTile_m and scaled so
  // that its mean luminance is the material's albedo, or a flat grey of the albedo where the
  // material has no texture. Texels are decoded from sRGB to linear; each texture is read at
  // the mip level for a footprint of footprint_m metres on the surface (0: level 0, the
  // image itself, nearest texel as materials::Image::nearest and nearest_tiled).
  LinearRgb reflectance(std::uint32_t patch_id, Vec2 face_uv_m, bool material_detail = true,
                        float footprint_m = 0.0f) const;
  // The flat grey of a material: its shortwave albedo in each channel.
  LinearRgb flat_colour(materials::MaterialId material) const;
  // The reflectance of a material's own look at face point face_uv_m: its surface texture,
  // scaled to its albedo, or its flat grey.
  LinearRgb material_colour(materials::MaterialId material, Vec2 face_uv_m,
                            float footprint_m = 0.0f) const;

 private:
  struct MaterialLook {
    LinearRgb flat;
    std::unique_ptr<MipTexture> texture;  // null: flat; else scaled to the albedo
    float inverse_texel_m = 0.0f;         // level-0 texels per metre
  };
  // A building type's textures, for the faces it lays out.
  struct TypeLook {
    const materials::BuildingType* type = nullptr;
    std::unique_ptr<MipTexture> base;    // null: the type has no base texture
    std::unique_ptr<MipTexture> window;  // null: no window texture
    float base_texels_per_m = 0.0f;
    float window_texels_per_m = 0.0f;
  };
  static constexpr std::uint32_t kNoType = 0xFFFFFFFFu;

  const mesh::Mesh& mesh_;
  std::vector<MaterialLook> looks_;          // by material id
  std::vector<TypeLook> types_;              // the building types of the mesh's faces
  std::vector<std::uint32_t> type_of_face_;  // index into types_, or kNoType
};

// The relative luminance of linear RGB, ITU-R BT.709 primaries (Y = 0.2126 R + 0.7152 G +
// 0.0722 B; IEC 61966-2-1 sRGB uses the same).
float relative_luminance(const LinearRgb& colour);

}  // namespace urbanray::render
