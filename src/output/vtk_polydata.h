// ParaView output of a run: one VTK XML PolyData file (.vtp) per step and a collection (.pvd)
// that lists them with their times (VTK file formats, "XML File Formats": PolyData and
// Collection; https://docs.vtk.org/en/latest/vtk_file_formats/vtkxml_file_format.html).
//
// A .vtp holds the mesh as it is: its vertices, shared, as Float32 points, and one polygon per
// mesh primitive (a quad, or a triangle where the primitive stores v2 == v3), in primitive
// order. Cell data, one value per polygon:
//   - one Float64 array per field, named simulation::column_name(name, unit)
//     ("surface_temperature_K"): the area-weighted mean of the elements of the polygon's patch
//     (patch_mean.h);
//   - "patch_id" (Int32): the polygon's patch;
//   - "surface_kind" (Int32): mesh::SurfaceKind as a number (0 wall, 1 roof, 2 ground, 3 free).
// Arrays are written in ASCII, numbers as the shortest text that reads back to the same value
// (for a Float32 point, the same float), locale-independent.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/element.h"
#include "mesh/mesh.h"
#include "output/element_field_view.h"

namespace urbanray::output {

// The cell data arrays that every .vtp has besides the fields.
inline constexpr std::string_view kVtkPatchIdArray = "patch_id";
inline constexpr std::string_view kVtkSurfaceKindArray = "surface_kind";

// Writes the .vtp of each step of one mesh: the points, the polygons and the patch arrays are
// formatted once, at construction, and each step adds only its field values.
class VtkPolyDataWriter {
 public:
  VtkPolyDataWriter(const mesh::Mesh& mesh, const mesh::ElementTable& elements);

  // The whole .vtp document. Every field has one finite value per element, and the fields'
  // labels are distinct and none is "patch_id" or "surface_kind". The first field is the
  // one ParaView colours by when the file opens (CellData Scalars).
  std::string xml(std::span<const ElementFieldView> fields) const;

 private:
  mesh::ElementTable elements_;
  std::size_t cell_count_ = 0;
  std::vector<std::uint32_t> cell_patch_;  // primitive -> patch
  std::string head_;                       // declaration, <VTKFile>, <PolyData>, <Piece ...>
  std::string patch_arrays_;               // the patch_id and surface_kind DataArrays
  std::string tail_;                       // <Points>, <Polys>, and the closing tags
};

// One .vtp of a mesh with its fields: VtkPolyDataWriter(mesh, elements).xml(fields).
std::string vtk_polydata_xml(const mesh::Mesh& mesh, const mesh::ElementTable& elements,
                             std::span<const ElementFieldView> fields);

// A step of the collection: its time and its .vtp, relative to the .pvd's folder.
struct PvdEntry {
  double time_s = 0.0;
  std::string file;  // e.g. "steps/step_0001.vtp"
};

// The .pvd collection: <VTKFile type="Collection"><Collection> with one
// <DataSet timestep="time_s" group="" part="0" file="..."/> per entry, in the given order.
std::string vtk_pvd_xml(std::span<const PvdEntry> entries);

// The .vtp of step step_index (0-based) relative to the .pvd: "steps/step_0001.vtp" for
// step 0, numbered from 1 and zero-padded to 4 digits (more digits past step 9999).
std::string vtk_step_file_name(std::size_t step_index);

}  // namespace urbanray::output
