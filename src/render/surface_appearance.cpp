#include "render/surface_appearance.h"

#include <cmath>

#include "core/check.h"
#include "materials/material_properties.h"

namespace urbanray::render {
namespace {

LinearRgb decode(materials::Rgb8 texel) {
  return {linear_from_srgb8(texel.r), linear_from_srgb8(texel.g), linear_from_srgb8(texel.b)};
}

// The mean linear luminance of an image's texels.
double mean_luminance(const materials::Image& image) {
  double sum = 0.0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) sum += relative_luminance(decode(image.at(x, y)));
  }
  return sum / (static_cast<double>(image.width()) * static_cast<double>(image.height()));
}

// Level-0 texels per metre of a texture of width x height texels covering size_m.x by
// size_m.y metres: the geometric mean of the two directions (the level is one for both).
float texels_per_m(int width, int height, Vec2 size_m) {
  return static_cast<float>(
      std::sqrt(static_cast<double>(width) / size_m.x * (static_cast<double>(height) / size_m.y)));
}

}  // namespace

float relative_luminance(const LinearRgb& colour) {
  return 0.2126f * colour.r + 0.7152f * colour.g + 0.0722f * colour.b;
}

SurfaceAppearance::SurfaceAppearance(const mesh::Mesh& mesh,
                                     const materials::SurfaceTextures& textures)
    : mesh_(mesh), type_of_face_(mesh.faces.size(), kNoType) {
  const std::size_t count = materials::MaterialCatalog::builtin().names().size();
  looks_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const materials::MaterialId id{static_cast<std::uint16_t>(i)};
    const auto albedo = static_cast<float>(materials::material_properties(id).albedo);
    MaterialLook& look = looks_[i];
    look.flat = {albedo, albedo, albedo};
    if (const materials::Image* texture = textures.texture_of(id)) {
      const double luminance = mean_luminance(*texture);
      // A black texture cannot be scaled to the albedo: the material stays flat.
      if (luminance > 0.0) {
        look.texture =
            std::make_unique<MipTexture>(*texture, static_cast<float>(albedo / luminance));
        look.inverse_texel_m =
            texels_per_m(texture->width(), texture->height(),
                         {materials::kSurfaceTextureTile_m, materials::kSurfaceTextureTile_m});
      }
    }
  }
  // The building types the faces use, each mipmapped once.
  for (const mesh::Face& face : mesh.faces) {
    const materials::BuildingType* type = face.layout.building_type();
    if (type == nullptr) continue;
    std::uint32_t index = 0;
    while (index < types_.size() && types_[index].type != type) ++index;
    if (index == types_.size()) {
      TypeLook look;
      look.type = type;
      if (!type->base_texture.empty()) {
        look.base = std::make_unique<MipTexture>(type->base_texture);
        look.base_texels_per_m = texels_per_m(type->base_texture.width(),
                                              type->base_texture.height(), type->base_tile_m);
      }
      if (!type->window_texture.empty() && type->wall.window_width_m > 0.0 &&
          type->wall.window_height_m > 0.0) {
        look.window = std::make_unique<MipTexture>(type->window_texture);
        look.window_texels_per_m =
            texels_per_m(type->window_texture.width(), type->window_texture.height(),
                         {type->wall.window_width_m, type->wall.window_height_m});
      }
      types_.push_back(std::move(look));
    }
    type_of_face_[face.id] = index;
  }
}

LinearRgb SurfaceAppearance::flat_colour(materials::MaterialId material) const {
  UR_CHECK_LT(material.index, looks_.size(), "material id within the catalog");
  return looks_[material.index].flat;
}

LinearRgb SurfaceAppearance::material_colour(materials::MaterialId material, Vec2 face_uv_m,
                                             float footprint_m) const {
  UR_CHECK_LT(material.index, looks_.size(), "material id within the catalog");
  const MaterialLook& look = looks_[material.index];
  if (!look.texture) return look.flat;
  constexpr double inverse_tile = 1.0 / materials::kSurfaceTextureTile_m;
  return look.texture->nearest_tiled(face_uv_m.x * inverse_tile, face_uv_m.y * inverse_tile,
                                     look.texture->level_for(footprint_m * look.inverse_texel_m));
}

LinearRgb SurfaceAppearance::reflectance(std::uint32_t patch_id, Vec2 face_uv_m,
                                         bool material_detail, float footprint_m) const {
  const std::uint32_t face_id = mesh_.patches[patch_id].face_id;
  const materials::FaceLayout& layout = mesh_.faces[face_id].layout;
  const materials::BuildingType* type = layout.building_type();
  if (type == nullptr) {
    // A land-cover grid shows per cell where the physics splits patches by it, else per patch
    // (the patch's material: the class at its centroid).
    return material_colour(
        material_detail ? layout.at(face_uv_m).material : mesh_.patches[patch_id].material,
        face_uv_m, footprint_m);
  }
  const TypeLook& look = types_[type_of_face_[face_id]];
  if (!material_detail) {
    // The uniform wall: the base skin over windows too.
    if (layout.base_material() == type->base_material && look.base) {
      return look.base->nearest_tiled(face_uv_m.x / type->base_tile_m.x,
                                      face_uv_m.y / type->base_tile_m.y,
                                      look.base->level_for(footprint_m * look.base_texels_per_m));
    }
    return material_colour(layout.base_material(), face_uv_m, footprint_m);
  }
  // The skin decides the texture; only a window without a texture needs its material (the
  // window map's, the one lookup that misses the cache for distant walls).
  const materials::FaceLayout::SkinSample sample = layout.skin_at(face_uv_m);
  if (sample.skin == materials::Skin::window) {
    if (look.window) {
      return look.window->nearest(sample.texture_st.x, sample.texture_st.y,
                                  look.window->level_for(footprint_m * look.window_texels_per_m));
    }
    return material_colour(layout.at(face_uv_m).material, face_uv_m, footprint_m);
  }
  if (layout.base_material() == type->base_material && look.base) {
    return look.base->nearest_tiled(sample.texture_st.x, sample.texture_st.y,
                                    look.base->level_for(footprint_m * look.base_texels_per_m));
  }
  return material_colour(layout.base_material(), face_uv_m, footprint_m);
}

}  // namespace urbanray::render
