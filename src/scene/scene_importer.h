// The one seam through which scenes come in: an importer turns an input - a scene XML file,
// XML text in memory, a QUIC project's QU_buildings.inp - into the same located scene
// description (scene_description.h), which the scene builder checks and builds whatever the
// source. A new format is one importer and its line in scene_importers().
//
// The importer is chosen by what the input holds, not by its name. An input no importer takes
// is an InputError that says what the file looks like (a CityJSON model, a GeoTIFF raster, a
// CityGML model, an OBJ mesh, a weather file, ...: input_kind.h) and lists the importers
// there are, rather than a parser's complaint at some byte.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene_description.h"

namespace urbanray::scene {

// What an importer reads: the bytes and the name they are known by in messages (the path the
// user gave, or a name for text in memory); relative paths inside resolve against its folder.
struct SceneInput {
  std::string path;
  std::string text;
};

// The file's bytes; InputError naming the file when it cannot be read (`what`: how messages
// name it, "scene file").
SceneInput read_scene_input(const std::filesystem::path& path,
                            std::string_view what = "scene file");

class SceneImporter {
 public:
  virtual ~SceneImporter() = default;
  // "urbanray scene XML", "QUIC project".
  virtual std::string_view name() const = 0;
  // What it reads, for messages: "a <scene version=\"1\"> XML file (docs/scene-format.md)".
  virtual std::string_view reads() const = 0;
  // Whether the input is this importer's to read (by its content; cheap, never throws).
  virtual bool accepts(const SceneInput& input) const = 0;
  // The scene description; InputError at the offending line and column. Notes that are not
  // errors go to `warnings`.
  virtual SceneDescription describe(const SceneInput& input,
                                    std::vector<std::string>& warnings) const = 0;
};

// The importers (xml_scene_importer.cpp, quic_scene_importer.cpp, cityjson_scene_importer.cpp,
// citygml_scene_importer.cpp, obj_scene_importer.cpp).
const SceneImporter& xml_scene_importer();       // scene files and XML text
const SceneImporter& quic_scene_importer();      // a QUIC project's QU_buildings.inp
const SceneImporter& cityjson_scene_importer();  // CityJSON, CityJSONSeq (cityjson_reader.h)
const SceneImporter& citygml_scene_importer();   // CityGML (citygml_reader.h)
const SceneImporter& obj_scene_importer();       // Wavefront OBJ (obj_reader.h)

// Every importer, in the order they are asked.
std::span<const SceneImporter* const> scene_importers();

// The first importer that accepts the input, or null.
const SceneImporter* importer_for(const SceneInput& input);

// The input's description by its importer; InputError at path:1:1 when no importer takes
// it, naming what the input looks like and the importers there are.
SceneDescription describe_scene(const SceneInput& input, std::vector<std::string>& warnings);

}  // namespace urbanray::scene
