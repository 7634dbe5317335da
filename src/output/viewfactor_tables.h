// The view-factor tables of `urbanray viewfactors`:
//  - patches.csv: the columns of patch_table_csv plus sky_view_factor,sky_view_factor_stderr
//    (per patch, area-weighted over its elements);
//  - viewfactors.csv: header from_patch,to_patch,F,F_stderr, one row per patch pair that any
//    ray connected, rows sorted by from_patch then to_patch.
// Per-patch standard errors combine the element ones as independent: sqrt(sum (w_e SE_e)^2)
// with w_e the element's share of the patch area.
#pragma once

#include <string>

#include "mesh/element.h"
#include "mesh/mesh.h"
#include "viewfactor/view_factors.h"

namespace urbanray::output {

std::string viewfactor_patch_table_csv(const mesh::Mesh& mesh, const mesh::ElementTable& elements,
                                       const viewfactor::ViewFactors& view_factors);
std::string viewfactor_pairs_csv(const mesh::Mesh& mesh, const mesh::ElementTable& elements,
                                 const viewfactor::ViewFactors& view_factors);

}  // namespace urbanray::output
