// The sky as the view-factor rays see it: one mean radiance per Tregenza patch.
//
// The sky-view accumulator bins each element's escaping cosine-weighted rays by Tregenza
// patch: w_ik = (1/pi) * integral over the visible part of patch k of cos(theta_i) d omega.
// With the patch's radiance taken as its mean L_k, the diffuse sky irradiance on element i is
//   E_i = integral L cos(theta_i) d omega = pi * sum_k w_ik L_k.
// L_k comes from the patch's share of the diffuse horizontal irradiance (SkyRadiance::
// patch_shares): share_k DHI = integral over patch k of L cos(zeta) d omega = L_k P_k, with
// P_k = integral over the patch of cos(zeta) d omega = pi (sin^2 a_max - sin^2 a_min) * (azimuth
// width / 360) its projected solid angle. The isotropic sky gives L_k = DHI / pi exactly.
#pragma once

#include <vector>

#include "sky/perez_sky.h"

namespace urbanray::radiation {

// Projected solid angle (integral of cos zenith d omega) of a sky patch, sr.
double projected_solid_angle_sr(const sky::SkyPatch& patch);

// L_k for every patch, W m-2 sr-1, in the order of `patches`.
std::vector<double> patch_mean_radiance_W_m2_sr(const sky::SkyRadiance& sky,
                                                const std::vector<sky::SkyPatch>& patches);

}  // namespace urbanray::radiation
