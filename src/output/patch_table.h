// The patch table (patches.csv): one row per patch with the header
//   patch_id,building_id,surface,face_id,cx_m,cy_m,cz_m,nx,ny,nz,area_m2,material
// surface is wall, roof, ground or free; building_id is empty where there is none.
#pragma once

#include <string>

#include "mesh/mesh.h"

namespace urbanray::output {

std::string patch_table_csv(const mesh::Mesh& mesh);

}  // namespace urbanray::output
