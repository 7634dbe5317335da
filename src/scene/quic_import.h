// `urbanray import quic`: a QUIC QU_buildings.inp written out as a version-1 scene file.
#pragma once

#include <filesystem>
#include <string>

namespace urbanray::scene {

// The text of a complete scene file: a <location> with the defaults (QUIC files carry no
// site), <settings> with the defaults, a <ground> of asphalt covering the buildings'
// bounding box plus a margin equal to the tallest building's top (base + height), and every
// solid QUIC building written out explicitly: rectangular and elliptical ones as box
// attributes (x_m, y_m = the rotation corner, length_m, width_m, rotation_deg), polygon ones
// as a counter-clockwise <footprint>. Numbers are written in their shortest exact form, so
// loading the text gives the same buildings as <buildings quic="..."/> does. Canopies are
// skipped (noted in a comment). Throws InputError for a bad QUIC file, including duplicate
// building numbers.
std::string import_quic_as_scene_xml(const std::filesystem::path& qu_buildings_inp);

}  // namespace urbanray::scene
