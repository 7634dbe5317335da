#include "output/patch_table.h"

#include "core/number_format.h"
#include "materials/material_catalog.h"

namespace urbanray::output {

std::string patch_table_csv(const mesh::Mesh& mesh) {
  const auto& catalog = materials::MaterialCatalog::builtin();
  std::string csv =
      "patch_id,building_id,surface,face_id,cx_m,cy_m,cz_m,nx,ny,nz,area_m2,material\n";
  csv.reserve(csv.size() + mesh.patches.size() * 96);
  for (const auto& patch : mesh.patches) {
    csv += std::to_string(patch.id);
    csv += ',';
    if (patch.building_id) csv += std::to_string(*patch.building_id);
    csv += ',';
    csv += mesh::to_string(patch.kind);
    csv += ',';
    csv += std::to_string(patch.face_id);
    for (const double value : {patch.centroid_m.x, patch.centroid_m.y, patch.centroid_m.z,
                               patch.normal.x, patch.normal.y, patch.normal.z, patch.area_m2}) {
      csv += ',';
      csv += format_number(value);
    }
    csv += ',';
    csv += catalog.name(patch.material);
    csv += '\n';
  }
  return csv;
}

}  // namespace urbanray::output
