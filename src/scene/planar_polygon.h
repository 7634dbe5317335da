// Validation of free-standing surfaces: 3-D polygons that must be planar and simple.
#pragma once

#include <string>
#include <vector>

#include "core/file_location.h"
#include "core/vec.h"

namespace urbanray::scene {

// Newell's method: a normal of the polygon whose length is twice its area, pointing to the
// side from which the vertices appear counter-clockwise (F. S. Hill, "Computer Graphics",
// section 7.4; M. E. Newell, 1972).
Vec3 newell_normal(const std::vector<Vec3>& polygon);

// The polygon as stored in a Scene: repeated points removed, vertex order kept (it says which
// side is the front). Throws InputError(where, context + ": ...") when fewer than 3 distinct
// points remain, the area is zero, a vertex lies farther than 1e-6 x the polygon's size
// (its bounding-box diagonal) from the best-fit plane, or the outline, projected onto that
// plane, touches or crosses itself.
std::vector<Vec3> validated_surface_polygon(const std::vector<Vec3>& points,
                                            const FileLocation& where, const std::string& context);

}  // namespace urbanray::scene
