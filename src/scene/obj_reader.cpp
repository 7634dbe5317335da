#include "scene/obj_reader.h"

#include <tiny_obj_loader.h>

#include <cmath>
#include <set>
#include <sstream>

#include "core/input_error.h"
#include "scene/city_hull.h"
#include "scene/input_kind.h"

namespace urbanray::scene {
namespace {

// The material names the file uses: tinyobjloader numbers faces by the materials of an .mtl
// file, so the names are given to it as an .mtl of their own (the .mtl's colours are not
// needed: the scene maps the names to urbanray materials).
std::string material_library_of(const std::string& text) {
  std::set<std::string> names;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string keyword, name;
    if (words >> keyword && keyword == "usemtl" && words >> name) names.insert(name);
  }
  std::string library;
  for (const std::string& name : names) library += "newmtl " + name + "\n";
  return library;
}

}  // namespace

bool is_obj(const std::string& text) { return input_format(text) == InputFormat::obj; }

CityModel read_obj(const std::string& path, const std::string& text,
                   const CityModelOptions& options, std::vector<std::string>& warnings) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // faces stay polygons; urbanray merges and cuts them itself
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  // The generated library is what tinyobjloader reads for every "mtllib" line; a file
  // without one gets one, so that its usemtl names are looked up at all.
  const bool names_library = text.find("mtllib") != std::string::npos;
  if (!reader.ParseFromString(names_library ? text : "mtllib names.mtl\n" + text,
                              material_library_of(text), config)) {
    // tinyobjloader's messages name the line ("line 12: ...") where it knows it.
    throw InputError(FileLocation{path, 1, 1},
                     "tinyobjloader cannot read the OBJ model: " + reader.Error());
  }
  if (!reader.Warning().empty()) warnings.push_back(path + ": tinyobjloader: " + reader.Warning());

  CityModel model;
  model.path = path;
  const bool y_up = options.up_axis == 'y';
  const auto& v = reader.GetAttrib().vertices;
  auto vertex = [&](int index) {
    const auto i = static_cast<std::size_t>(index) * 3;
    const Vec3 p{v[i], v[i + 1], v[i + 2]};
    return y_up ? Vec3{p.x, -p.z, p.y} : p;
  };
  // Points relative to the first vertex (in whole metres), cleaned near the origin.
  if (!v.empty()) {
    const Vec3 first = vertex(0);
    model.reference_m = {std::round(first.x), std::round(first.y), std::round(first.z)};
  }
  const auto& materials = reader.GetMaterials();
  std::size_t unnamed = 0;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    std::vector<RawPolygon> polygons;
    std::size_t offset = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const std::size_t count = shape.mesh.num_face_vertices[f];
      RawPolygon polygon;
      polygon.rings.emplace_back();
      for (std::size_t k = 0; k < count; ++k) {
        polygon.rings[0].push_back(vertex(shape.mesh.indices[offset + k].vertex_index) -
                                   model.reference_m);
      }
      offset += count;
      const int material = shape.mesh.material_ids[f];
      if (material >= 0 && static_cast<std::size_t>(material) < materials.size())
        polygon.material_name = materials[static_cast<std::size_t>(material)].name;
      polygons.push_back(std::move(polygon));
    }
    BuildingAttributes attributes;
    attributes.source_id = shape.name.empty() ? "object " + std::to_string(++unnamed) : shape.name;
    add_model_building(model, std::move(attributes), "", std::move(polygons), false);
  }
  for (std::string& warning : repair_warnings(model)) warnings.push_back(std::move(warning));
  return model;
}

}  // namespace urbanray::scene
