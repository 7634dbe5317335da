// Which of the 145 Tregenza sky patches (sky::tregenza_patches(), same order) a direction
// falls in: bands of 12 degrees altitude from the horizon with 30, 30, 24, 24, 18, 12, 6
// patches and a cap of 1 above 84 degrees; in each band patch 0 is centred on north and the
// count runs clockwise (Tregenza 1987, Lighting Res. Technol. 19(1), 13-14).
#pragma once

#include <cstdint>

#include "core/vec.h"

namespace urbanray::viewfactor {

inline constexpr std::uint32_t kTregenzaPatchCount = 145;

// Index in [0, 145) of a unit direction with z > 0 (x east, y north, z up).
std::uint32_t tregenza_patch_of(const Vec3& direction);

// tregenza_patch_of(normalize(direction)), always (that is its definition), for the nearly
// unit directions of rays (|direction|^2 within 1e-6 of 1, as float conversions of unit
// vectors are) about 5x faster, with no branch on the direction: the band by looking z up
// against the sines of the band edges, the azimuth by a polynomial arctangent of the raw x, y
// (normalising scales both alike). A direction within a hair of a patch edge (2e-6 in z,
// covering the missing normalisation; a thousandth of a patch width in azimuth, far above
// the arctangent's 1e-5 rad), or not nearly unit, takes the exact path.
std::uint32_t tregenza_patch_of_ray(const Vec3& direction);

}  // namespace urbanray::viewfactor
