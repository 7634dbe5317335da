#include "texture_generator/surface_textures.h"

#include <algorithm>

#include "texture_generator/surface_skins.h"
#include "texture_generator/type_textures.h"

namespace urbanray::texture_generator {
namespace {

std::vector<SurfaceTextureRecipe> make_surface_recipes() {
  // Paving: 1 m cast slabs (the concrete wall skin's formwork joints as slab joints).
  const auto paving = [](Colour tone, std::uint32_t seed) {
    ConcreteStyle style;
    style.concrete = tone;
    style.formwork_columns = 2;
    style.formwork_rows = 2;
    style.joint_m = 0.01;
    style.seed = seed;
    return concrete_wall(style);
  };
  std::vector<SurfaceTextureRecipe> recipes{
      {"asphalt", "dense asphalt with light aggregate chips", asphalt_surface(101)},
      {"clay_tile", "staggered rows of terracotta roof tiles", clay_tile_surface(102)},
      {"concrete", "1 m concrete paving slabs", paving(rgb255(150, 150, 145), 103)},
      {"dark_concrete", "1 m dark concrete slabs", paving(rgb255(110, 110, 108), 104)},
      {"grass", "mown grass with drier patches", grass_surface(105)},
      {"gravel", "loose grey-beige gravel", gravel_surface(106)},
      {"light_concrete", "1 m light concrete slabs", paving(rgb255(196, 194, 186), 107)},
      {"metal_roof", "standing-seam metal roof, 0.5 m pans", metal_roof_surface(108)},
      // Walls of buildings without a type, and free surfaces of brick.
      {"red_brick", "red brick in running bond (the brick wall skin)", brick_wall(BrickStyle{})},
      {"slate", "staggered natural slates", slate_surface(109)},
      {"soil", "bare brown soil with clods and stones", soil_surface(110)},
      {"tar_paper", "mineral-surfaced roofing felt in 1 m rolls", tar_paper_surface(111)},
  };
  std::sort(recipes.begin(), recipes.end(),
            [](const SurfaceTextureRecipe& a, const SurfaceTextureRecipe& b) {
              return a.material < b.material;
            });
  return recipes;
}

}  // namespace

const std::vector<SurfaceTextureRecipe>& shipped_surface_recipes() {
  static const std::vector<SurfaceTextureRecipe> recipes = make_surface_recipes();
  return recipes;
}

materials::Image draw_surface_texture(const SurfaceTextureRecipe& recipe) {
  return draw_tile(recipe.skin, kSurfaceSizePixels);
}

void write_surface_texture(const SurfaceTextureRecipe& recipe,
                           const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  draw_surface_texture(recipe).write_png(folder / (recipe.material + ".png"));
}

}  // namespace urbanray::texture_generator
