// Meshes for the output tests: a hand-made one whose every number is known, and the element
// table with a patch split into two elements.
#pragma once

#include "mesh/element.h"
#include "mesh/mesh.h"

namespace urbanray::output::testing {

// Two patches on five vertices:
//   patch 0 (wall, face 0): primitive 0, the quad (0, 1, 2, 3) — the unit square in y = 0;
//   patch 1 (roof, face 1): primitive 1, the triangle (1, 4, 2) stored as (1, 4, 2, 2).
mesh::Mesh two_patch_mesh();

// Elements of two_patch_mesh(): patch 0 split into element 0 (area 1 m2) and element 1
// (area 3 m2), patch 1 one element (element 2, area 0.5 m2).
mesh::ElementTable two_patch_elements();

}  // namespace urbanray::output::testing
