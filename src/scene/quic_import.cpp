#include "scene/quic_import.h"

#include <algorithm>
#include <pugixml.hpp>
#include <sstream>
#include <vector>

#include "core/input_error.h"
#include "materials/material_catalog.h"
#include "scene/building_builder.h"
#include "scene/number_parsing.h"
#include "scene/quic_buildings_file.h"
#include "scene/quic_description.h"
#include "scene/xml_attribute_writing.h"

namespace urbanray::scene {
namespace {

void set_text(pugi::xml_node node, const char* attribute, std::string_view value) {
  node.append_attribute(attribute).set_value(std::string(value).c_str());
}

std::string footprint_text(const std::vector<Vec2>& footprint) {
  std::string text;
  for (const Vec2& p : footprint) {
    if (!text.empty()) text += ' ';
    text += format_number(p.x) + "," + format_number(p.y);
  }
  return text;
}

}  // namespace

std::string import_quic_as_scene_xml(const std::filesystem::path& qu_buildings_inp) {
  const QuicBuildingsFile file = read_quic_buildings(qu_buildings_inp);
  const materials::MaterialCatalog& catalog = materials::MaterialCatalog::builtin();

  // Step 1: the project as the scene loader reads it, every building validated, ids included.
  const SceneDescription project = quic_project_description(file, qu_buildings_inp.stem().string());
  std::vector<Building> buildings;
  for (const BuildingDescription& description : project.buildings->buildings) {
    buildings.push_back(build_building(description));
  }

  // Step 2: the document.
  pugi::xml_document document;
  const std::string source_name = qu_buildings_inp.filename().string();
  std::string provenance = " Imported by urbanray from " + source_name + " (QUIC " + file.version +
                           "): " + std::to_string(buildings.size()) + " solid building(s)";
  if (file.canopies_skipped > 0) {
    provenance +=
        "; " + std::to_string(file.canopies_skipped) + " canopy building(s) (vegetation) skipped";
  }
  document.append_child(pugi::node_comment).set_value((provenance + ". ").c_str());
  pugi::xml_node scene = document.append_child("scene");
  set_text(scene, "version", "1");
  set_text(scene, "name", qu_buildings_inp.stem().string());

  scene.append_child(pugi::node_comment)
      .set_value(
          " QUIC files carry no site: set latitude_deg, longitude_deg, utc_offset_h and "
          "elevation_m. ");
  pugi::xml_node location = scene.append_child("location");
  set_number(location, "latitude_deg", 0);
  set_number(location, "longitude_deg", 0);
  set_number(location, "utc_offset_h", 0);
  set_number(location, "elevation_m", 0);

  const Settings defaults;
  pugi::xml_node settings = scene.append_child("settings");
  set_number(settings, "patch_size_m", defaults.patch_size_m);
  set_text(settings, "seed", std::to_string(defaults.seed));

  if (project.ground) {
    // The ground reaches past the buildings by the tallest top (quic_description.h).
    pugi::xml_node ground = scene.append_child("ground");
    set_text(ground, "material", catalog.name(catalog.default_ground()));
    set_number(ground, "x0_m", project.ground->x0_m.value);
    set_number(ground, "y0_m", project.ground->y0_m.value);
    set_number(ground, "x1_m", project.ground->x1_m.value);
    set_number(ground, "y1_m", project.ground->y1_m.value);
  }

  pugi::xml_node buildings_node = scene.append_child("buildings");
  for (std::size_t i = 0; i < file.buildings.size(); ++i) {
    const QuicBuilding& quic = file.buildings[i];
    const Building& building = buildings[i];
    if (quic.geometry == QuicGeometry::elliptical) {
      buildings_node.append_child(pugi::node_comment)
          .set_value((" QUIC building " + std::to_string(quic.id) +
                      " is elliptical: written as its bounding box. ")
                         .c_str());
    }
    pugi::xml_node node = buildings_node.append_child("building");
    set_text(node, "id", std::to_string(building.id));
    if (quic.geometry != QuicGeometry::polygon) {
      const Vec2 corner = quic_box_corner(quic);
      set_number(node, "x_m", corner.x);
      set_number(node, "y_m", corner.y);
      set_number(node, "length_m", quic.length_m);
      set_number(node, "width_m", quic.width_m);
    }
    set_number(node, "height_m", building.height_m);
    if (quic.geometry != QuicGeometry::polygon) set_number(node, "rotation_deg", quic.rotation_deg);
    set_number(node, "base_height_m", building.base_height_m);
    set_text(node, "material", catalog.name(building.wall_material));
    set_text(node, "roof_material", catalog.name(building.roof_material));
    if (quic.geometry == QuicGeometry::polygon) {
      node.append_child("footprint")
          .append_child(pugi::node_pcdata)
          .set_value(footprint_text(building.footprint_m).c_str());
    }
  }

  std::ostringstream text;
  document.save(text, "  ", pugi::format_default, pugi::encoding_utf8);
  return text.str();
}

}  // namespace urbanray::scene
