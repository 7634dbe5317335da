#include "scene/city_import.h"

#include <pugixml.hpp>

#include <cmath>
#include <sstream>

#include "core/input_error.h"
#include "core/number_format.h"
#include "core/text_file.h"
#include "materials/material_catalog.h"
#include "scene/city_description.h"
#include "scene/cityjson_reader.h"
#include "scene/input_kind.h"
#include "scene/raster_buildings.h"
#include "scene/scene_loader.h"
#include "scene/xml_attribute_writing.h"

namespace urbanray::scene {
namespace {

// A path as the scene file names it: relative to the scene's folder.
std::string relative_to(const std::filesystem::path& file, const std::filesystem::path& scene) {
  const std::filesystem::path folder =
      std::filesystem::absolute(scene).parent_path().lexically_normal();
  return std::filesystem::absolute(file)
      .lexically_normal()
      .lexically_relative(folder)
      .generic_string();
}

// The finished document: the scene as written loaded once, so that the site (from the CRS)
// and the ground urbanray would choose are written out too, before <buildings>.
std::string completed(pugi::xml_document& document, const std::filesystem::path& scene_path) {
  std::ostringstream draft;
  document.save(draft, "  ", pugi::format_default, pugi::encoding_utf8);
  std::vector<std::string> warnings;
  const Scene scene = load_scene(SceneInput{scene_path.string(), draft.str()}, warnings);

  pugi::xml_node root = document.child("scene");
  pugi::xml_node settings = root.child("settings");
  if (!scene.georeference.crs.empty()) {
    root.insert_child_before(pugi::node_comment, settings)
        .set_value((" The site: the origin of the data's local frame (" + scene.georeference.crs +
                    " " + format_number(scene.georeference.origin_m.x) + " " +
                    format_number(scene.georeference.origin_m.y) +
                    ") by PROJ; the UTC offset from the longitude - check it (the Netherlands "
                    "and Spain keep UTC+1). ")
                       .c_str());
  } else {
    root.insert_child_before(pugi::node_comment, settings)
        .set_value(" The data names no coordinate reference system: set the site. ");
  }
  pugi::xml_node location = root.insert_child_before("location", settings);
  set_number(location, "latitude_deg", scene.location.latitude_deg);
  set_number(location, "longitude_deg", scene.location.longitude_deg);
  set_number(location, "utc_offset_h", scene.location.utc_offset_h);
  set_number(location, "elevation_m", scene.location.elevation_m);

  if (scene.ground && !root.child("ground")) {
    const materials::MaterialCatalog& catalog = materials::MaterialCatalog::builtin();
    pugi::xml_node before =
        root.child("landcover") ? root.child("landcover") : root.child("buildings");
    root.insert_child_before(pugi::node_comment, before)
        .set_value(" The ground around the buildings, in the data's coordinates. ");
    pugi::xml_node ground = root.insert_child_before("ground", before);
    ground.append_attribute("material").set_value(catalog.name(scene.ground->material).data());
    // Back in the data's coordinates, to the millimetre (the local frame's rounding noise
    // dropped).
    const Vec3 o = scene.georeference.origin_m;
    auto millimetres = [](double v) { return std::round(v * 1000.0) / 1000.0; };
    set_number(ground, "x0_m", millimetres(scene.ground->x0_m + o.x));
    set_number(ground, "y0_m", millimetres(scene.ground->y0_m + o.y));
    set_number(ground, "x1_m", millimetres(scene.ground->x1_m + o.x));
    set_number(ground, "y1_m", millimetres(scene.ground->y1_m + o.y));
  }
  root.prepend_child(pugi::node_comment)
      .set_value((" Written by `urbanray import`: " + std::to_string(scene.buildings.size()) +
                  " buildings. Edit freely (docs/scene-format.md). ")
                     .c_str());
  std::ostringstream text;
  document.save(text, "  ", pugi::format_default, pugi::encoding_utf8);
  return text.str();
}

pugi::xml_node start_scene(pugi::xml_document& document, const std::string& name) {
  pugi::xml_node scene = document.append_child("scene");
  scene.append_attribute("version").set_value("1");
  scene.append_attribute("name").set_value(name.c_str());
  const Settings defaults;
  pugi::xml_node settings = scene.append_child("settings");
  set_number(settings, "patch_size_m", defaults.patch_size_m);
  settings.append_attribute("seed").set_value(std::to_string(defaults.seed).c_str());
  scene.append_child(pugi::node_comment)
      .set_value(
          " One summer day under the synthetic clear sky; give <weather epw=...> for "
          "real weather. ");
  pugi::xml_node time = scene.append_child("time");
  time.append_attribute("start").set_value("2003-07-30T00:00");
  time.append_attribute("end").set_value("2003-07-30T23:00");
  time.append_attribute("step_min").set_value("60");
  scene.append_child("weather").append_attribute("clear_sky").set_value("true");
  return scene;
}

}  // namespace

std::string import_city_as_scene_xml(const std::filesystem::path& model, CityModelFormat format,
                                     const std::filesystem::path& scene_path, char obj_up_axis) {
  const std::string text = city_model_text(model.string(), read_text_file(model, "city model"));
  if (city_model_format(text) != format) {
    throw InputError(FileLocation{model.string(), 1, 1},
                     "not a " + std::string(city_model_format_name(format)) +
                         " model: the file looks like " + input_kind(text));
  }
  std::string name = model.filename().string();
  name = name.substr(0, name.find('.'));
  pugi::xml_document document;
  pugi::xml_node scene = start_scene(document, name);
  // A model with a TIN relief stands on it, as it does when run alone.
  std::vector<std::string> ignored;  // the scene's load below reports the model's warnings
  if (!read_city_model(model.string(), text, format, {}, ignored).relief_triangles.empty()) {
    scene.append_child(pugi::node_comment)
        .set_value(" The ground: the model's TIN relief, the buildings at the model's heights. ");
    scene.append_child("terrain").append_attribute("relief").set_value(
        relative_to(model, scene_path).c_str());
  }
  pugi::xml_node city = scene.append_child("buildings").append_child("city");
  city.append_attribute("file").set_value(relative_to(model, scene_path).c_str());
  const materials::MaterialCatalog& catalog = materials::MaterialCatalog::builtin();
  city.append_attribute("material").set_value(catalog.name(catalog.default_wall()).data());
  city.append_attribute("roof_material").set_value(catalog.name(catalog.default_roof()).data());
  if (format == CityModelFormat::obj) {
    city.append_attribute("up").set_value(std::string(1, obj_up_axis).c_str());
  }
  return completed(document, scene_path);
}

std::string import_rasters_as_scene_xml(const RasterImportFiles& files,
                                        const std::filesystem::path& scene_path) {
  std::string name = files.dsm.filename().string();
  name = name.substr(0, name.find('.'));
  pugi::xml_document document;
  pugi::xml_node scene = start_scene(document, name);
  if (files.landcover) {
    pugi::xml_node landcover = scene.append_child("landcover");
    landcover.append_attribute("raster").set_value(
        relative_to(*files.landcover, scene_path).c_str());
    landcover.append_child(pugi::node_comment)
        .set_value(
            " UMEP's classes take their default materials (docs/scene-format.md); map "
            "others: <class value=\"0\" is=\"granite\"/> ");
  }
  scene.append_child(pugi::node_comment)
      .set_value(" The ground: the DEM's heights, the buildings standing on them. ");
  scene.append_child("terrain").append_attribute("dem").set_value(
      relative_to(files.dem, scene_path).c_str());
  pugi::xml_node raster = scene.append_child("buildings").append_child("raster");
  raster.append_attribute("dsm").set_value(relative_to(files.dsm, scene_path).c_str());
  raster.append_attribute("dem").set_value(relative_to(files.dem, scene_path).c_str());
  if (files.landcover) {
    raster.append_attribute("landcover")
        .set_value(relative_to(*files.landcover, scene_path).c_str());
  }
  if (files.cdsm)
    raster.append_attribute("cdsm").set_value(relative_to(*files.cdsm, scene_path).c_str());
  const RasterBuildingOptions defaults;
  set_number(raster, "min_height_m", defaults.min_height_m);
  set_number(raster, "height_step_m", defaults.height_step_m);
  return completed(document, scene_path);
}

}  // namespace urbanray::scene
