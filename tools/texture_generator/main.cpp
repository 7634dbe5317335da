// urbanray_make_textures: draws the shipped building types' base.png, window.png and
// window_map.png (docs/textures.md), deterministically, into <out>/<Name>/, and the ground
// and roof materials' textures into <surfaces-out>/<material>.png.
//   urbanray_make_textures --out resources/building_types [--only Name]...
//   urbanray_make_textures --surfaces-out resources/surface_textures
//   urbanray_make_textures --list
// Exit codes as urbanray's: 0 success, 2 bad command line, 1 anything else.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "texture_generator/surface_textures.h"
#include "texture_generator/type_textures.h"

int main(int argc, char** argv) {
  using namespace urbanray;
  using namespace urbanray::texture_generator;
  CLI::App app{"Draws the procedural textures of urbanray's shipped building types",
               "urbanray_make_textures"};
  std::string names;
  for (const TextureRecipe& recipe : shipped_recipes()) {
    names += (names.empty() ? "" : ", ") + recipe.name;
  }
  std::string out;
  std::string surfaces_out;
  std::vector<std::string> only;
  bool list = false;
  app.add_option("--out", out, "the building_types folder to write <Name>/*.png into");
  app.add_option("--only", only, "draw only these types (repeatable); known: " + names);
  app.add_option("--surfaces-out", surfaces_out,
                 "the surface_textures folder to write <material>.png into (ground and roofs)");
  app.add_flag("--list", list, "list the types and what their textures show, then stop");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and the usage hint
    return kExitCodeInputError;
  }

  try {
    if (list) {
      for (const TextureRecipe& recipe : shipped_recipes()) {
        std::cout << recipe.name << ": " << recipe.look << "\n";
      }
      for (const SurfaceTextureRecipe& recipe : shipped_surface_recipes()) {
        std::cout << "surface " << recipe.material << ": " << recipe.look << "\n";
      }
      return 0;
    }
    if (out.empty() && surfaces_out.empty()) {
      throw InputError(
          "--out (the building_types folder to write) or --surfaces-out (the "
          "surface_textures folder) is required");
    }
    if (!surfaces_out.empty()) {
      for (const SurfaceTextureRecipe& recipe : shipped_surface_recipes()) {
        write_surface_texture(recipe, surfaces_out);
        std::cout << "wrote "
                  << (std::filesystem::path(surfaces_out) / (recipe.material + ".png")).string()
                  << "\n";
      }
      if (out.empty()) return 0;
    }
    std::vector<const TextureRecipe*> chosen;
    for (const std::string& name : only) {
      const TextureRecipe* recipe = find_recipe(name);
      if (recipe == nullptr) {
        throw InputError("--only " + name + ": unknown building type; known: " + names);
      }
      chosen.push_back(recipe);
    }
    if (chosen.empty()) {
      for (const TextureRecipe& recipe : shipped_recipes()) chosen.push_back(&recipe);
    }
    for (const TextureRecipe* recipe : chosen) {
      const std::filesystem::path folder = std::filesystem::path(out) / recipe->name;
      write_textures(draw_textures(*recipe), folder);
      std::cout << "wrote " << (folder / "base.png").string() << ", window.png, window_map.png\n";
    }
    return 0;
  } catch (const InputError& e) {
    std::cerr << "urbanray_make_textures: error: " << e.what() << "\n";
    return kExitCodeInputError;
  } catch (const std::exception& e) {
    std::cerr << "urbanray_make_textures: failed: " << e.what() << "\n";
    return 1;
  }
}
