#include "texture_generator/type_textures.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace urbanray::texture_generator {
namespace {

// Supersampling: the mean of kSamples x kSamples stratified samples (cell centres) per pixel.
constexpr int kSamples = 3;

// A window of the type's size with the usual painted frame; recipes change what differs.
WindowDesign window_of(double width_m, double height_m, std::uint32_t seed) {
  WindowDesign design;
  design.width_m = width_m;
  design.height_m = height_m;
  design.seed = seed;
  return design;
}

std::vector<TextureRecipe> make_recipes() {
  std::vector<TextureRecipe> recipes;

  {  // CheckBoard: the thesis' test case; the whole window is glass.
    BrickStyle brick;
    brick.brick = rgb255(164, 78, 52);
    brick.seed = 11;
    WindowDesign window = window_of(1.50, 1.50, 111);
    window.frame_m = 0.0;
    recipes.push_back({"CheckBoard", "orange-red brick; the window all glass, no frame",
                       brick_wall(brick), window});
  }
  {  // ConcreteType1: board-formed grey concrete.
    ConcreteStyle concrete;
    concrete.concrete = rgb255(150, 150, 145);
    concrete.formwork_columns = 2;
    concrete.formwork_rows = 4;
    concrete.tie_holes = true;
    concrete.seed = 12;
    WindowDesign window = window_of(1.00, 1.50, 112);
    window.frame_look = FrameLook::metal;
    window.frame_colour = rgb255(172, 174, 178);
    window.frame_m = 0.06;
    window.pane_rows = 2;
    recipes.push_back({"ConcreteType1",
                       "grey concrete with formwork joints and tie holes; an aluminium-framed "
                       "window with a transom",
                       concrete_wall(concrete), window});
  }
  {  // ConcreteType2: smooth light concrete.
    ConcreteStyle concrete;
    concrete.concrete = rgb255(204, 201, 192);
    concrete.mottling = 0.06;
    concrete.pores = 0.6;
    concrete.seed = 13;
    WindowDesign window = window_of(2.50, 2.50, 113);
    window.frame_look = FrameLook::metal;
    window.frame_colour = rgb255(62, 62, 64);
    window.frame_m = 0.07;
    window.pane_columns = 3;
    recipes.push_back({"ConcreteType2",
                       "smooth light concrete; a dark-framed window of three panes",
                       concrete_wall(concrete), window});
  }
  {  // DarkConcrete.
    ConcreteStyle concrete;
    concrete.concrete = rgb255(78, 78, 80);
    concrete.mottling = 0.14;
    concrete.pores = 1.4;
    concrete.seed = 14;
    WindowDesign window = window_of(1.50, 3.00, 114);
    window.frame_look = FrameLook::metal;
    window.frame_colour = rgb255(28, 28, 30);
    window.pane_columns = 2;
    window.pane_rows = 4;
    recipes.push_back({"DarkConcrete",
                       "dark mottled concrete; a tall black-framed window of 2 x 4 panes",
                       concrete_wall(concrete), window});
  }
  {  // European: rusticated plaster, windows with shutters.
    PlasterStyle plaster;
    plaster.seed = 15;
    WindowDesign window = window_of(2.50, 2.50, 115);
    window.shutter_m = 0.45;
    window.frame_m = 0.08;
    window.pane_columns = 2;
    window.pane_rows = 3;
    recipes.push_back({"European",
                       "light plaster with rustication grooves; a white casement window of "
                       "2 x 3 panes between green louvred shutters (the shutters are frame "
                       "in the map)",
                       rusticated_plaster(plaster), window});
  }
  {  // GlassCurtainWall: floor-high glass over a steel spandrel.
    SteelPanelStyle steel;
    steel.steel = rgb255(150, 155, 160);
    steel.seed = 16;
    WindowDesign window = window_of(1.50, 3.60, 116);
    window.frame_look = FrameLook::metal;
    window.frame_colour = rgb255(46, 49, 54);
    window.frame_m = 0.05;
    window.spandrel_fraction = 0.25;
    window.glass_tint = rgb255(92, 132, 150);
    recipes.push_back({"GlassCurtainWall",
                       "steel panels; floor-high glass in a thin dark frame above a steel "
                       "spandrel panel (blue in the map) in the bottom quarter",
                       steel_panels(steel), window});
  }
  {  // HalfAndHalf: the thesis' test case; glass above, wall below.
    BrickStyle brick;
    brick.brick = rgb255(142, 60, 44);
    brick.seed = 17;
    WindowDesign window = window_of(1.50, 13.50, 117);
    window.frame_m = 0.0;
    window.wall_fraction = 0.5;
    recipes.push_back({"HalfAndHalf",
                       "red brick; the window's top half glass, its bottom half brick wall",
                       brick_wall(brick), window});
  }
  {  // Marble, with arched windows.
    MarbleStyle stone;
    stone.seed = 18;
    WindowDesign window = window_of(1.50, 3.00, 118);
    window.shape = WindowShape::arched;
    window.frame_look = FrameLook::metal;
    window.frame_colour = rgb255(92, 72, 46);
    window.frame_m = 0.07;
    window.pane_columns = 2;
    window.pane_rows = 3;
    recipes.push_back({"Marble",
                       "white marble with grey veins; a round-arched bronze-framed window "
                       "(the corners above the arch are wall in the map)",
                       marble(stone), window});
  }
  {  // Mud: adobe with small wooden windows.
    MudBrickStyle mud;
    mud.seed = 19;
    WindowDesign window = window_of(1.00, 1.20, 119);
    window.frame_look = FrameLook::wood;
    window.frame_colour = rgb255(92, 60, 34);
    window.frame_m = 0.12;
    window.mullion_m = 0.06;
    window.pane_columns = 2;
    window.pane_rows = 2;
    window.glass_tint = rgb255(110, 128, 130);
    recipes.push_back({"Mud",
                       "mud brick with thick earthen joints and straw; a small window in a "
                       "heavy wooden frame with a cross",
                       mud_brick_wall(mud), window});
  }
  {  // RedBrickType1.
    BrickStyle brick;
    brick.seed = 20;
    WindowDesign window = window_of(1.75, 1.75, 120);
    window.pane_columns = 2;
    window.pane_rows = 2;
    window.mullion_m = 0.06;
    recipes.push_back({"RedBrickType1",
                       "red brick in running bond; a white-framed window with a cross "
                       "mullion",
                       brick_wall(brick), window});
  }
  {  // RedBrickType2.
    BrickStyle brick;
    brick.brick = rgb255(112, 40, 31);
    brick.mortar = rgb255(158, 152, 144);
    brick.seed = 21;
    WindowDesign window = window_of(2.00, 3.00, 121);
    window.frame_colour = rgb255(230, 224, 208);
    window.pane_columns = 2;
    window.pane_rows = 3;
    recipes.push_back({"RedBrickType2",
                       "darker red brick; a tall cream-framed window of 2 x 3 panes",
                       brick_wall(brick), window});
  }
  {  // RoundWindows: a round window in a square of wall.
    BrickStyle brick;
    brick.brick = rgb255(156, 72, 50);
    brick.seed = 22;
    WindowDesign window = window_of(1.50, 1.50, 122);
    window.shape = WindowShape::round;
    window.round_margin_m = 0.05;
    window.frame_look = FrameLook::metal;
    window.frame_colour = rgb255(52, 52, 56);
    window.frame_m = 0.08;
    recipes.push_back({"RoundWindows",
                       "red brick; a round window: a glass disc in a dark ring frame, brick "
                       "in the corners (wall in the map)",
                       brick_wall(brick), window});
  }
  {  // SkyscraperType1: steel cladding, glass with a thin frame.
    SteelPanelStyle steel;
    steel.seed = 23;
    WindowDesign window = window_of(1.50, 1.50, 123);
    window.frame_look = FrameLook::metal;
    window.frame_colour = rgb255(40, 42, 46);
    window.frame_m = 0.03;
    window.glass_tint = rgb255(96, 140, 150);
    recipes.push_back({"SkyscraperType1",
                       "brushed steel panels; blue-green glass in a thin dark frame",
                       steel_panels(steel), window});
  }
  {  // SkyscraperType2: dark precast concrete, blue-grey glass.
    ConcreteStyle concrete;
    concrete.concrete = rgb255(70, 72, 75);
    concrete.mottling = 0.06;
    concrete.pores = 0.5;
    concrete.formwork_columns = 1;
    concrete.formwork_rows = 2;
    concrete.joint_m = 0.012;
    concrete.seed = 24;
    WindowDesign window = window_of(1.00, 1.00, 124);
    window.frame_look = FrameLook::metal;
    window.frame_colour = rgb255(56, 59, 64);
    window.frame_m = 0.04;
    window.glass_tint = rgb255(100, 114, 136);
    recipes.push_back({"SkyscraperType2",
                       "dark precast concrete panels; blue-grey glass in a thin frame",
                       concrete_wall(concrete), window});
  }

  std::sort(recipes.begin(), recipes.end(),
            [](const TextureRecipe& a, const TextureRecipe& b) { return a.name < b.name; });
  return recipes;
}

// The mean colour of a pixel of an image covering `size_m` metres, y down from the top row:
// kSamples x kSamples samples at the centres of equal sub-cells.
template <typename Shade>
Colour pixel_mean(int x, int y, int width, int height, Vec2 size_m, const Shade& shade) {
  Colour sum;
  for (int j = 0; j < kSamples; ++j) {
    for (int i = 0; i < kSamples; ++i) {
      const double px = x + (i + 0.5) / kSamples;
      const double py = y + (j + 0.5) / kSamples;
      sum = sum + shade(Vec2{px / width * size_m.x, (height - py) / height * size_m.y});
    }
  }
  return sum * (1.0 / (kSamples * kSamples));
}

}  // namespace

const std::vector<TextureRecipe>& shipped_recipes() {
  static const std::vector<TextureRecipe> recipes = make_recipes();
  return recipes;
}

const TextureRecipe* find_recipe(const std::string& name) {
  for (const TextureRecipe& recipe : shipped_recipes()) {
    if (recipe.name == name) return &recipe;
  }
  return nullptr;
}

int window_height_pixels(const WindowDesign& window) {
  return static_cast<int>(std::lround(kWindowWidthPixels * window.height_m / window.width_m));
}

materials::Image draw_tile(const WallSkin& skin, int size_pixels) {
  materials::Image tile(size_pixels, size_pixels);
  const Vec2 size_m{kTileMetres, kTileMetres};
  for (int y = 0; y < size_pixels; ++y) {
    for (int x = 0; x < size_pixels; ++x) {
      tile.set(x, y, to_rgb8(pixel_mean(x, y, size_pixels, size_pixels, size_m, skin)));
    }
  }
  return tile;
}

TypeTextures draw_textures(const TextureRecipe& recipe) {
  TypeTextures textures;
  textures.base = draw_tile(recipe.wall, kBaseSizePixels);

  const WindowDesign& design = recipe.window;
  const int width = kWindowWidthPixels, height = window_height_pixels(design);
  UR_CHECK_GT(height, 0, "a window is at least one pixel high");
  const Vec2 window_size{design.width_m, design.height_m};
  const auto shade = [&](Vec2 p) { return window_colour(design, recipe.wall, p); };
  textures.window = materials::Image(width, height);
  textures.window_map = materials::Image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      textures.window.set(x, y, to_rgb8(pixel_mean(x, y, width, height, window_size, shade)));
      // The map: the part at the texel's centre, in exactly one of the four colours.
      const Vec2 centre{(x + 0.5) / width * design.width_m,
                        (height - (y + 0.5)) / height * design.height_m};
      textures.window_map.set(x, y, window_map_colour(window_point(design, centre).part));
    }
  }
  return textures;
}

void write_textures(const TypeTextures& textures, const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  textures.base.write_png(folder / "base.png");
  textures.window.write_png(folder / "window.png");
  textures.window_map.write_png(folder / "window_map.png");
}

}  // namespace urbanray::texture_generator
